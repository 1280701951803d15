// The travel of one hinge joint.
#pragma once

namespace leggen {

/// Travel of one hinge joint, rad. Valid when lo <= hi, both finite and within [−2π, 2π].
struct JointLimits {
  double lo = 0.0;  ///< rad
  double hi = 0.0;  ///< rad
  /// q limited to [lo, hi].
  double clamp(double q) const { return q < lo ? lo : (q > hi ? hi : q); }
};

}  // namespace leggen

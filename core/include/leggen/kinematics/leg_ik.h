// Inverse kinematics of one planar leg: joint angles that put the endpoint on a target (docs/method.md).
//
// The unknowns are hip and knee (q1, q2); a 3-joint leg's ankle follows by direct kinematics
// (computeLevelPawAnkle), so the target is the bottom of the level paw and the paw height is
// accounted for. The solve has two stages:
//
//  1. Powell's dog-leg ("hybrid") method on F(q) = p_HFoot(q) − p_HTarget = 0, warm-started from
//     the given pose, the method of MINPACK hybrj / Eigen's HybridNonLinearSolver, rewritten on
//     fixed-size 2×2 Eigen types with the analytic Jacobian (no heap allocation; Eigen's solver
//     allocates every iteration). Every iterate is clamped onto the joint limits. For a reachable
//     target near the warm start this converges quadratically, in 2–5 iterations, and keeps the
//     leg on the warm start's knee branch.
//  2. Only if stage 1 did not reach the target (out of reach, beyond the limits, or stage 1
//     stalled): an exact search for the closest reachable pose within the limits, which checks
//     every place the optimum can be (the exact closed-form reach in each ankle region, the
//     stretched and folded leg, and every edge of the limits: all circular arcs). Its answer is
//     the global optimum up to rounding; among equally close poses it takes the one nearest the
//     warm start. The better of the two stages is returned.
//
// So an unreachable target yields the closest reachable pose within the limits and its distance;
// for a valid geometry the solve never fails, throws, allocates or returns NaN, whatever the
// target and warm start.
//
// Thread-safe (pure function). Measuring throughput: call solveLegIk in a loop with the previous
// result's angles as warm start and a target that moves by a few mm per call (a 100 Hz control
// step), and divide the calls by the elapsed time; IkResult::iterations and
// IkResult::usedClosestPoseSearch tell how much work each solve took. Unreachable targets cost
// more (stage 2 evaluates some 20–70 candidate poses).
#pragma once

#include "leggen/kinematics/planar_leg.h"

#include <Eigen/Core>

namespace leggen {

struct IkOptions {
  /// m: the target counts as reached when the endpoint is this close; stage 1 stops there.
  /// Must be >= 0.
  double tolerance = 1e-9;
  /// Stage-1 (Powell) iterations before handing over to the closest-pose search.
  int maxIterations = 30;
};

enum class IkStatus {
  Reached,       ///< residual <= tolerance
  Closest,       ///< out of reach within the limits: the closest reachable pose
  InvalidTarget  ///< the target has a NaN or infinite coordinate: the warm start, residual = +inf
};

struct IkResult {
  /// Within the limits; for 3-joint legs the ankle is the direct-kinematics one.
  LegAngles angles;
  /// Endpoint of `angles` in the hip frame, m.
  Eigen::Vector2d p_HFoot = Eigen::Vector2d::Zero();
  /// |p_HFoot − p_HTarget|, m; +infinity when the target is not finite (or so far, near
  /// ±1.8e308 m, that the distance overflows).
  double residual = 0.0;
  IkStatus status = IkStatus::Reached;
  /// Powell (stage 1) iterations taken.
  int iterations = 0;
  /// true when stage 1 did not reach the target and the closest-pose search ran.
  bool usedClosestPoseSearch = false;

  bool reached() const { return status == IkStatus::Reached; }
};

/// Joint angles that put the endpoint (p_HFoot, computeFootPosition) on p_HTarget (m, hip frame),
/// or as close to it as the joint limits allow; see the file comment.
///
/// `warmStart` is usually the current pose (its ankle is ignored); it is clamped into the limits,
/// and a NaN or infinite angle in it is replaced by 0 clamped into the limits. A target with a
/// NaN or infinite coordinate returns that sanitised warm start with residual = +inf and status
/// InvalidTarget. Any finite target, however far, gets the closest pose; beyond 1e6 times the
/// leg's length, where distances to the target round alike, that is the pose reaching farthest in
/// the target's direction. The residual is finite unless the distance itself overflows a double
/// (a target coordinate near ±1.8e308).
///
/// Precondition: isValidGeometry(geometry) (checked in debug builds).
IkResult solveLegIk(const PlanarLegGeometry& geometry, const Eigen::Vector2d& p_HTarget,
                    const LegAngles& warmStart, const IkOptions& options = {});

}  // namespace leggen

// Exact global search over the poses of a controlled leg within its joint limits (internal).
//
// Used for the closest reachable pose (inverse kinematics of an unreachable target) and for the
// workspace bounds (leg_reach.h). With s = hip + knee, the endpoint of a controlled leg is, in each
// of at most three regions of s (ankle clamped low, paw level, ankle clamped high; one region for
// 2-joint legs),
//
//   p = o_k + l1 u(hip) + L_k u(s + δ_k),
//
// a two-link arm with a fixed offset o_k and effective second link (L_k, δ_k). On any line where
// hip, knee or s is held fixed, the endpoint runs along a circular arc. An extremum of a smooth
// objective over a region of the limits box is either interior (the target reached exactly, or the
// arm stretched/folded: knee + δ_k ≡ 0 mod π) or on the region's boundary (hip or knee at a limit,
// or s at a region switch). Every such place is a circular arc, on which the objectives below have
// their optimum either at one known angle or at an end of the arc. The search visits all of them
// and scores each candidate with the true forward kinematics, so it finds the global optimum up
// to rounding; no iteration, no allocation.
#pragma once

#include "leggen/kinematics/planar_leg.h"

#include <Eigen/Core>

namespace leggen::kin {

/// What to optimise over the endpoints reachable within the limits.
struct PoseObjective {
  enum class Kind {
    NearestTo,     ///< minimise |p_HFoot − point|
    FarthestFrom,  ///< maximise |p_HFoot − point|
    FarthestAlong  ///< maximise point · p_HFoot (point is a direction)
  };
  Kind kind = Kind::NearestTo;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  ///< m (or a direction for FarthestAlong)
};

/// The best pose found and its objective value.
struct ExtremePose {
  double hip = 0.0;                                   ///< rad
  double knee = 0.0;                                  ///< rad
  Eigen::Vector2d p_HFoot = Eigen::Vector2d::Zero();  ///< m
  /// |p_HFoot − point| (m) for the distance objectives, point · p_HFoot for FarthestAlong.
  double value = 0.0;
};

/// The global optimum of `objective` over hip and knee within their limits (ankle by direct
/// kinematics). Among optima equal within 1e-12 m the one nearest (hintHip, hintKnee) in joint
/// space wins. Preconditions: a valid geometry and a finite objective point.
ExtremePose findExtremePose(const PlanarLegGeometry& geometry, const PoseObjective& objective, double hintHip,
                            double hintKnee);

}  // namespace leggen::kin

#include "leggen/kinematics/leg_ik.h"

#include "kinematics/extreme_pose.h"
#include "kinematics/leg_math.h"
#include "kinematics/powell_dogleg.h"
#include "leggen/common/assert.h"

#include <algorithm>
#include <limits>

namespace leggen {

namespace {

// The closest-pose search replaces stage 1's pose only when it is closer by more than this (m),
// so that between equally good poses the one continuous with the warm start is kept.
constexpr double kImprovement = 1e-12;
// Beyond this many outer reaches the target is "far": distances to it differ by less than their
// own rounding, so the closest pose is found as the one reaching farthest in its direction (the
// two differ by at most reach² / (2 |target|), below 1e-6 of the reach).
constexpr double kFarFactor = 1e6;

// Hip to endpoint can never be longer than this, m.
double outerReach(const PlanarLegGeometry& geometry) {
  return geometry.thighLength + geometry.shinLength + (geometry.paw ? geometry.paw->height : 0.0);
}

}  // namespace

IkResult solveLegIk(const PlanarLegGeometry& geometry, const Eigen::Vector2d& p_HTarget,
                    const LegAngles& warmStart, const IkOptions& options) {
  LEG_ASSERT(isValidGeometry(geometry), "solveLegIk: invalid leg geometry");
  const LegAngles start = clampToLimits(geometry, warmStart);
  const double tolerance = std::max(0.0, options.tolerance);  // a NaN tolerance becomes 0

  IkResult result;
  double hip = start.hip;
  double knee = start.knee;
  Eigen::Vector2d p_HFoot = computeFootPosition(geometry, hip, knee);

  // A target that is not a point: keep the warm start.
  if (!p_HTarget.allFinite()) {
    result.angles = makeLegAngles(geometry, hip, knee);
    result.p_HFoot = p_HFoot;
    result.residual = std::numeric_limits<double>::infinity();
    result.status = IkStatus::InvalidTarget;
    return result;
  }

  // Stage 1: Powell's dog-leg from the warm start (pointless beyond the outer reach).
  double residual = kin::length(p_HFoot - p_HTarget);
  if (kin::length(p_HTarget) <= outerReach(geometry) + tolerance) {
    const kin::PowellResult powell =
        kin::solvePowellDogleg(geometry, p_HTarget, hip, knee, tolerance, options.maxIterations);
    hip = powell.hip;
    knee = powell.knee;
    p_HFoot = powell.p_HFoot;
    residual = powell.residual;
    result.iterations = powell.iterations;
  }

  // Stage 2: not reached, so find the closest pose within the limits exactly.
  if (!(residual <= tolerance)) {
    result.usedClosestPoseSearch = true;
    const double scale = p_HTarget.cwiseAbs().maxCoeff();  // m; overflow-free size of the target
    if (scale > kFarFactor * outerReach(geometry)) {
      const Eigen::Vector2d direction = (p_HTarget / scale).normalized();
      const kin::ExtremePose farthest = kin::findExtremePose(
          geometry, {kin::PoseObjective::Kind::FarthestAlong, direction}, start.hip, start.knee);
      hip = farthest.hip;
      knee = farthest.knee;
      p_HFoot = farthest.p_HFoot;
      residual = kin::length(p_HFoot - p_HTarget);  // +inf only if the distance overflows
    } else {
      const kin::ExtremePose closest = kin::findExtremePose(
          geometry, {kin::PoseObjective::Kind::NearestTo, p_HTarget}, start.hip, start.knee);
      if (closest.value < residual - kImprovement) {
        hip = closest.hip;
        knee = closest.knee;
        p_HFoot = closest.p_HFoot;
        residual = closest.value;
      }
    }
  }

  result.angles = makeLegAngles(geometry, hip, knee);
  result.p_HFoot = p_HFoot;
  result.residual = residual;
  result.status = residual <= tolerance ? IkStatus::Reached : IkStatus::Closest;
  return result;
}

}  // namespace leggen

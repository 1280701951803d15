#include "leggen/kinematics/leg_reach.h"

#include "kinematics/extreme_pose.h"
#include "leggen/common/assert.h"

namespace leggen {

namespace {

using Kind = kin::PoseObjective::Kind;

double extreme(const PlanarLegGeometry& geometry, Kind kind, const Eigen::Vector2d& point) {
  return kin::findExtremePose(geometry, {kind, point}, 0.0, 0.0).value;
}

}  // namespace

LegReach computeLegReach(const PlanarLegGeometry& geometry) {
  LEG_ASSERT(isValidGeometry(geometry), "computeLegReach: invalid leg geometry");
  const Eigen::Vector2d hip = Eigen::Vector2d::Zero();
  LegReach reach;
  reach.minRadius = extreme(geometry, Kind::NearestTo, hip);
  reach.maxRadius = extreme(geometry, Kind::FarthestFrom, hip);
  // max(−x) = −min(x), and so on.
  reach.p_HMax.x() = extreme(geometry, Kind::FarthestAlong, Eigen::Vector2d(1.0, 0.0));
  reach.p_HMax.y() = extreme(geometry, Kind::FarthestAlong, Eigen::Vector2d(0.0, 1.0));
  reach.p_HMin.x() = -extreme(geometry, Kind::FarthestAlong, Eigen::Vector2d(-1.0, 0.0));
  reach.p_HMin.y() = -extreme(geometry, Kind::FarthestAlong, Eigen::Vector2d(0.0, -1.0));
  return reach;
}

}  // namespace leggen

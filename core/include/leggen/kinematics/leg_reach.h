// Workspace of one planar leg: where its endpoint can go within the joint limits.
//
// For deriving genome bounds of endpoint targets (locus and ellipse gaits, docs/method.md). The
// endpoint is that of a controlled leg (computeFootPosition: 3-joint legs keep the paw level by
// direct kinematics), positions in the hip frame H, m. Computed exactly (up to rounding) by the
// same arc search as the inverse kinematics' closest pose: some 5–15 µs, no allocation. A pure
// function, thread-safe.
#pragma once

#include "leggen/kinematics/planar_leg.h"

#include <Eigen/Core>

namespace leggen {

struct LegReach {
  double minRadius = 0.0;  ///< smallest |p_HFoot| over all poses within the limits, m
  double maxRadius = 0.0;  ///< largest |p_HFoot|, m
  /// Bounding box of every reachable endpoint: p_HMin = (min x, min y), p_HMax = (max x, max y),
  /// m. Tight: each side is touched by some pose within the limits. Not every point in the box
  /// is reachable (the workspace is not a rectangle).
  Eigen::Vector2d p_HMin = Eigen::Vector2d::Zero();
  Eigen::Vector2d p_HMax = Eigen::Vector2d::Zero();
};

/// The reach of a leg. Precondition: isValidGeometry(geometry) (checked in debug builds).
LegReach computeLegReach(const PlanarLegGeometry& geometry);

}  // namespace leggen

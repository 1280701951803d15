// Geometry and forward kinematics of one planar leg.
//
// A leg moves in its own x–y plane: x forward, y up. Positions are in the leg's hip frame H
// (origin at the hip joint, axes parallel to the body's at rest), in metres. Joint angles are in
// radians; a hinge angle is positive when the distal segment turns counter-clockwise about +z, so
// a leg hanging straight down swings its foot forward (+x) for a positive angle. At all angles 0
// the leg hangs straight down. With u(θ) = (sin θ, −cos θ), the unit vector θ away from straight
// down:
//
//   p_HKnee  = l1 u(q1)
//   p_HAnkle = p_HKnee + l2 u(q1 + q2)                  (2-joint leg: the shin's lower end)
//   p_HFoot  = p_HAnkle + h_paw u(q1 + q2 + q3)         (3-joint leg: the bottom of the paw)
//
// 2-joint legs (hip q1, knee q2) end at the shin's lower end: p_HFoot = p_HAnkle. 3-joint legs
// carry a paw of height h_paw below the ankle q3, which is not free: it is set by direct
// kinematics, q3 = clamp(−(q1 + q2), ankle limits), so the paw stays parallel to the ground
// whenever the ankle limits allow (computeLevelPawAnkle). The clamp uses q1 + q2 as given, not
// wrapped to (−π, π].
//
// Everything here is a pure function of its arguments: thread-safe, no allocation, never throws.
#pragma once

#include <Eigen/Core>

#include <optional>

#include "leggen/robot/joint_limits.h"

namespace leggen {

/// The paw of a 3-joint leg and the ankle joint that carries it.
struct PawGeometry {
  double height = 0.0;      ///< h_paw: ankle joint → bottom of the paw, m, >= 0
  JointLimits ankleLimits;  ///< rad
};

/// The shape of one planar leg. Plain data; isValidGeometry() states what a usable one is.
struct PlanarLegGeometry {
  double thighLength = 0.0;        ///< l1: hip → knee, m, > 0
  double shinLength = 0.0;         ///< l2: knee → ankle (3-joint) or knee → foot tip (2-joint), m, > 0
  JointLimits hipLimits;           ///< q1, rad
  JointLimits kneeLimits;          ///< q2, rad
  std::optional<PawGeometry> paw;  ///< engaged for 3-joint legs (hip, knee, ankle)

  /// 3 with a paw (hip, knee, ankle), 2 without.
  int jointCount() const { return paw ? 3 : 2; }
};

/// Joint angles of one leg, rad. For 2-joint legs `ankle` is unused and kept at 0.
struct LegAngles {
  double hip = 0.0;    ///< q1, rad
  double knee = 0.0;   ///< q2, rad
  double ankle = 0.0;  ///< q3, rad (3-joint legs only)
};

/// Positions of every joint and of the endpoint, in the hip frame H, m.
struct PlanarLegPose {
  Eigen::Vector2d p_HKnee = Eigen::Vector2d::Zero();
  /// Lower end of the shin: the ankle joint of a 3-joint leg, the foot tip of a 2-joint leg.
  Eigen::Vector2d p_HAnkle = Eigen::Vector2d::Zero();
  /// The endpoint that touches the ground: bottom of the paw (3-joint), shin tip (2-joint).
  Eigen::Vector2d p_HFoot = Eigen::Vector2d::Zero();
};

/// true when the lengths are finite and > 0, the paw height finite and >= 0, and every limit
/// valid (see JointLimits). Every other function here assumes a valid geometry.
bool isValidGeometry(const PlanarLegGeometry& geometry);

/// The ankle angle that keeps the paw parallel to the ground, by direct kinematics:
/// q3 = clamp(−(hip + knee), ankle limits), rad. 0 for 2-joint legs.
double computeLevelPawAnkle(const PlanarLegGeometry& geometry, double hip, double knee);

/// {hip, knee, computeLevelPawAnkle(hip, knee)}: the full pose of a controlled leg, rad.
LegAngles makeLegAngles(const PlanarLegGeometry& geometry, double hip, double knee);

/// Each angle clamped into its limits; a non-finite angle becomes 0 clamped into its limits. For
/// 2-joint legs the ankle is set to 0.
LegAngles clampToLimits(const PlanarLegGeometry& geometry, const LegAngles& angles);

/// Forward kinematics for the given angles, as given (the ankle is not recomputed and no angle is
/// clamped): knee, ankle and endpoint positions in H, m.
PlanarLegPose computeLegPose(const PlanarLegGeometry& geometry, const LegAngles& angles);

/// Endpoint p_HFoot (m) of a controlled leg: hip and knee as given, ankle by direct kinematics
/// (computeLevelPawAnkle). This is the map that inverse kinematics inverts.
Eigen::Vector2d computeFootPosition(const PlanarLegGeometry& geometry, double hip, double knee);

/// ∂p_HFoot/∂(hip, knee) of computeFootPosition, m/rad; column 0 hip, column 1 knee. Where the
/// ankle is clamped at a limit the paw turns with the shin; exactly on the switch (−(hip + knee)
/// equal to an ankle limit) the level-paw side is returned.
Eigen::Matrix2d computeFootJacobian(const PlanarLegGeometry& geometry, double hip, double knee);

}  // namespace leggen

// The robot as a tree of links and joints, in the frame robotics formats expect: the input of the
// URDF, SDF and MJCF exports (robot_export.h).
//
// The export frame is ROS's (REP 103): x forward, y left, z up. The engine's frame is x forward,
// y up, z right, so a vector (x, y, z) of ours is (x, −z, y) there (a proper rotation). Every
// joint is a hinge about −y in the export frame (our +z), so a positive angle swings the foot
// forward, as in the walk. Angles are radians, lengths metres, masses kilograms.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "leggen/robot/robot_model.h"

namespace leggen {

using ExportVec = std::array<double, 3>;

/// One rigid box part. Its frame is its joint's frame (the body's is its centre); the box, its
/// centre of mass and its inertia are offset from it by `p_LBox` and axis-aligned with it.
struct ExportLink {
  std::string name;   ///< "base_link", or the leg's name and the part: "FL_thigh", "FL_shin", "FL_paw"
  ExportVec size;     ///< full box extents in the export frame, m
  double mass;        ///< kg
  ExportVec inertia;  ///< principal moments about the box centre (Ixx, Iyy, Izz), kg·m²
  ExportVec p_LBox;   ///< box centre in the link frame, m
  bool foot;          ///< the leg's endpoint (touches the ground in a walk)
};

/// The hinge from `parent` to `child` (indices into RobotTree::links).
struct ExportJoint {
  std::string name;        ///< the leg's name and the joint: "FL_hip", "FL_knee", "FL_ankle"
  int parent;              ///< parent link
  int child;               ///< child link
  ExportVec p_PJoint;      ///< joint (and child link frame) origin in the parent link frame, m
  ExportVec axis;          ///< unit axis, the same in both frames (every part is axis-aligned at rest)
  double lower, upper;     ///< limits, rad
  double effort;           ///< the motor's maximum torque, N·m
  double velocity;         ///< the motor's maximum speed, rad/s
  bool followsHipAndKnee;  ///< an ankle kept parallel to the ground: angle = −(hip + knee)
};

struct RobotTree {
  std::string name;
  std::vector<ExportLink> links;    ///< base_link first, then per leg its parts from the hip down
  std::vector<ExportJoint> joints;  ///< per leg hip, knee[, ankle]: the walk's joint order
  double friction;                  ///< Coulomb μ between the robot and the ground
  double standingHeight;            ///< base_link origin above flat ground at the rest pose, m
  double startHeight;               ///< the same where a walk starts (feet just clear), m
};

/// `model` in the export frame, at its rest pose (every joint 0, legs straight down).
RobotTree robotTree(const RobotModel& model);

/// The export frame's vector of our (x, y, z): (x, −z, y).
constexpr ExportVec toExportFrame(const std::array<double, 3>& v) { return {v[0], -v[2], v[1]}; }

/// The joint names of `model` in the walk's order (leg-major: hip, knee[, ankle]), e.g. FL_hip.
std::vector<std::string> exportJointNames(const RobotModel& model);

}  // namespace leggen

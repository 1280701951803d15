// What the viewport draws at one instant: the robot's parts and their poses, the legs' endpoints
// (with which of them touch the ground), and the figures of the walk so far. Filled from
// WalkSamples (replay) or from restPose() (design preview); plain data, no Qt, no OpenGL.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "leggen/sim/robot_pose.h"
#include "leggen/sim/walk.h"

namespace leggen {

/// D, G, B and F of a walk from its start up to a moment (the paper's symbols, leggen/sim/fitness.h).
struct RunningFigures {
  double distance = 0.0;     ///< D, m
  double instability = 0.0;  ///< G, rad/s
  double contacts = 0.0;     ///< B, endpoints on the ground on average
  double fitness = 0.0;      ///< F
};

struct SceneFrame {
  double time = 0.0;                               ///< s since the walk started
  std::vector<PartPose> parts;                     ///< in robotParts() order
  std::vector<std::array<double, 3>> p_WEndpoint;  ///< per leg, m
  std::vector<int> touching;                       ///< per leg: 1 when on the ground
  RunningFigures figures;
};

/// The frame of `model` at its rest pose (t = 0, nothing walked yet).
SceneFrame restFrame(const RobotModel& model);
/// The same where a walk on `world` starts it (on its terrain: leggen/sim/start_height.h).
SceneFrame restFrame(const RobotModel& model, const WorldSpec& world);

/// The part that the ray (origin, unit direction; world frame, m) hits first, or −1. Each part
/// is its box (RobotPart::size) at its pose.
int pickPart(const std::vector<RobotPart>& parts, const std::vector<PartPose>& poses,
             const std::array<double, 3>& origin, const std::array<double, 3>& direction,
             double* hitDistance = nullptr);

/// "FL thigh: 0.050 × 0.160 × 0.050 m" (the box's x × y × z extents).
std::string describePart(const RobotPart& part);

}  // namespace leggen

// The robot's rigid parts and their poses, for drawing it (the viewport, video frames) and for
// tests. Parts come in one fixed order, the same as WalkSample::parts: the body first, then per
// leg its thigh, shin and (with a paw) paw.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "leggen/robot/robot_model.h"

namespace leggen {

enum class PartKind { Body, Thigh, Shin, Paw };

struct RobotPart {
  std::string name;  ///< "body", or the leg's name and the part, e.g. "FL thigh"
  PartKind kind;
  int leg;    ///< −1 for the body
  Vec3 size;  ///< full box extents x, y, z in the part's own frame, m
};

/// Where a part is: its box centre and orientation in the world frame.
struct PartPose {
  std::array<double, 3> p_W;  ///< m
  std::array<double, 4> q_W;  ///< unit quaternion (w, x, y, z)
};

/// The parts of `model`, in WalkSample::parts order.
std::vector<RobotPart> robotParts(const RobotModel& model);

/// The pose a walk starts from: every joint at 0 (legs straight down), feet just above flat
/// ground, body centre over the origin. Same order as robotParts.
std::vector<PartPose> restPose(const RobotModel& model);

}  // namespace leggen

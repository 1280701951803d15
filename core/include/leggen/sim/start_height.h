// Where a walk on a world starts the robot: at its rest pose, with its feet just clear of the
// highest ground under its footprint. The same figures the walk uses, for drawing the robot
// standing on a world before anything is walked (the workbench's design preview, a replay's
// first frame).
#pragma once

#include <vector>

#include "leggen/robot/robot_model.h"
#include "leggen/sim/robot_pose.h"
#include "leggen/sim/world_spec.h"

namespace leggen {

class Terrain;

/// How far the walk lifts the robot above its flat-ground start on `terrain`: the highest ground
/// under its body and legs at the origin, with a paw's margin around them, m.
double terrainUnderRobot(const Terrain& terrain, const RobotModel& model);
/// The same for `world` (0 for a flat world). Precondition: checkWorld(world) passes.
double terrainUnderRobot(const RobotModel& model, const WorldSpec& world);

/// The body centre's height where a walk on `world` starts it on its feet, m.
double walkStartHeight(const RobotModel& model, const WorldSpec& world);

/// The rest pose (as restPose) placed where a walk on `world` starts it.
std::vector<PartPose> restPose(const RobotModel& model, const WorldSpec& world);

}  // namespace leggen

// A gait as a joint schedule for a real robot (docs/export.md): JSON laid out as ROS's
// trajectory_msgs/JointTrajectory (joint_names; points with positions, velocities and
// time_from_start {sec, nanosec}), with each point's time in seconds beside it for a servo
// controller. Joint names as in the robot exports (FL_hip, ...), angles in radians.
#pragma once

#include <string>

#include "leggen/io/trajectory.h"
#include "leggen/robot/robot_model.h"

namespace leggen {

/// The joint angles `recorded` holds (one point per row, at its rate) as leggen.joint_trajectory/1
/// JSON text. Velocities are the angles' differences between neighbouring points (central;
/// one-sided at the ends), rad/s.
std::string jointTrajectoryJsonText(const RobotModel& model, const TrajectoryRecorder& recorded,
                                    double rateHz);

}  // namespace leggen

// A robot written for other robotics tools: URDF (ROS), SDF (Gazebo) and MJCF (MuJoCo), from the
// tree of robot_tree.h (the export frame: x forward, y left, z up). docs/export.md describes what
// each file holds and what it leaves out.
#pragma once

#include <string>

#include "leggen/robot/robot_model.h"

namespace leggen {

enum class RobotFormat { Urdf, Sdf, Mjcf };

/// "urdf", "sdf" or "mjcf".
std::string toString(RobotFormat format);
/// The format named `text` (as toString gives it). @throws InputError listing the formats.
RobotFormat parseRobotFormat(const std::string& text);
/// The usual file name ending: ".urdf", ".sdf", ".xml".
std::string fileExtension(RobotFormat format);

struct RobotExportOptions {
  double gravity = 9.81;  ///< m/s², MJCF's <option gravity>
  /// MJCF only: the simulation step, s.
  double timeStep = 0.001;
  /// MJCF only: every joint's actuator is a position servo, torque = kp (target − angle) − kv ·
  /// speed, clamped to ± the motor's maximum torque; a model of a hobby servo, not the walk's
  /// motor (docs/export.md).
  double servoKp = 200.0;  ///< N·m/rad
  double servoKv = 3.0;    ///< N·m·s/rad
};

/// The robot as text of `format`.
std::string robotExportText(const RobotModel& model, RobotFormat format, const RobotExportOptions& options);

/// Writes robotExportText to `path` through a temporary file and a rename. @throws InputError
/// when it cannot be written.
void exportRobot(const RobotModel& model, RobotFormat format, const RobotExportOptions& options,
                 const std::string& path);

}  // namespace leggen

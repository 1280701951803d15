// leggen-cli export: a robot as URDF, SDF or MJCF (leggen/export/robot_export.h, docs/export.md).
#include <cstdio>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/robot_argument.h"
#include "leggen/common/error.h"
#include "leggen/export/robot_export.h"
#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"

namespace leggen::cli {
namespace {

ArgParser exportParser() {
  ArgParser p("export", "--robot ROBOT --format urdf|sdf|mjcf [--out FILE] [options]",
              "Writes the robot for other robotics tools: URDF (ROS), SDF (Gazebo) or MJCF (MuJoCo),\n"
              "with its masses, box inertias, joint axes and limits, motor effort and speed, collision\n"
              "and visual boxes and friction. Frame: x forward, y left, z up. Joints are named after\n"
              "the legs (FL_hip, FL_knee, FL_ankle, ...). Without --out the file goes to standard output.");
  p.option("robot", "ROBOT",
           "Robot file, or the name of one that comes with the program: tetra_l3j, tetra_l2j, hexa_l3j, "
           "hexa_l2j.");
  p.option("format", "F", "urdf, sdf or mjcf.");
  p.option("out", "FILE", "File to write (through a temporary file and a rename).");
  p.option("params", "FILE", "Parameter file whose gravity MJCF uses (default: the built-in parameters).");
  p.option("time-step", "S", "MJCF: MuJoCo's time step, s (default 0.001).");
  p.option("servo-kp", "KP", "MJCF: the position servos' stiffness, N·m/rad (default 200).");
  p.option("servo-kv", "KV", "MJCF: the position servos' damping, N·m·s/rad (default 3).");
  return p;
}

double positiveNumber(const ParsedArgs& args, const std::string& flag, double fallback) {
  const double value = args.number(flag, fallback);
  if (!(value > 0.0)) throw InputError("--" + flag + ": must be > 0, got " + args.value(flag));
  return value;
}

}  // namespace

int exportCommand(const Args& rawArgs) {
  const ArgParser parser = exportParser();
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  if (!args.has("robot")) throw InputError("--robot: required (a robot file or a robot's name)");
  if (!args.has("format")) throw InputError("--format: required (urdf, sdf or mjcf)");
  const RobotFormat format = parseRobotFormat(args.value("format"));
  const RobotModel robot = loadRobot(robotArgument(args.value("robot")));
  const Params params = args.has("params") ? loadParams(args.value("params")) : defaultParams();
  RobotExportOptions options;
  options.gravity = params.physics.gravity;
  options.timeStep = positiveNumber(args, "time-step", options.timeStep);
  options.servoKp = positiveNumber(args, "servo-kp", options.servoKp);
  options.servoKv = positiveNumber(args, "servo-kv", options.servoKv);
  if (!args.has("out")) {
    std::cout << robotExportText(robot, format, options);
    return 0;
  }
  exportRobot(robot, format, options, args.value("out"));
  std::printf("%s: %s of %s (%d links, %d joints)\n", args.value("out").c_str(), toString(format).c_str(),
              robot.name().c_str(), 1 + robot.legCount() * robot.jointsPerLeg(),
              robot.legCount() * robot.jointsPerLeg());
  return 0;
}

}  // namespace leggen::cli

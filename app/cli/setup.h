// What several commands load the same way: the robot, the parameters with their overrides, and
// the gait method and pattern.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include "cli/args.h"

#include "leggen/control/gait.h"
#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"
#include "leggen/sim/walk.h"

namespace leggen::cli {

/// A walk's inputs as the command line gave them: the robot built, the parameters with their
/// overrides applied, and where each came from.
struct WalkFromFlags {
  std::string robotPath;
  RobotModel robot;
  std::string paramsSource;  ///< the file, or "built-in defaults"
  Params params;
  GaitMethod method = GaitMethod::Angles;
  GaitPattern pattern = GaitPattern::Trot;
  std::string worldPath;  ///< empty: the flat ground
  WorldSpec world;
};

/// The figures of a walk as the --json outputs print them: distance, instability, contacts,
/// fitness, simulated_time, fell, outcome, reason, samples (doubles in shortest round-trip form).
nlohmann::ordered_json walkFiguresJson(const WalkResult& result);

/// Adds --robot, --params, --method, --pattern, --set, --walk-time and --world to `parser`.
void addWalkOptions(ArgParser& parser);
/// Adds --world alone (commands that take no robot flags).
void addWorldOption(ArgParser& parser);
/// Loads and checks them. @throws InputError (every message names its file or flag).
WalkFromFlags loadWalkFromFlags(const ParsedArgs& args);
/// The world file --world names (a path, or the name of a world that comes with the program:
/// resources/worlds/NAME.json), read and checked; the flat world without --world.
/// @throws InputError naming the file and the field.
WorldSpec loadWorldFromFlag(const ParsedArgs& args, std::string* path = nullptr);
/// The file a --world value names: itself when it is a path (has a '/', ends in .json, or
/// exists), else the world of that name that comes with the program.
std::string worldArgument(const std::string& given);

/// The robots and methods a measurement covers: every --robot and --method given, or the four
/// paper robots (from the installed data or the source tree: robot_argument.h) and the three methods.
std::vector<std::string> robotsToMeasure(const ParsedArgs& args);
std::vector<GaitMethod> methodsToMeasure(const ParsedArgs& args);

}  // namespace leggen::cli

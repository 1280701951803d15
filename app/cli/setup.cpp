#include "cli/setup.h"

#include "cli/robot_argument.h"
#include "leggen/common/error.h"

namespace leggen::cli {

nlohmann::ordered_json walkFiguresJson(const WalkResult& r) {
  nlohmann::ordered_json out;
  out["distance"] = r.distance;
  out["instability"] = r.instability;
  out["contacts"] = r.contacts;
  out["fitness"] = r.fitness;
  out["simulated_time"] = r.simulatedTime;
  out["fell"] = r.outcome == WalkOutcome::Fell;
  out["outcome"] = toString(r.outcome);
  out["reason"] = r.reason;
  out["samples"] = r.samples;
  return out;
}

void addWalkOptions(ArgParser& p) {
  p.option("robot", "FILE",
           "Robot file (required), e.g. robots/tetra_l3j.json, or the name of one that comes "
           "with the program: tetra_l3j, tetra_l2j, hexa_l3j, hexa_l2j.");
  p.option("params", "FILE",
           "Parameter file; default: the built-in paper parameters (resources/params/paper.json).");
  p.option("method", "M", "Gait method: angles, locus or ellipse (default angles).");
  p.option("pattern", "P", "Gait pattern: trot or walk (default trot).");
  p.option("set", "KEY=VALUE", "Override a parameter, e.g. walk.time=10 or physics.time_step=0.005.", true);
  p.option("walk-time", "S", "Walk time in seconds (same as --set walk.time=S).");
  addWorldOption(p);
}

void addWorldOption(ArgParser& p) {
  p.option("world", "FILE",
           "World file to walk in (docs/world-file.md), or the name of one that comes with the "
           "program: flat, slope_up_5, slope_down_5, steps_2cm, rough_1cm, obstacles, "
           "low_friction_patch. Default: the flat ground.");
}

std::string worldArgument(const std::string& given) {
  return dataFileArgument(given, "resources/worlds", "flat.json", "--world", "world");
}

WorldSpec loadWorldFromFlag(const ParsedArgs& args, std::string* path) {
  if (!args.has("world")) return WorldSpec{};
  const std::string file = worldArgument(args.value("world"));
  if (path) *path = file;
  return readWorldSpec(file);
}

WalkFromFlags loadWalkFromFlags(const ParsedArgs& args) {
  if (!args.has("robot")) throw InputError("--robot: required (a robot file, e.g. robots/tetra_l3j.json)");
  const std::string robot = robotArgument(args.value("robot"));
  WalkFromFlags setup{
      robot, loadRobot(robot), "built-in defaults", defaultParams(), GaitMethod::Angles, GaitPattern::Trot,
      "",    WorldSpec{}};
  if (args.has("params")) {
    setup.paramsSource = args.value("params");
    setup.params = loadParams(setup.paramsSource);
  }
  for (const std::string& assignment : args.all("set")) applyOverride(setup.params, assignment);
  if (args.has("walk-time")) {
    const double time = args.number("walk-time", 0.0);
    if (!(time > 0.0)) throw InputError("--walk-time: must be > 0 s, got " + args.value("walk-time"));
    setup.params.walk.time = time;
  }
  checkParams(setup.params, setup.paramsSource + " with the command-line overrides");
  setup.method = parseGaitMethod(args.value("method", "angles"), "--method");
  setup.pattern = parseGaitPattern(args.value("pattern", "trot"), "--pattern");
  setup.world = loadWorldFromFlag(args, &setup.worldPath);
  if (std::string why; !gaitCombinationAllowed(setup.method, setup.pattern, &why))
    throw InputError("--pattern " + toString(setup.pattern) + ": " + why + "; use --pattern trot");
  return setup;
}

std::vector<std::string> robotsToMeasure(const ParsedArgs& args) {
  std::vector<std::string> robots;
  for (const std::string& given : args.all("robot")) robots.push_back(robotArgument(given));
  if (robots.empty())
    for (const char* name : {"hexa_l3j", "hexa_l2j", "tetra_l3j", "tetra_l2j"})
      robots.push_back(robotArgument(name));
  return robots;
}

std::vector<GaitMethod> methodsToMeasure(const ParsedArgs& args) {
  std::vector<GaitMethod> methods;
  for (const std::string& m : args.all("method")) methods.push_back(parseGaitMethod(m, "--method"));
  if (methods.empty()) methods = {GaitMethod::Angles, GaitMethod::Locus, GaitMethod::Ellipse};
  return methods;
}

}  // namespace leggen::cli

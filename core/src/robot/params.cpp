#include <algorithm>
#include <cmath>

#include "io/json_archive.h"
#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"
#include "leggen/robot/param_catalog.h"
#include "leggen/robot/params.h"
#include "robot/params_visit.h"

namespace leggen {
namespace {

constexpr const char* kParamsSchema = "leggen.params/2";
constexpr const char* kFirstParamsSchema = "leggen.params/1";
// What a walk may ask for in physics steps (some hours of CPU for a hexapod): beyond it a
// walk would not end in any useful time.
constexpr double kMaxWalkSteps = 1e8;

}  // namespace

Params firstSchemaDefaults() {
  Params p;
  p.gait.speedRule = SpeedRule::ServoFraction;
  p.gait.ellipseLayout = EllipseLayout::Assisted;
  p.physics.frictionDirections = FrictionDirections::Fixed;
  p.verify.timeStep = 0.0;
  return p;
}

void checkParams(const Params& p, const std::string& source) {
  std::vector<InputProblem> problems;
  auto report = [&](const char* field, const std::string& what) {
    problems.push_back({source, field, what});
  };
  try {
    validateSettings(p.optimizer);
  } catch (const InputError& e) {
    for (InputProblem problem : e.details()) {
      problem.file = source;
      problems.push_back(std::move(problem));
    }
  }
  if (p.gait.states % 2 != 0)
    report("gait.states",
           "must be even (half the states are learned, half mirrored), got " + std::to_string(p.gait.states));
  if (p.gait.velocityMin > p.gait.velocityMax)
    report("gait.velocity_min", "must be <= gait.velocity_max (" + io::formatNumber(p.gait.velocityMax) +
                                    "), got " + io::formatNumber(p.gait.velocityMin));
  const double ratio = p.physics.controlPeriod / p.physics.timeStep;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
    report("physics.control_period", "must be a whole multiple of physics.time_step (" +
                                         io::formatNumber(p.physics.timeStep) + " s), got " +
                                         io::formatNumber(p.physics.controlPeriod) + " s");
  for (int i = 0; p.verify.timeStep > 0.0 && i < p.verify.steps; ++i) {
    const double step = p.verify.timeStep / (1 << i);
    const double r = p.physics.controlPeriod / step;
    if (std::abs(r - std::round(r)) > 1e-9 * r || std::round(r) < 1) {
      report("verify.time_step", "every reference step (" + io::formatNumber(step) +
                                     " s here) must divide physics.control_period (" +
                                     io::formatNumber(p.physics.controlPeriod) + " s), got " +
                                     io::formatNumber(p.verify.timeStep) + " s");
      break;
    }
  }
  const double finest = p.verify.timeStep > 0.0
                            ? std::min(p.physics.timeStep, p.verify.timeStep / (1 << (p.verify.steps - 1)))
                            : p.physics.timeStep;
  if (p.walk.time / finest > kMaxWalkSteps)
    report("walk.time", "a walk may take at most " + io::formatNumber(kMaxWalkSteps) + " physics steps; " +
                            io::formatNumber(p.walk.time) + " s at " + io::formatNumber(finest) +
                            " s per step" +
                            (finest < p.physics.timeStep ? " (the reference check's finest step)" : "") +
                            " would take " + io::formatNumber(std::ceil(p.walk.time / finest)));
  if (p.walk.time < p.physics.timeStep)
    report("walk.time", "must be at least one time step (" + io::formatNumber(p.physics.timeStep) +
                            " s), got " + io::formatNumber(p.walk.time) + " s");
  if (!problems.empty()) throw InputError(std::move(problems));
}

namespace {

void readInto(Params& params, const io::Json& json, const std::string& source) {
  std::vector<InputProblem> problems;
  io::JsonReader reader(json, source, "", problems);
  std::string schema = kParamsSchema;
  reader.field("schema", schema, kOpt);
  if (schema == kFirstParamsSchema) {
    // A file of the first schema means that schema's defaults for what it leaves out.
    const Params first = firstSchemaDefaults();
    params.gait.speedRule = first.gait.speedRule;
    params.gait.ellipseLayout = first.gait.ellipseLayout;
    params.physics.frictionDirections = first.physics.frictionDirections;
    params.verify = first.verify;
  } else if (schema != kParamsSchema) {
    reader.problem("schema", std::string("must be \"") + kParamsSchema + "\" (or the older \"" +
                                 kFirstParamsSchema + "\"), got \"" + schema + "\"");
  }
  visit(reader, params);
  reader.finish();
  if (!problems.empty()) throw InputError(std::move(problems));
}

}  // namespace

Params parseParams(const std::string& text, const std::string& source) {
  Params params = defaultParams();
  readInto(params, io::parseJson(text, source), source);
  checkParams(params, source);
  return params;
}

Params loadParams(const std::string& path) {
  Params params = defaultParams();
  readInto(params, io::readJsonFile(path), path);
  checkParams(params, path);
  return params;
}

void applyOverride(Params& params, const std::string& assignment) {
  const std::string source = "--set " + assignment;
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw InputError(source + ": must have the form section.key=value, e.g. ga.population=10");
  const std::string section = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string text = assignment.substr(eq + 1);
  if (!findParam(section + "." + key)) {
    const std::vector<std::string> similar = similarParams(section + "." + key);
    std::string hint;
    for (std::size_t i = 0; i < similar.size() && i < 3; ++i)
      hint += (i ? " or " : "; did you mean ") + similar[i];
    throw InputError(std::vector<InputProblem>{
        {source, section + "." + key,
         "unknown parameter" + (hint.empty() ? "" : hint + "?") + " (leggen-cli params lists every one)"}});
  }
  try {
    // A value that is not JSON (a bare word) is taken as a string: walk.time=5, physics.stepper=step.
    io::Json value;
    try {
      value = io::Json::parse(text);
    } catch (const io::Json::parse_error&) {
      value = text;
    }
    io::Json patch;
    patch[section][key] = value;
    readInto(params, patch, source);
  } catch (const io::Json::exception& e) {
    // A number beyond a double's range, text that is not UTF-8: no value a parameter can take.
    throw InputError(
        "--set " + section + "." + key + ": not a value any parameter takes (" +
        (dynamic_cast<const io::Json::out_of_range*>(&e) ? "a number out of range" : "not UTF-8 text") + ")");
  }
}

std::string paramsToJsonText(const Params& params) { return io::toJsonText(kParamsSchema, params); }

void saveParams(const Params& params, const std::string& path) {
  writeFileAtomically(path, paramsToJsonText(params));
}

}  // namespace leggen

#include <algorithm>
#include <cmath>

#include "leggen/atomic_file.h"
#include "io/json_archive.h"
#include "leggen/error.h"
#include "leggen/params.h"

namespace leggen {
namespace {

constexpr const char* kParamsSchema = "leggen.params/2";
constexpr const char* kFirstParamsSchema = "leggen.params/1";
constexpr io::Need kOpt = io::Need::Optional;
// What a walk may ask for: a day of simulated time, and 1e8 physics steps (some hours of CPU for
// a hexapod). Beyond these a walk would not end in any useful time, or its step count overflow.
constexpr double kMaxWalkTime = 86400.0;
constexpr double kMaxWalkSteps = 1e8;

}  // namespace

template <class A>
void visit(A& a, GaSettings& s) {
  a.field("crossover", s.crossover, kOpt, io::within(0.0, 1.0, ""));
  a.field("mutation", s.mutation, kOpt, io::within(0.0, 1.0, ""));
  a.field("population", s.population, kOpt, io::within(1, 100000, ""));
  a.field("generations", s.generations, kOpt, io::within(0, 1000000, ""));
  a.choice("scaling", s.scaling, kOpt,
           {{"shift", ScalingMode::Shift}, {"faithful", ScalingMode::Faithful}});
  a.field("elitism", s.elitism, kOpt);
}

template <class A>
void visit(A& a, CmaEsSettings& s) {
  a.field("population", s.population, kOpt, io::within(0, 100000, ""));
  a.field("sigma0", s.sigma0, kOpt, io::Rule{0.0, 0.5, true, false, ""});
}

// The optimizer's kind and budget live in their own section; its settings in "ga" and "cmaes".
struct OptimizerChoice {
  OptimizerSettings& s;
};

template <class A>
void visit(A& a, OptimizerChoice& c) {
  a.choice("kind", c.s.kind, kOpt, {{"ga", OptimizerKind::Ga}, {"cmaes", OptimizerKind::CmaEs}});
  double budget = static_cast<double>(c.s.maxEvaluations);
  a.field("max_evaluations", budget, kOpt, io::within(0, 1e12, ""));
  c.s.maxEvaluations = static_cast<std::int64_t>(budget);
}

template <class A>
void visit(A& a, GaitParams& s) {
  a.field("states", s.states, kOpt, io::within(2, 64, ""));
  a.field("velocity_min", s.velocityMin, kOpt, io::within(0.0, 1.0, ""));
  a.field("velocity_max", s.velocityMax, kOpt, io::within(0.0, 1.0, ""));
  a.choice("speed_rule", s.speedRule, kOpt,
           {{"paper", SpeedRule::Paper}, {"servo_fraction", SpeedRule::ServoFraction}});
  a.choice("ellipse_layout", s.ellipseLayout, kOpt,
           {{"paper", EllipseLayout::Paper}, {"assisted", EllipseLayout::Assisted}});
  a.field("state_time_limit", s.stateTimeLimit, kOpt, io::positive("s"));
  a.field("arrival_tolerance_deg", s.arrivalToleranceDeg, kOpt, io::Rule{0.0, 90.0, true, false, "deg"});
}

template <class A>
void visit(A& a, WalkParams& s) {
  a.field("time", s.time, kOpt, io::Rule{0.0, kMaxWalkTime, true, false, "s"});
  a.field("fall_time", s.fallTime, kOpt, io::positive("s"));
  // Bounded so that a generation's mean and deviation stay finite (an F is of order 1 to 10).
  a.field("failure_fitness", s.failureFitness, kOpt, io::within(-1e6, 1e6, ""));
  a.field("max_linear_speed", s.maxLinearSpeed, kOpt, io::positive("m/s"));
  a.field("max_angular_speed", s.maxAngularSpeed, kOpt, io::positive("rad/s"));
}

template <class A>
void visit(A& a, PhysicsParams& s) {
  a.choice("stepper", s.stepper, kOpt, {{"step", Stepper::Step}, {"quickstep", Stepper::QuickStep}});
  a.field("quickstep_iterations", s.quickStepIterations, kOpt, io::within(1, 10000, ""));
  a.field("time_step", s.timeStep, kOpt, io::Rule{0.0, 0.1, true, false, "s"});
  a.field("control_period", s.controlPeriod, kOpt, io::Rule{0.0, 1.0, true, false, "s"});
  a.field("gravity", s.gravity, kOpt, io::atLeast(0.0, "m/s²"));
  a.field("contact_stiffness", s.contactStiffness, kOpt, io::positive("N/m"));
  a.field("contact_damping", s.contactDamping, kOpt, io::atLeast(0.0, "N·s/m"));
  a.field("joint_stiffness", s.jointStiffness, kOpt, io::positive("N/m"));
  a.field("joint_damping", s.jointDamping, kOpt, io::atLeast(0.0, "N·s/m"));
  a.field("max_contacts", s.maxContacts, kOpt, io::within(1, 8, ""));
  a.choice("friction_directions", s.frictionDirections, kOpt,
           {{"slip", FrictionDirections::Slip}, {"fixed", FrictionDirections::Fixed}});
}

template <class A>
void visit(A& a, NoiseParams& s) {
  a.field("friction", s.friction, kOpt, io::within(0.0, 0.9, ""));
  a.field("contact_softness", s.contactSoftness, kOpt, io::within(0.0, 0.9, ""));
  a.field("time_step_subdivisions", s.timeStepSubdivisions, kOpt, io::within(0, 16, ""));
  a.field("seed", s.seed, kOpt, io::within(0, 2147483647, ""));
}

template <class A>
void visit(A& a, VerifyParams& s) {
  a.field("time_step", s.timeStep, kOpt, io::within(0.0, 0.1, "s"));
  a.field("steps", s.steps, kOpt, io::within(1, 8, ""));
}

template <class A>
void visit(A& a, SensorParams& s) {
  a.choice("gyroscope", s.gyroscope, kOpt, {{"body", GyroFrame::Body}, {"world", GyroFrame::World}});
}

template <class A>
void visit(A& a, Params& s) {
  OptimizerChoice choice{s.optimizer};
  a.object("optimizer", choice, kOpt);
  a.object("ga", s.optimizer.ga, kOpt);
  a.object("cmaes", s.optimizer.cmaes, kOpt);
  a.object("gait", s.gait, kOpt);
  a.object("walk", s.walk, kOpt);
  a.object("physics", s.physics, kOpt);
  a.object("sensors", s.sensors, kOpt);
  a.object("verify", s.verify, kOpt);
  a.object("noise", s.noise, kOpt);
}

Params firstSchemaDefaults() {
  Params p;
  p.gait.speedRule = SpeedRule::ServoFraction;
  p.gait.ellipseLayout = EllipseLayout::Assisted;
  p.physics.frictionDirections = FrictionDirections::Fixed;
  p.verify.timeStep = 0.0;
  return p;
}

void checkParams(const Params& p, const std::string& source) {
  std::vector<std::string> problems;
  auto report = [&](const std::string& what) { problems.push_back(source + ": " + what); };
  try {
    validateSettings(p.optimizer);
  } catch (const InputError& e) {
    for (const std::string& problem : e.problems()) report(problem);
  }
  if (p.gait.states % 2 != 0)
    report("gait.states: must be even (half the states are learned, half mirrored), got " +
           std::to_string(p.gait.states));
  if (p.gait.velocityMin > p.gait.velocityMax)
    report("gait.velocity_min: must be <= gait.velocity_max (" +
           io::formatNumber(p.gait.velocityMax) + "), got " + io::formatNumber(p.gait.velocityMin));
  const double ratio = p.physics.controlPeriod / p.physics.timeStep;
  if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
    report("physics.control_period: must be a whole multiple of physics.time_step (" +
           io::formatNumber(p.physics.timeStep) + " s), got " +
           io::formatNumber(p.physics.controlPeriod) + " s");
  for (int i = 0; p.verify.timeStep > 0.0 && i < p.verify.steps; ++i) {
    const double step = p.verify.timeStep / (1 << i);
    const double r = p.physics.controlPeriod / step;
    if (std::abs(r - std::round(r)) > 1e-9 * r || std::round(r) < 1) {
      report("verify.time_step: every reference step (" + io::formatNumber(step) +
             " s here) must divide physics.control_period (" +
             io::formatNumber(p.physics.controlPeriod) + " s), got " +
             io::formatNumber(p.verify.timeStep) + " s");
      break;
    }
  }
  const double finest =
      p.verify.timeStep > 0.0 ? std::min(p.physics.timeStep, p.verify.timeStep / (1 << (p.verify.steps - 1)))
                              : p.physics.timeStep;
  if (p.walk.time / finest > kMaxWalkSteps)
    report("walk.time: a walk may take at most " + io::formatNumber(kMaxWalkSteps) +
           " physics steps; " + io::formatNumber(p.walk.time) + " s at " + io::formatNumber(finest) +
           " s per step" + (finest < p.physics.timeStep ? " (the reference check's finest step)" : "") +
           " would take " + io::formatNumber(std::ceil(p.walk.time / finest)));
  if (p.walk.time < p.physics.timeStep)
    report("walk.time: must be at least one time step (" + io::formatNumber(p.physics.timeStep) +
           " s), got " + io::formatNumber(p.walk.time) + " s");
  if (!problems.empty()) throw InputError(std::move(problems));
}

namespace {

void readInto(Params& params, const io::Json& json, const std::string& source) {
  std::vector<std::string> problems;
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
    throw InputError("--set " + section + "." + key + ": not a value any parameter takes (" +
                     (dynamic_cast<const io::Json::out_of_range*>(&e) ? "a number out of range"
                                                                       : "not UTF-8 text") +
                     ")");
  }
}

std::string paramsToJsonText(const Params& params) { return io::toJsonText(kParamsSchema, params); }

void saveParams(const Params& params, const std::string& path) {
  writeFileAtomically(path, paramsToJsonText(params));
}

}  // namespace leggen

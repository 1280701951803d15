#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "leggen/robot/params.h"
#include "test_support.h"

namespace leggen {
namespace {

using ::testing::HasSubstr;
using testing::inputErrorOf;

// The shipped paper file is the built-in default, value for value (the paper's table included).
TEST(ParamsFileTest, PaperFileEqualsBuiltInDefaults) {
  const Params paper = loadParams(testing::repoPath("resources/params/paper.json"));
  EXPECT_EQ(paramsToJsonText(paper), paramsToJsonText(defaultParams()));
  EXPECT_EQ(paper.optimizer.ga.crossover, 0.60);
  EXPECT_EQ(paper.optimizer.ga.mutation, 0.05);
  EXPECT_EQ(paper.optimizer.ga.population, 50);
  EXPECT_EQ(paper.optimizer.ga.generations, 100);
  EXPECT_EQ(paper.gait.states, 4);
  EXPECT_EQ(paper.walk.time, 60.0);
  EXPECT_EQ(paper.gait.velocityMin, 0.0);
  EXPECT_EQ(paper.gait.velocityMax, 1.0);
}

TEST(ParamsFileTest, PartialFileKeepsOtherDefaults) {
  const Params p = parseParams(R"({"walk": {"time": 5}, "physics": {"stepper": "quickstep"}})", "p.json");
  EXPECT_EQ(p.walk.time, 5.0);
  EXPECT_EQ(p.physics.stepper, Stepper::QuickStep);
  EXPECT_EQ(p.walk.fallTime, defaultParams().walk.fallTime);
  EXPECT_EQ(p.optimizer.ga.population, 50);
}

TEST(ParamsFileTest, BadValuesAreLocated) {
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"ga": {"mutation": 1.5}})", "p.json"); }),
              HasSubstr("p.json: ga.mutation: must be within [0, 1], got 1.5"));
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"gait": {"stats": 4}})", "p.json"); }),
              HasSubstr("p.json: gait.stats: unknown field"));
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"gait": {"states": 3}})", "p.json"); }),
              HasSubstr("p.json: gait.states: must be even"));
  EXPECT_THAT(
      inputErrorOf([] { parseParams(R"({"gait": {"velocity_min": 0.8, "velocity_max": 0.5}})", "p.json"); }),
      HasSubstr("gait.velocity_min: must be <= gait.velocity_max"));
  EXPECT_THAT(inputErrorOf([] {
                parseParams(R"({"physics": {"time_step": 0.01, "control_period": 0.015}})", "p.json");
              }),
              HasSubstr("physics.control_period: must be a whole multiple of physics.time_step"));
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"physics": {"stepper": "fast"}})", "p.json"); }),
              HasSubstr("physics.stepper: must be one of step, quickstep; got \"fast\""));
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"schema": "leggen.robot/1"})", "p.json"); }),
              HasSubstr("p.json: schema: must be \"leggen.params/2\" (or the older \"leggen.params/1\")"));
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"gait": {"speed_rule": "fast"}})", "p.json"); }),
              HasSubstr("gait.speed_rule: must be one of paper, servo_fraction; got \"fast\""));
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"physics": {"friction_directions": "x"}})", "p.json"); }),
              HasSubstr("physics.friction_directions: must be one of slip, fixed; got \"x\""));
  // Walks that could not end: more than a day, or more than 1e8 steps (1e8 steps of 1e-9 s are
  // 0.1 s; at the default 0.01 s, 1e8 steps are 1e6 s, beyond the day).
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"walk": {"time": 1e17}})", "p.json"); }),
              HasSubstr("walk.time: must be within (0, 86400] s, got 1e+17"));
  EXPECT_THAT(inputErrorOf([] {
                parseParams(R"({"physics": {"time_step": 1e-9, "control_period": 0.01}})", "p.json");
              }),
              HasSubstr("walk.time: a walk may take at most 1e+08 physics steps; 60 s at 1e-09 s per step"));
  // The reference check's finest step counts too: 40 000 s at 0.0005 s are 8e7 steps, 50 000 s 1e8.
  EXPECT_NO_THROW(parseParams(R"({"walk": {"time": 40000}})", "p.json"));
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"walk": {"time": 50001}})", "p.json"); }),
              HasSubstr("(the reference check's finest step)"));
  // 0.003 s: its halves (0.0015, 0.00075 s) do not divide the 0.01 s control period.
  EXPECT_THAT(inputErrorOf([] { parseParams(R"({"verify": {"time_step": 0.003}})", "p.json"); }),
              HasSubstr("verify.time_step: every reference step (0.003 s here) must divide "
                        "physics.control_period (0.01 s)"));
}

// The paper's method, slip-aligned friction and the reference check are the defaults of the
// current schema; a file of the first schema keeps the first schema's defaults for what it does
// not say (so every run folder made before walks as it did), and says what it does say.
TEST(ParamsFileTest, FirstSchemaFilesKeepTheirDefaults) {
  const Params now = parseParams(R"({"schema": "leggen.params/2"})", "p.json");
  EXPECT_EQ(now.gait.speedRule, SpeedRule::Paper);
  EXPECT_EQ(now.gait.ellipseLayout, EllipseLayout::Paper);
  EXPECT_EQ(now.physics.frictionDirections, FrictionDirections::Slip);
  EXPECT_EQ(now.verify.timeStep, 0.002);
  EXPECT_EQ(now.verify.steps, 3);
  const Params first = parseParams(R"({"schema": "leggen.params/1", "walk": {"time": 5}})", "p.json");
  EXPECT_EQ(first.gait.speedRule, SpeedRule::ServoFraction);
  EXPECT_EQ(first.gait.ellipseLayout, EllipseLayout::Assisted);
  EXPECT_EQ(first.physics.frictionDirections, FrictionDirections::Fixed);
  EXPECT_EQ(first.verify.timeStep, 0.0);
  EXPECT_EQ(first.walk.time, 5.0);
  const Params said =
      parseParams(R"({"schema": "leggen.params/1", "gait": {"speed_rule": "paper"}})", "p.json");
  EXPECT_EQ(said.gait.speedRule, SpeedRule::Paper);
  EXPECT_EQ(said.gait.ellipseLayout, EllipseLayout::Assisted);
  // What a file of the first schema was written with reads back as it was.
  const Params roundTrip = parseParams(paramsToJsonText(first), "p.json");
  EXPECT_EQ(roundTrip.gait.speedRule, SpeedRule::ServoFraction);
  EXPECT_EQ(roundTrip.physics.frictionDirections, FrictionDirections::Fixed);
}

TEST(ParamsFileTest, OverridesApplyOrReportTheFlag) {
  {
    Params q = defaultParams();
    EXPECT_THAT(inputErrorOf([&] { applyOverride(q, "walk.time=1e999"); }),
                HasSubstr("--set walk.time: not a value any parameter takes (a number out of range)"));
    EXPECT_THAT(inputErrorOf([&] { applyOverride(q, "physics.stepper=\xff\xfe"); }),
                HasSubstr("--set physics.stepper: not a value any parameter takes (not UTF-8 text)"));
  }
  Params p = defaultParams();
  applyOverride(p, "ga.population=10");
  applyOverride(p, "physics.stepper=quickstep");
  applyOverride(p, "walk.time=2.5");
  EXPECT_EQ(p.optimizer.ga.population, 10);
  EXPECT_EQ(p.physics.stepper, Stepper::QuickStep);
  EXPECT_EQ(p.walk.time, 2.5);
  EXPECT_THAT(inputErrorOf([&] { applyOverride(p, "ga.populaton=10"); }),
              HasSubstr("--set ga.populaton=10: ga.populaton: unknown parameter; did you mean "
                        "ga.population? (leggen-cli params lists every one)"));
  // A name of another section is offered too; a key far from every parameter gets no guess.
  EXPECT_THAT(inputErrorOf([&] { applyOverride(p, "ga.sigma0=0.2"); }),
              HasSubstr("ga.sigma0: unknown parameter; did you mean cmaes.sigma0?"));
  EXPECT_THAT(inputErrorOf([&] { applyOverride(p, "walk.speedometer=1"); }),
              HasSubstr("walk.speedometer: unknown parameter (leggen-cli params lists every one)"));
  EXPECT_THAT(inputErrorOf([&] { applyOverride(p, "ga.population=ten"); }),
              HasSubstr("ga.population: must be a number, got a string"));
  EXPECT_THAT(inputErrorOf([&] { applyOverride(p, "population"); }),
              HasSubstr("must have the form section.key=value"));
  EXPECT_EQ(p.optimizer.ga.population, 10);  // a rejected override changes nothing
}

TEST(ParamsFileTest, SaveAndLoadRoundTrips) {
  Params p = defaultParams();
  p.physics.timeStep = 0.005;
  p.sensors.gyroscope = GyroFrame::World;
  const std::string path = ::testing::TempDir() + "/params_roundtrip.json";
  saveParams(p, path);
  EXPECT_EQ(paramsToJsonText(loadParams(path)), paramsToJsonText(p));
}

}  // namespace
}  // namespace leggen

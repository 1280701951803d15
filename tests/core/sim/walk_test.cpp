#include "leggen/sim/walk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <ode/ode.h>
#include <nlohmann/json.hpp>

#include "control/servo.h"
#include "io/json_archive.h"
#include "leggen/control/genome_file.h"
#include "ode_message_guard.h"
#include "test_support.h"
#include "walk_checks.h"

namespace leggen {
namespace {

RobotModel robot(const std::string& name) { return loadRobot(testing::repoPath("robots/" + name + ".json")); }

// Servoes every hip and knee to fixed angles.
class HoldController : public GaitController {
 public:
  HoldController(double hip, double knee, double maxSpeed) : m_hip(hip), m_knee(knee), m_max(maxSpeed) {}
  void control(double, std::span<const double> q, std::span<double> v) override {
    for (std::size_t i = 0; i < q.size(); ++i)
      v[i] = servoVelocity((i % 2 == 0 ? m_hip : m_knee) - q[i], m_max, 0.01);
  }

 private:
  double m_hip, m_knee, m_max;
};

class StandingTest : public ::testing::TestWithParam<const char*> {};

// With every joint held at 0 the robot stands on straight legs: its body centre settles at the
// standing height worked out from the dimensions (thigh + shin [+ paw] below the hip),
// every endpoint touches the ground (B = L), it does not drift and it does not fall.
// The body sinks by the contacts' compliance only: weight / (contact points × kp) is of the
// order of 1e-5 m here, so 1 mm is a generous bound (and the 1 mm start clearance is gone).
TEST_P(StandingTest, StandsAtItsStandingHeight) {
  const RobotModel m = robot(GetParam());
  Params params = defaultParams();
  params.walk.time = 5.0;
  HoldController hold(0.0, 0.0, m.spec().motors.maxSpeed);
  double lastHeight = 0.0;
  double minTouching = 1e9;
  WalkOptions options;
  options.onSample = [&](const WalkSample& s) {
    lastHeight = s.p_WBody[1];
    if (s.time > 0.5) {
      int touching = 0;
      for (int t : s.touching) touching += t;
      minTouching = std::min<double>(minTouching, touching);
    }
  };
  const WalkResult r = runWalk(m, params, hold, options);
  EXPECT_EQ(r.outcome, WalkOutcome::Completed) << r.reason;
  EXPECT_NEAR(lastHeight, m.standingHeight(), 1e-3);
  EXPECT_EQ(minTouching, m.legCount());
  EXPECT_NEAR(r.contacts, m.legCount(), 0.05);  // all down but for the first drop of 1 mm
  EXPECT_LT(std::abs(r.distance), 1e-3);
  EXPECT_LT(r.instability, 0.05);
}

INSTANTIATE_TEST_SUITE_P(PaperRobots, StandingTest, ::testing::ValuesIn(testing::kPaperRobots));

// Upside down, no endpoint can touch the ground: the fall rule stops the walk just after the
// fall time (1 s), within a control period.
TEST(WalkTest, UpsideDownRobotTriggersTheFallRule) {
  const RobotModel m = robot("tetra_l3j");
  Params params = defaultParams();
  HoldController hold(0.0, 0.0, m.spec().motors.maxSpeed);
  WalkOptions options;
  options.upsideDown = true;
  const WalkResult r = runWalk(m, params, hold, options);
  EXPECT_EQ(r.outcome, WalkOutcome::Fell);
  EXPECT_GT(r.simulatedTime, 1.0);
  EXPECT_LE(r.simulatedTime, 1.0 + params.physics.timeStep + 1e-9);
  EXPECT_EQ(r.contacts, 0.0);
  EXPECT_TRUE(std::isfinite(r.fitness));
}

// The project's sign convention: a positive hip angle swings the foot forward (+x).
TEST(WalkTest, PositiveHipAngleSwingsTheFootForward) {
  const RobotModel m = robot("hexa_l3j");
  Params params = defaultParams();
  params.walk.time = 1.0;
  HoldController hold(0.3, 0.0, m.spec().motors.maxSpeed);
  double hipAngle = 0.0, footAheadOfHip = 0.0;
  WalkOptions options;
  options.onSample = [&](const WalkSample& s) {
    hipAngle = s.joints[0];
    // Leg 0 (FL): foot x relative to its hip, in the world (the body stays nearly level).
    footAheadOfHip = s.p_WEndpoint[0][0] - (s.p_WBody[0] + m.legs()[0].p_BHip[0]);
  };
  runWalk(m, params, hold, options);
  EXPECT_NEAR(hipAngle, 0.3, 0.02);
  // Foot under the ankle at 0.30 m × sin(0.3) = 0.089 m ahead of the hip.
  EXPECT_NEAR(footAheadOfHip, 0.30 * std::sin(0.3), 0.02);
}

std::vector<double> seededGenome(const RobotModel& m, const Params& p, std::uint64_t seed) {
  Rng rng(seed);
  return randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, m, p), rng);
}

TEST(WalkTest, SameGenomeTwiceIsBitIdentical) {
  const RobotModel m = robot("hexa_l2j");
  Params params = defaultParams();
  params.walk.time = 20.0;
  const std::vector<double> genome = seededGenome(m, params, 11);
  testing::expectWalksTwiceIdentically(m, params, GaitMethod::Angles, GaitPattern::Trot, genome);
}

// Two separate processes (leggen-cli simulate) and this one agree to the last bit. The CLI prints
// doubles with enough digits to read back exactly.
TEST(WalkTest, SeparateProcessesAreBitIdentical) {
  const RobotModel m = robot("tetra_l3j");
  Params params = defaultParams();
  params.walk.time = 20.0;
  const WalkResult here =
      runWalk(m, params, GaitMethod::Angles, GaitPattern::Trot, seededGenome(m, params, 5));
  const std::string command = std::string(LEG_CLI_PATH) + " simulate --robot " +
                              testing::repoPath("robots/tetra_l3j.json") +
                              " --random-genome --seed 5 --walk-time 20 --json";
  for (int run = 0; run < 2; ++run) {
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
    ASSERT_TRUE(pipe);
    std::string output;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe.get())) output += buffer;
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(output);
    EXPECT_EQ(j["distance"].get<double>(), here.distance) << output;
    EXPECT_EQ(j["instability"].get<double>(), here.instability);
    EXPECT_EQ(j["contacts"].get<double>(), here.contacts);
    EXPECT_EQ(j["fitness"].get<double>(), here.fitness);
    EXPECT_EQ(j["fell"].get<bool>(), here.outcome == WalkOutcome::Fell);
  }
}

// A robot within every field's range that ODE's solver cannot handle: a 10 t paw on a 1 g shin
// (tests/data/mass_ratio_robot.json). ODE fails its own check in the first step of the genome
// of seed 3; the walk ends as blown up with ODE's message, the failure fitness and no time
// simulated, and the process goes on: a walk after it gives what it gave before it.
TEST(WalkTest, AnOdeFailureEndsTheWalkAsBlownUpAndTheProcessGoesOn) {
  const RobotModel tetra = robot("tetra_l3j");
  Params params = defaultParams();
  params.walk.time = 2.0;
  const WalkResult before =
      runWalk(tetra, params, GaitMethod::Angles, GaitPattern::Trot, seededGenome(tetra, params, 5));
  const testing::OdeWarningsExpected warns;  // its solver warns before it fails
  const RobotModel extreme = loadRobot(testing::repoPath("tests/data/mass_ratio_robot.json"));
  for (int repeat = 0; repeat < 3; ++repeat) {
    const WalkResult r =
        runWalk(extreme, params, GaitMethod::Angles, GaitPattern::Trot, seededGenome(extreme, params, 3));
    EXPECT_EQ(r.outcome, WalkOutcome::BlewUp);
    EXPECT_EQ(r.reason.rfind("physics blew up at t = 0 s: ODE error 1: assertion ", 0), 0u) << r.reason;
    EXPECT_EQ(r.fitness, params.walk.failureFitness);
    EXPECT_EQ(r.simulatedTime, 0.0);
    EXPECT_EQ(r.samples, 0);
  }
  const WalkResult after =
      runWalk(tetra, params, GaitMethod::Angles, GaitPattern::Trot, seededGenome(tetra, params, 5));
  EXPECT_EQ(after.distance, before.distance);
  EXPECT_EQ(after.fitness, before.fitness);
}

// An ODE error between steps (here raised by the sample callback after the first control
// period) ends the walk the same way, at the time it was raised.
TEST(WalkTest, AnOdeErrorBetweenStepsEndsTheWalkAtItsTime) {
  const RobotModel m = robot("tetra_l3j");
  Params params = defaultParams();
  params.walk.time = 1.0;
  WalkOptions options;
  options.onSample = [](const WalkSample&) { dError(5, "raised by the test (%d)", 7); };
  const WalkResult r =
      runWalk(m, params, GaitMethod::Angles, GaitPattern::Trot, seededGenome(m, params, 5), options);
  EXPECT_EQ(r.outcome, WalkOutcome::BlewUp);
  const double t = params.physics.controlPeriod;
  EXPECT_EQ(r.reason,
            "physics blew up at t = " + io::formatNumber(t) + " s: ODE error 5: raised by the test (7)");
  EXPECT_EQ(r.simulatedTime, t);
  EXPECT_EQ(r.samples, 1);
}

class RandomGenomeTest : public ::testing::TestWithParam<const char*> {};

// A random Angles genome walks until its end without the physics blowing up, for each paper
// robot and 20 seeds: the full 60 s, or until the fall rule stops it (some random gaits do tip
// the robot over: that is a fall, with finite figures, not a failure of the simulation).
TEST_P(RandomGenomeTest, TwentySeedsWalkWithoutBlowingUp) {
  testing::expectRandomGenomesWalkSafely(robot(GetParam()), defaultParams(), GaitMethod::Angles,
                                         GaitPattern::Trot, 20);
}

INSTANTIATE_TEST_SUITE_P(PaperRobots, RandomGenomeTest, ::testing::ValuesIn(testing::kPaperRobots));

}  // namespace
}  // namespace leggen

namespace leggen {
namespace {

// Held in the air, the body does not move and the legs follow their commands freely: a hip held
// at 0.3 rad puts the foot of the 0.30 m leg (to the ankle) 0.30 × sin 0.3 ahead of the hip and
// 0.30 × cos 0.3 + 0.05 (paw) below it. No foot touches the ground, and the fall rule is off.
TEST(WalkTest, BodyHeldInTheAirStaysPutAndLegsSwingFreely) {
  const RobotModel m = robot("tetra_l3j");
  Params params = defaultParams();
  params.walk.time = 3.0;
  HoldController hold(0.3, 0.0, m.spec().motors.maxSpeed);
  WalkOptions options;
  options.holdBodyInAir = true;
  WalkSample last{};
  std::array<double, 3> foot{};
  int touches = 0;
  options.onSample = [&](const WalkSample& s) {
    last = s;
    foot = s.p_WEndpoint[0];
    for (int t : s.touching) touches += t;
  };
  const WalkResult r = runWalk(m, params, hold, options);
  EXPECT_EQ(r.outcome, WalkOutcome::Completed);
  EXPECT_EQ(touches, 0);
  const double bodyY = m.standingHeight() + 0.001 + WalkOptions::kHoldHeight;
  EXPECT_NEAR(last.p_WBody[0], 0.0, 1e-6);
  EXPECT_NEAR(last.p_WBody[1], bodyY, 1e-4);
  EXPECT_NEAR(foot[0] - m.legs()[0].p_BHip[0], 0.30 * std::sin(0.3), 1e-3);
  EXPECT_NEAR(bodyY - foot[1], 0.30 * std::cos(0.3) + 0.05, 1e-3);
}

}  // namespace
}  // namespace leggen

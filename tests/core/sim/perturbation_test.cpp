#include "leggen/sim/perturbation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "control/servo.h"
#include "leggen/control/genome_file.h"
#include "leggen/sim/perturbed_walk.h"
#include "leggen/sim/walk.h"
#include "leggen/sim/world_spec.h"
#include "test_support.h"

namespace leggen {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

PerturbationSpec everything() {
  PerturbationSpec s;
  s.seed = 5;
  s.frictionScale = {0.4, 1.2};
  s.bodyMassScale = {0.8, 1.2};
  s.legMassScale = {0.7, 1.3};
  s.motorTorqueScale = {0.6, 1.0};
  s.motorSpeedScale = {0.5, 1.0};
  s.encoderNoiseDeg = 2.0;
  s.controlDelayPeriods = 3;
  s.pushes = {2, {1.0, 9.0}, {0.5, 3.0}, {0.0, 360.0}};
  s.reseedTerrain = true;
  return s;
}

TEST(PerturbationTest, NothingVariesByDefault) {
  const PerturbationSpec none;
  EXPECT_FALSE(variesAnything(none));
  const PerturbationDraw d = drawPerturbation(none, 42);
  EXPECT_EQ(d.frictionScale, 1.0);
  EXPECT_EQ(d.bodyMassScale, 1.0);
  EXPECT_EQ(d.motorSpeedScale, 1.0);
  EXPECT_EQ(d.encoderNoise, 0.0);
  EXPECT_EQ(d.controlDelay, 0);
  EXPECT_TRUE(d.pushes.empty());
  EXPECT_FALSE(d.reseedTerrain);
  EXPECT_EQ(variedKinds(everything()), kAllPerturbationKinds);
}

// Each value lies in its range; the same seed draws the same world; a kind drawn alone holds the
// value it has among all kinds, and the others stay at their identity.
TEST(PerturbationTest, ADrawIsItsSeedsAndAKindAloneKeepsItsValue) {
  const PerturbationSpec s = everything();
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const PerturbationDraw all = drawPerturbation(s, seed);
    EXPECT_GE(all.frictionScale, 0.4);
    EXPECT_LT(all.frictionScale, 1.2);
    EXPECT_GE(all.motorSpeedScale, 0.5);
    EXPECT_LT(all.motorSpeedScale, 1.0);
    EXPECT_GE(all.encoderNoise, 0.0);
    EXPECT_LT(all.encoderNoise, 2.0 * kDeg);
    EXPECT_GE(all.controlDelay, 0);
    EXPECT_LE(all.controlDelay, 3);
    ASSERT_EQ(all.pushes.size(), 2u);
    EXPECT_LE(all.pushes[0].time, all.pushes[1].time);
    for (const Push& p : all.pushes) {
      EXPECT_GE(p.time, 1.0);
      EXPECT_LT(p.time, 9.0);
      EXPECT_NEAR(std::hypot(p.impulse[0], p.impulse[2]), all.pushImpulse, 1e-12);
      EXPECT_EQ(p.impulse[1], 0.0);
    }
    EXPECT_EQ(drawPerturbation(s, seed).frictionScale, all.frictionScale);
    for (int k = 0; k < kPerturbationKinds; ++k) {
      const auto kind = static_cast<PerturbationKind>(k);
      const PerturbationDraw alone = drawPerturbation(s, seed, kindBit(kind));
      EXPECT_EQ(alone.size(kind), all.size(kind)) << toString(kind);
      for (int other = 0; other < kPerturbationKinds; ++other) {
        if (other == k || other == static_cast<int>(PerturbationKind::Terrain)) continue;
        const auto o = static_cast<PerturbationKind>(other);
        EXPECT_EQ(alone.size(o), drawPerturbation(PerturbationSpec{}, 0).size(o))
            << toString(kind) << toString(o);
      }
    }
  }
}

// Over 4000 draws: a scale's mean is the range's middle (sd of the mean (1.2 − 0.4) / √(12 · 4000)
// = 0.0037; allowed 0.015), each delay 0–3 a quarter of the time (binomial sd 0.0068; allowed
// 0.03), push headings cover every quadrant alike.
TEST(PerturbationTest, DrawsFillTheirRanges) {
  const PerturbationSpec s = everything();
  const int n = 4000;
  double sum = 0.0;
  std::array<int, 4> delays{}, quadrants{};
  for (int i = 0; i < n; ++i) {
    const PerturbationDraw d = drawPerturbation(s, static_cast<std::uint64_t>(i));
    sum += d.frictionScale;
    ++delays.at(static_cast<std::size_t>(d.controlDelay));
    const double heading = std::atan2(d.pushes[0].impulse[2], d.pushes[0].impulse[0]);
    ++quadrants.at(
        static_cast<std::size_t>(std::floor((heading + std::numbers::pi) / (std::numbers::pi / 2))) % 4);
  }
  EXPECT_NEAR(sum / n, 0.8, 0.015);
  for (int c : delays) EXPECT_NEAR(c / double(n), 0.25, 0.03);
  for (int c : quadrants) EXPECT_NEAR(c / double(n), 0.25, 0.03);
}

TEST(PerturbationTest, TheDrawnRobotAndWorld) {
  const RobotModel m = testing::paperRobot("tetra_l3j");
  PerturbationDraw d;
  d.bodyMassScale = 1.5;
  d.legMassScale = 0.5;
  d.motorTorqueScale = 0.25;
  d.motorSpeedScale = 0.75;
  const RobotSpec r = perturbedRobot(m.spec(), d);
  EXPECT_EQ(r.body.mass, m.spec().body.mass * 1.5);
  EXPECT_EQ(r.legs.thigh.mass, m.spec().legs.thigh.mass * 0.5);
  EXPECT_EQ(r.legs.paw.mass, m.spec().legs.paw.mass * 0.5);
  EXPECT_EQ(r.motors.maxTorque, m.spec().motors.maxTorque * 0.25);
  EXPECT_EQ(r.motors.maxSpeed, 4.5);

  WorldSpec w = readWorldSpec(testing::repoPath("resources/worlds/rough_1cm.json"));
  FeatureSpec scattered;
  scattered.kind = FeatureKind::Obstacles;
  FeatureSpec listed = scattered;
  listed.boxes = {ObstacleBox{}};
  w.features = {scattered, listed};
  w.perturbations.reseedTerrain = true;
  const PerturbationDraw a = drawPerturbation(w.perturbations, 1), b = drawPerturbation(w.perturbations, 2);
  const WorldSpec wa = perturbedWorld(w, a), wb = perturbedWorld(w, b);
  EXPECT_EQ(wa.ground.seed, a.terrainSeed);
  EXPECT_NE(wa.ground.seed, wb.ground.seed);
  EXPECT_NE(wa.features[0].seed, wb.features[0].seed);
  EXPECT_EQ(wa.features[1].boxes.size(), 1u);
  EXPECT_FALSE(variesAnything(wa.perturbations));  // the world as drawn
  EXPECT_EQ(perturbedWorld(w, PerturbationDraw{}).ground.seed, w.ground.seed);
}

TEST(PerturbationTest, TheWorldFileHoldsASetStrictly) {
  const std::string text = R"({"schema": "leggen.world/1", "name": "shaky",
    "perturbations": {"seed": 3, "friction_scale": [0.5, 1.0], "motor_torque_scale": [0.7, 0.7],
                      "encoder_noise_deg": 1.5, "control_delay_periods": 2,
                      "pushes": {"count": 1, "time_s": [2, 8], "impulse_Ns": [1, 2]},
                      "reseed_terrain": true}})";
  const WorldSpec w = parseWorld(text, "shaky.json");
  EXPECT_EQ(w.perturbations.seed, 3);
  EXPECT_EQ(w.perturbations.frictionScale[0], 0.5);
  EXPECT_EQ(w.perturbations.motorTorqueScale[1], 0.7);
  EXPECT_EQ(w.perturbations.controlDelayPeriods, 2);
  EXPECT_EQ(w.perturbations.pushes.count, 1);
  EXPECT_EQ(w.perturbations.pushes.directionDeg[1], 360.0);
  EXPECT_TRUE(isFlat(w));
  EXPECT_FALSE(isDefaultWorld(w));
  // Written and read back: the same set.
  const WorldSpec again = parseWorld(worldToJsonText(w), "again");
  EXPECT_EQ(worldToJsonText(again), worldToJsonText(w));
  // A world that varies nothing writes no set.
  EXPECT_EQ(worldToJsonText(WorldSpec{}).find("perturbations"), std::string::npos);

  const std::string bad = testing::inputErrorOf([] {
    parseWorld(R"({"schema": "leggen.world/1", "name": "x",
      "perturbations": {"friction_scale": [1.2, 0.5], "leg_mass_scale": [0, 1], "delay": 1}})",
               "bad.json");
  });
  EXPECT_NE(bad.find("bad.json"), std::string::npos) << bad;
  EXPECT_NE(bad.find("perturbations.leg_mass_scale"), std::string::npos) << bad;
  EXPECT_NE(bad.find("perturbations.delay"), std::string::npos) << bad;
  const std::string reversed = testing::inputErrorOf([] {
    parseWorld(
        R"({"schema": "leggen.world/1", "name": "x", "perturbations": {"friction_scale": [1.2, 0.5]}})",
        "rev.json");
  });
  EXPECT_NE(reversed.find("perturbations.friction_scale: must be [from, to] with from <= to"),
            std::string::npos)
      << reversed;
}

// ---- the disturbances in the walk, against closed forms ----------------------------------------

class HoldStill : public GaitController {
 public:
  void control(double, std::span<const double> q, std::span<double> v) override {
    for (std::size_t i = 0; i < q.size(); ++i) v[i] = servoVelocity(-q[i], 6.0, 0.01);
  }
};

// On frictionless ground nothing but the push moves the robot sideways: its momentum is the
// impulse J, so its centre of mass moves J / M per second, in the push's direction. The body
// follows it to within the legs' small sway.
TEST(PerturbationWalkTest, APushOnFrictionlessGroundMovesTheRobotByImpulseOverMass) {
  const RobotModel m = testing::paperRobot("tetra_l2j");
  Params p = defaultParams();
  p.walk.time = 3.0;
  for (double heading : {0.0, 90.0}) {
    PerturbationDraw d;
    const double J = 2.0;
    d.pushes = {{1.0, {J * std::cos(heading * kDeg), 0.0, J * std::sin(heading * kDeg)}}};
    std::array<double, 3> start{}, end{};
    WalkOptions o;
    o.frictionScale = 0.0;
    o.disturbance = &d;
    o.onSample = [&](const WalkSample& s) {
      if (std::abs(s.time - 1.0) < 1e-9) start = s.p_WBody;
      end = s.p_WBody;
    };
    HoldStill hold;
    const WalkResult r = runWalk(m, p, hold, o);
    ASSERT_EQ(r.outcome, WalkOutcome::Completed);
    const double expected = J / m.totalMass() * 2.0;  // from t = 1 s to 3 s
    EXPECT_NEAR(end[0] - start[0], expected * std::cos(heading * kDeg), 0.02 * expected) << heading;
    EXPECT_NEAR(end[2] - start[2], expected * std::sin(heading * kDeg), 0.02 * expected) << heading;
  }
  // With twice the mass, half the speed.
  PerturbationDraw twice;
  twice.bodyMassScale = twice.legMassScale = 2.0;
  const RobotModel heavy = buildRobotModel(perturbedRobot(m.spec(), twice), "heavy");
  PerturbationDraw d;
  d.pushes = {{1.0, {2.0, 0.0, 0.0}}};
  WalkOptions o;
  o.frictionScale = 0.0;
  o.disturbance = &d;
  HoldStill hold;
  const WalkResult r = runWalk(heavy, p, hold, o);
  EXPECT_NEAR(r.distance, 2.0 / (2.0 * m.totalMass()) * 2.0, 0.02 * 2.0 / m.totalMass());
}

// An open-loop controller (its commands depend on time alone): with a delay of d periods, the
// motors get exactly the commands of d periods before, and nothing in the first d periods.
class TimeOnly : public GaitController {
 public:
  void control(double t, std::span<const double>, std::span<double> v) override {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = 2.0 * std::sin(3.0 * t + static_cast<double>(i));
  }
};

TEST(PerturbationWalkTest, AControlDelayHandsTheMotorsTheCommandsOfDPeriodsBefore) {
  const RobotModel m = testing::paperRobot("tetra_l2j");  // no ankle: every command is the controller's
  Params p = defaultParams();
  p.walk.time = 1.0;
  auto commands = [&](int delay) {
    PerturbationDraw d;
    d.controlDelay = delay;
    std::vector<double> recorded;
    WalkOptions o;
    o.disturbance = &d;
    o.recordCommands = &recorded;
    TimeOnly c;
    runWalk(m, p, c, o);
    return recorded;
  };
  const std::vector<double> now = commands(0), late = commands(3);
  const std::size_t perPeriod = 8;
  ASSERT_EQ(now.size(), 100 * perPeriod);
  ASSERT_EQ(late.size(), now.size());
  for (std::size_t i = 0; i < 3 * perPeriod; ++i) EXPECT_EQ(late[i], 0.0);
  for (std::size_t i = 3 * perPeriod; i < late.size(); ++i) ASSERT_EQ(late[i], now[i - 3 * perPeriod]) << i;
}

// The controller reads every joint with noise of the drawn σ: the readings minus the true angles
// (the samples of the same instant) have mean 0 and standard deviation σ (2400 readings: the sd's
// own sd is σ / √4800 = 1.4 %; allowed 5 %).
class Recorder : public GaitController {
 public:
  void control(double t, std::span<const double> q, std::span<double> v) override {
    readings.emplace_back(t, std::vector<double>(q.begin(), q.end()));
    for (double& x : v) x = 1.0;
  }
  std::vector<std::pair<double, std::vector<double>>> readings;
};

TEST(PerturbationWalkTest, EncoderNoiseHasTheDrawnSigma) {
  const RobotModel m = testing::paperRobot("tetra_l2j");
  Params p = defaultParams();
  p.walk.time = 3.0;
  PerturbationDraw d;
  d.encoderNoise = 1.5 * kDeg;
  d.encoderSeed = 99;
  std::map<long, std::vector<double>> truth;
  WalkOptions o;
  o.holdBodyInAir = true;
  o.disturbance = &d;
  o.onSample = [&](const WalkSample& s) {
    truth[std::lround(s.time * 100)] = std::vector<double>(s.joints.begin(), s.joints.end());
  };
  Recorder c;
  runWalk(m, p, c, o);
  double sum = 0.0, squares = 0.0;
  int n = 0;
  for (const auto& [t, q] : c.readings) {
    const auto real = truth.find(std::lround(t * 100));
    if (real == truth.end()) continue;  // t = 0: before the first step
    for (std::size_t j = 0; j < q.size(); ++j) {
      const double e = q[j] - real->second[j];
      sum += e;
      squares += e * e;
      ++n;
    }
  }
  ASSERT_EQ(n, 299 * 8);
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 4 * d.encoderNoise / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(squares / n - mean * mean), d.encoderNoise, 0.05 * d.encoderNoise);
}

// The drawn motors: commands are clamped to the drawn top speed.
TEST(PerturbationWalkTest, SlowerMotorsClampTheCommandsToTheDrawnTopSpeed) {
  const RobotModel m = testing::paperRobot("tetra_l2j");
  PerturbationDraw d;
  d.motorSpeedScale = 0.5;
  const RobotModel slow = buildRobotModel(perturbedRobot(m.spec(), d), "slow");
  Params p = defaultParams();
  p.walk.time = 0.2;
  std::vector<double> recorded;
  WalkOptions o;
  o.holdBodyInAir = true;
  o.recordCommands = &recorded;
  class Fast : public GaitController {
   public:
    void control(double, std::span<const double>, std::span<double> v) override {
      for (double& x : v) x = 100.0;
    }
  } fast;
  runWalk(slow, p, fast, o);
  ASSERT_FALSE(recorded.empty());
  for (double v : recorded) EXPECT_EQ(v, 3.0);  // 6 rad/s × 0.5
}

// ---- scoring a genome over drawn worlds --------------------------------------------------------

struct Scored {
  RobotModel model = testing::paperRobot("tetra_l2j");
  Params params = [] {
    Params p = defaultParams();
    p.walk.time = 2.0;
    p.robustness.worlds = 3;
    return p;
  }();
  WorldSpec world = [] {
    WorldSpec w;
    w.perturbations = everything();
    w.perturbations.pushes.timeS = {0.5, 1.5};
    return w;
  }();
  std::vector<double> genes = [this] {
    Rng rng(7);
    return randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, model, params), rng);
  }();
  WalkResult score(const PerturbationTrial* trial = nullptr) const {
    WalkOptions o;
    o.world = &world;
    return scoreGenome(model, params, GaitMethod::Angles, GaitPattern::Trot, genes, o, trial);
  }
  WalkResult drawn(std::uint64_t seed, PerturbationKinds kinds = kAllPerturbationKinds) const {
    return runDrawnWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genes, world,
                        drawPerturbation(world.perturbations, seed, kinds));
  }
};

// The score is the mean of the genome's K drawn walks (walked here one by one), or their
// quantile; D, G and B are the walks' means.
TEST(PerturbedScoreTest, TheScoreIsOverTheGenomesOwnDrawnWorlds) {
  Scored s;
  std::vector<WalkResult> walks;
  for (int k = 0; k < 3; ++k) walks.push_back(s.drawn(genomeWorldSeed(s.genes, k)));
  const WalkResult mean = s.score();
  EXPECT_DOUBLE_EQ(mean.fitness, (walks[0].fitness + walks[1].fitness + walks[2].fitness) / 3.0);
  EXPECT_DOUBLE_EQ(mean.distance, (walks[0].distance + walks[1].distance + walks[2].distance) / 3.0);
  EXPECT_DOUBLE_EQ(mean.contacts, (walks[0].contacts + walks[1].contacts + walks[2].contacts) / 3.0);
  EXPECT_EQ(mean.samples, walks[0].samples + walks[1].samples + walks[2].samples);
  EXPECT_NE(walks[0].fitness, walks[1].fitness);
  s.params.robustness.score = RobustScore::Quantile;
  s.params.robustness.quantile = 0.0;
  EXPECT_EQ(s.score().fitness, std::min({walks[0].fitness, walks[1].fitness, walks[2].fitness}));
  EXPECT_EQ(walksPerGenome(s.params, &s.world), 3);
  // One drawn world is still a drawn world, not the nominal one.
  s.params.robustness.worlds = 1;
  EXPECT_TRUE(scoresOverDrawnWorlds(s.params, &s.world));
  EXPECT_EQ(s.score().fitness, walks[0].fitness);
}

TEST(PerturbedScoreTest, NoSetOrNoWorldsIsTheNominalWalk) {
  Scored s;
  const WalkResult nominal = runWalk(s.model, s.params, GaitMethod::Angles, GaitPattern::Trot, s.genes);
  s.params.robustness.worlds = 0;
  EXPECT_EQ(s.score().fitness, nominal.fitness);
  EXPECT_EQ(walksPerGenome(s.params, &s.world), 1);
  s.params.robustness.worlds = 3;
  s.world.perturbations = PerturbationSpec{};
  EXPECT_EQ(s.score().fitness, nominal.fitness);
  // A trial with no kinds is the nominal world too.
  Scored t;
  PerturbationTrial none{4, 0};
  EXPECT_EQ(t.score(&none).fitness, nominal.fitness);
}

// A trial walks the world of its index, whatever the genome: the trial's draw walked directly.
TEST(PerturbedScoreTest, ATrialIsTheWorldOfItsIndex) {
  Scored s;
  const PerturbationTrial trial{2, kindBit(PerturbationKind::Friction) | kindBit(PerturbationKind::Push)};
  const WalkResult a = s.score(&trial);
  EXPECT_EQ(a.fitness, s.drawn(trialSeed(2), trial.kinds).fitness);
  EXPECT_EQ(a.samples, 200);
  const PerturbationTrial other{3, trial.kinds};
  EXPECT_NE(s.score(&other).fitness, a.fitness);
}

}  // namespace
}  // namespace leggen

#include "control/locus_gait.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "control/leg_geometry.h"
#include "leggen/control/genome_file.h"
#include "leggen/sim/walk.h"
#include "test_support.h"
#include "walk_checks.h"

namespace leggen {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

RobotModel robot(const std::string& name) { return loadRobot(testing::repoPath("robots/" + name + ".json")); }

// Endpoint of a paper leg (thigh and shin 0.15 m, paw 0.05 m kept level) written out from the leg's geometry
// 2.1: u(θ) = (sin θ, −cos θ), p = 0.15 u(hip) + 0.15 u(hip + knee) − (0, paw). m, hip frame.
std::array<double, 2> paperFoot(double hip, double knee, double paw) {
  return {0.15 * std::sin(hip) + 0.15 * std::sin(hip + knee),
          -0.15 * std::cos(hip) - 0.15 * std::cos(hip + knee) - paw};
}

// S/2 learned states × (2 coordinates × L legs + k): hexapods 2 × (6 × 2 + 1) = 26, quadrupeds 18.
// Bounds: the bounding box of the reach of a paper leg (hip ±45°, knee −90°…15°), by hand:
//   x max = 0.15 sin 45° + 0.15 sin 60° = 0.235970 m (hip 45°, knee 15°),
//   x min = −0.15 sin 45° − 0.15 = −0.256066 m (hip −45°, knee −45°: the shin horizontal),
//   y min = −(0.30 + paw) (straight down), y max = 0 − paw (hip −45°, knee −90°: the foot at
//   0.15 cos 45° − 0.15 cos 45° = 0 below the hip's height).
TEST(LocusGaitTest, LayoutSizeNamesAndBounds) {
  const Params params = defaultParams();
  const GenomeLayout hexa = genomeLayout(GaitMethod::Locus, GaitPattern::Trot, robot("hexa_l3j"), params);
  ASSERT_EQ(hexa.size(), 26u);
  EXPECT_EQ(genomeLayout(GaitMethod::Locus, GaitPattern::Trot, robot("tetra_l2j"), params).size(), 18u);
  EXPECT_EQ(hexa[0].name, "s0.FL.x");
  EXPECT_EQ(hexa[1].name, "s0.FL.y");
  EXPECT_EQ(hexa[2].name, "s0.FR.x");
  EXPECT_EQ(hexa[11].name, "s0.BR.y");
  EXPECT_EQ(hexa[12].name, "s0.k");
  EXPECT_EQ(hexa[13].name, "s1.FL.x");
  EXPECT_EQ(hexa[25].name, "s1.k");
  EXPECT_EQ(hexa[0].unit, "m");
  const double xMax = 0.15 * std::sin(45 * kDeg) + 0.15 * std::sin(60 * kDeg);
  const double xMin = -0.15 * std::sin(45 * kDeg) - 0.15;
  for (const char* name : {"hexa_l3j", "tetra_l2j"}) {
    const RobotModel m = robot(name);
    const double paw = m.hasPaw() ? 0.05 : 0.0;
    const GenomeLayout layout = genomeLayout(GaitMethod::Locus, GaitPattern::Trot, m, params);
    // (Bounds are rounded to the nanometre.)
    EXPECT_NEAR(layout[0].lo, xMin, 1e-9) << name;
    EXPECT_NEAR(layout[0].hi, xMax, 1e-9) << name;
    EXPECT_NEAR(layout[1].lo, -0.30 - paw, 1e-9) << name;
    EXPECT_NEAR(layout[1].hi, 0.0 - paw, 1e-9) << name;
    const GeneInfo& k = layout[2 * m.legCount()];
    EXPECT_EQ(k.lo, 0.0);
    EXPECT_EQ(k.hi, 1.0);
  }
}

// The mirrored states hold the left legs' targets on the right legs and vice versa, and the
// solved joint angles are mirrored the same way, exactly.
TEST(LocusGaitTest, MirroredStatesSwapLeftAndRight) {
  const RobotModel tetra = robot("tetra_l3j");  // legs FL FR BL BR
  const Params params = defaultParams();
  const GenomeLayout layout = genomeLayout(GaitMethod::Locus, GaitPattern::Trot, tetra, params);
  Rng rng(3);
  const std::vector<double> genome = randomGenome(layout, rng);
  const LocusTable t = expandLocusGenome(tetra, params.gait, genome);
  ASSERT_EQ(t.targets.size(), 4u);
  EXPECT_EQ(t.targets[0], std::vector<double>(genome.begin(), genome.begin() + 8));
  EXPECT_EQ(t.targets[1], std::vector<double>(genome.begin() + 9, genome.begin() + 17));
  const std::vector<double> mirrored0 = {genome[2], genome[3], genome[0], genome[1],
                                         genome[6], genome[7], genome[4], genome[5]};
  EXPECT_EQ(t.targets[2], mirrored0);
  const std::vector<double> mirrored1 = {genome[11], genome[12], genome[9],  genome[10],
                                         genome[15], genome[16], genome[13], genome[14]};
  EXPECT_EQ(t.targets[3], mirrored1);
  EXPECT_EQ(t.k, (std::vector<double>{genome[8], genome[17], genome[8], genome[17]}));

  const AnglesTable a = solveLocusTable(tetra, t);
  EXPECT_EQ(a.k, t.k);
  for (int s = 0; s < 2; ++s) {
    const std::vector<double>& q = a.targets[s];
    const std::vector<double> mirrored = {q[2], q[3], q[0], q[1], q[6], q[7], q[4], q[5]};
    EXPECT_EQ(a.targets[s + 2], mirrored) << "state " << s;
  }
}

// Reachable targets (made from poses within the limits by the forward kinematics above) are
// solved to within 1e-6 m; the closest reachable point to the hip itself is the knee folded to
// −90°, sqrt(0.15² + 0.15²) = 0.212132 m away (2-joint leg), with the angles within the limits.
TEST(LocusGaitTest, InverseKinematicsReachesReachableTargetsAndClosestOtherwise) {
  const RobotModel m = robot("tetra_l2j");
  const GaitParams gait;  // 4 states: 2 learned, 2 mirrored
  std::vector<double> genome;
  const double poses[4][2] = {{0.3, -0.6}, {-0.2, -0.3}, {0.1, -1.2}, {-0.6, -0.1}};
  for (const auto& pose : poses) {
    const auto p = paperFoot(pose[0], pose[1], 0.0);
    genome.insert(genome.end(), {p[0], p[1]});
  }
  genome.push_back(0.5);
  // State 1: FL at the hip itself, FR and BL far out of reach, BR straight down (the rest pose).
  genome.insert(genome.end(), {0.0, 0.0, 5.0, -5.0, -1.0, 0.0, 0.0, -0.30, 0.5});
  std::vector<std::vector<double>> residuals;
  const AnglesTable a = solveLocusTable(m, expandLocusGenome(m, gait, genome), &residuals);
  ASSERT_EQ(a.targets.size(), 4u);
  for (int l = 0; l < 4; ++l) EXPECT_LT(residuals[0][l], 1e-6) << "leg " << l;
  EXPECT_NEAR(residuals[1][0], std::sqrt(2.0) * 0.15, 1e-9);
  EXPECT_GT(residuals[1][1], 6.0);  // |(5, −5)| − 0.30 >= 6.77
  EXPECT_GT(residuals[1][2], 0.7);  // |(−1, 0)| − 0.30
  EXPECT_LT(residuals[1][3], 1e-6);
  EXPECT_NEAR(a.targets[1][1], -90 * kDeg, 1e-9);  // FL's knee folded
  // Mirrored states: the mirror legs' residuals.
  EXPECT_EQ(residuals[3][1], residuals[1][0]);
  EXPECT_EQ(residuals[3][0], residuals[1][1]);
  for (const std::vector<double>& q : a.targets) {
    for (int l = 0; l < 4; ++l) {
      EXPECT_TRUE(std::isfinite(q[2 * l]) && std::isfinite(q[2 * l + 1]));
      EXPECT_GE(q[2 * l], m.hipLimits().lo);
      EXPECT_LE(q[2 * l], m.hipLimits().hi);
      EXPECT_GE(q[2 * l + 1], m.kneeLimits().lo);
      EXPECT_LE(q[2 * l + 1], m.kneeLimits().hi);
    }
  }
}

// Wraps the state machine to note where the endpoints are when each state ends: the state
// passes inside control(t), which saw the encoders of the sample emitted just before (time t).
class StateEndRecorder final : public GaitController {
 public:
  explicit StateEndRecorder(JointStateMachine machine) : m_machine(std::move(machine)) {}
  void control(double t, std::span<const double> q, std::span<double> v) override {
    const int before = m_machine.state();
    m_machine.control(t, q, v);
    if (before >= 0 && m_machine.state() != before)
      ends.push_back({before, t, t - m_lastSwitch, lastFeet, lastAnkleLag});
    if (m_machine.state() != before) m_lastSwitch = t;
  }
  struct End {
    int state;
    double time, duration;
    std::vector<std::array<double, 2>> p_HFoot;  // per leg, m
    std::vector<double> ankleLag;                // per leg, |ankle − level-paw angle|, rad
  };
  std::vector<End> ends;
  // From the latest sample.
  std::vector<std::array<double, 2>> lastFeet;
  std::vector<double> lastAnkleLag;

 private:
  JointStateMachine m_machine;
  double m_lastSwitch = 0.0;
};

// Held in the air (the body fixed, not rotating), every endpoint reaches its target at the end
// of each state. The state passes when every joint is within the arrival tolerance of its IK
// angle (here 0.25° = 0.00436 rad); an endpoint then lies within |∂p/∂hip| + |∂p/∂knee| <=
// (0.30 + 0.15) m times that of its target: 2.0 mm, plus 1 mm for the compliance of the ODE
// joints: 3 mm. A 3-joint leg's endpoint is the bottom of its paw, which the walk's ankle servo
// (sim/walk.cpp, no feed-forward) levels behind the hip and knee: when the state passes the paw
// may still be tilted by the ankle's lag δ (read from the sample), which moves the paw's bottom
// by up to h_paw·δ more. Targets from poses within the limits, so reachable.
TEST(LocusGaitTest, TargetsAreReachedWithTheBodyHeldInTheAir) {
  for (const char* name : {"tetra_l2j", "hexa_l3j"}) {
    const RobotModel m = robot(name);
    Params params = defaultParams();
    params.gait.arrivalToleranceDeg = 0.25;
    // Under the paper's speed rule a state with k = 0.6 lasts about 1 / k = 1.7 s: six state
    // ends take some 10 s.
    params.walk.time = 12.0;
    const double paw = m.pawHeight();
    const int legs = m.legCount();
    const int perLeg = m.jointsPerLeg();
    // Learned states: hips and knees spread over the limits, different for every leg.
    std::vector<double> genome;
    for (int s = 0; s < 2; ++s) {
      for (int l = 0; l < legs; ++l) {
        const double hip = (s == 0 ? 0.35 : -0.3) + 0.05 * l;
        const double knee = (s == 0 ? -0.4 : -1.1) + 0.08 * l;
        const auto p = paperFoot(hip, knee, paw);
        genome.push_back(p[0]);
        genome.push_back(p[1]);
      }
      genome.push_back(0.6);  // k
    }
    const LocusTable targets = expandLocusGenome(m, params.gait, genome);
    StateEndRecorder recorder(JointStateMachine(solveLocusTable(m, targets), m.spec().motors.maxSpeed,
                                                params.physics.controlPeriod, params.gait));
    WalkOptions options;
    options.holdBodyInAir = true;
    options.onSample = [&](const WalkSample& s) {
      recorder.lastFeet.resize(legs);
      recorder.lastAnkleLag.assign(legs, 0.0);
      for (int l = 0; l < legs; ++l) {
        for (int j = 0; j < 2; ++j)
          recorder.lastFeet[l][j] = s.p_WEndpoint[l][j] - s.p_WBody[j] - m.legs()[l].p_BHip[j];
        if (m.hasPaw()) {
          const double level = -(s.joints[perLeg * l] + s.joints[perLeg * l + 1]);
          recorder.lastAnkleLag[l] = std::abs(s.joints[perLeg * l + 2] - level);
        }
      }
    };
    const WalkResult r = runWalk(m, params, recorder, options);
    EXPECT_EQ(r.outcome, WalkOutcome::Completed);
    ASSERT_GE(recorder.ends.size(), 6u) << name;  // at least one and a half cycles
    double worst = 0.0, worstLag = 0.0;
    for (const StateEndRecorder::End& end : recorder.ends) {
      EXPECT_LT(end.duration, params.gait.stateTimeLimit - 0.05)
          << name << ": state " << end.state << " timed out at t = " << end.time;
      for (int l = 0; l < legs; ++l) {
        const double dx = end.p_HFoot[l][0] - targets.targets[end.state][2 * l];
        const double dy = end.p_HFoot[l][1] - targets.targets[end.state][2 * l + 1];
        const double error = std::hypot(dx, dy);
        worst = std::max(worst, error);
        worstLag = std::max(worstLag, end.ankleLag[l]);
        EXPECT_LT(error, 0.003 + paw * std::sin(end.ankleLag[l]))
            << name << ": state " << end.state << " leg " << l << " at t = " << end.time;
      }
    }
    std::printf(
        "[ figures  ] %s: Locus endpoint error at state ends, worst %.4f m over %zu "
        "state ends (worst ankle lag %.3f rad)\n",
        name, worst, recorder.ends.size(), worstLag);
  }
}

TEST(LocusGaitTest, BadGenomesAreRejected) {
  const RobotModel tetra = robot("tetra_l2j");
  const Params params = defaultParams();
  std::vector<double> genome(18, -0.25);
  genome[8] = genome[17] = 0.5;
  EXPECT_NO_THROW(makeGaitController(GaitMethod::Locus, GaitPattern::Trot, tetra, params, genome));
  genome[1] = 0.1;  // above the hip: out of the reach box
  EXPECT_THAT(testing::inputErrorOf(
                  [&] { makeGaitController(GaitMethod::Locus, GaitPattern::Trot, tetra, params, genome); }),
              HasSubstr("genome: s0.FL.y: must be within [-0.3, 0] m, got 0.1"));
}

// A random Locus genome walks its full 60 s (or until the fall rule stops it) without the physics
// blowing up, for 10 seeds, on each paper robot (the paper's experiments 05–08).
class LocusRandomGenomeTest : public ::testing::TestWithParam<const char*> {};

TEST_P(LocusRandomGenomeTest, TenSeedsWalkWithoutBlowingUp) {
  testing::expectRandomGenomesWalkSafely(robot(GetParam()), defaultParams(), GaitMethod::Locus,
                                         GaitPattern::Trot, 10);
}

INSTANTIATE_TEST_SUITE_P(PaperRobots, LocusRandomGenomeTest, ::testing::ValuesIn(testing::kPaperRobots));

TEST(LocusGaitTest, SameGenomeTwiceIsBitIdentical) {
  const RobotModel m = robot("hexa_l2j");
  Params params = defaultParams();
  params.walk.time = 20.0;
  Rng rng(7);
  const std::vector<double> genome =
      randomGenome(genomeLayout(GaitMethod::Locus, GaitPattern::Trot, m, params), rng);
  testing::expectWalksTwiceIdentically(m, params, GaitMethod::Locus, GaitPattern::Trot, genome);
}

}  // namespace
}  // namespace leggen

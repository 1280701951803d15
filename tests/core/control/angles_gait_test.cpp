#include "control/angles_gait.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

#include "leggen/control/gait.h"
#include "test_support.h"

namespace leggen {
namespace {

using ::testing::HasSubstr;

RobotModel robot(const char* name) {
  return loadRobot(testing::repoPath(std::string("robots/") + name + ".json"));
}

// S/2 learned states × (2 angles × L legs + k): hexapods 2 × 13 = 26, quadrupeds 2 × 9 = 18.
TEST(AnglesGaitTest, LayoutSizeNamesAndBounds) {
  const Params params = defaultParams();
  const RobotModel hexa = robot("hexa_l3j");
  const GenomeLayout layout = genomeLayout(GaitMethod::Angles, GaitPattern::Trot, hexa, params);
  ASSERT_EQ(layout.size(), 26u);
  EXPECT_EQ(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, robot("tetra_l2j"), params).size(), 18u);
  EXPECT_EQ(layout[0].name, "s0.FL.hip");
  EXPECT_EQ(layout[1].name, "s0.FL.knee");
  EXPECT_EQ(layout[12].name, "s0.k");
  EXPECT_EQ(layout[13].name, "s1.FL.hip");
  EXPECT_EQ(layout[25].name, "s1.k");
  const double deg = std::numbers::pi / 180.0;
  EXPECT_DOUBLE_EQ(layout[0].lo, -45 * deg);
  EXPECT_DOUBLE_EQ(layout[0].hi, 45 * deg);
  EXPECT_DOUBLE_EQ(layout[1].lo, -90 * deg);
  EXPECT_DOUBLE_EQ(layout[1].hi, 15 * deg);
  EXPECT_EQ(layout[12].lo, 0.0);
  EXPECT_EQ(layout[12].hi, 1.0);
}

// The mirrored states hold the left legs' values on the right legs and vice versa.
TEST(AnglesGaitTest, MirroredStatesSwapLeftAndRight) {
  const RobotModel tetra = robot("tetra_l3j");  // legs FL FR BL BR
  const Params params = defaultParams();
  std::vector<double> genome(18);
  for (std::size_t i = 0; i < genome.size(); ++i) genome[i] = 0.01 * static_cast<double>(i + 1);
  const AnglesTable t = expandAnglesGenome(tetra, params.gait, genome);
  ASSERT_EQ(t.targets.size(), 4u);
  // State 0 is the genome as it stands: FL hip = gene 0, FR hip = gene 2, BL knee = gene 5.
  EXPECT_EQ(t.targets[0][0], genome[0]);
  EXPECT_EQ(t.targets[0][2], genome[2]);
  EXPECT_EQ(t.targets[0][5], genome[5]);
  // State 2 mirrors state 0: FL takes FR's values, FR takes FL's, BL takes BR's, BR takes BL's.
  const std::vector<double> mirrored0 = {genome[2], genome[3], genome[0], genome[1],
                                         genome[6], genome[7], genome[4], genome[5]};
  EXPECT_EQ(t.targets[2], mirrored0);
  // State 3 mirrors state 1 (genes 9..16, k at 17).
  const std::vector<double> mirrored1 = {genome[11], genome[12], genome[9],  genome[10],
                                         genome[15], genome[16], genome[13], genome[14]};
  EXPECT_EQ(t.targets[3], mirrored1);
  EXPECT_EQ(t.k, (std::vector<double>{genome[8], genome[17], genome[8], genome[17]}));
}

// A state machine with one state of two joints (ways 0.5 and −0.25 rad, k = 0.5, motors of
// 4 rad/s) driving perfect joints (angle += v × period, 0.01 s) until it passes to the next state.
// Checks at every period that both joints have covered the same fraction of their way (eq. 1).
struct OneState {
  double firstV0 = 0.0, firstV1 = 0.0;  // the first commands, rad/s
  double switchTime = -1.0;             // s; −1 if it did not pass within `periods`
  std::vector<double> q;                // the angles at the switch
};
OneState driveOneState(SpeedRule rule, int periods) {
  GaitParams gait;
  gait.speedRule = rule;
  AnglesTable table{{{0.5, -0.25}, {0.0, 0.0}}, {0.5, 0.5}};
  const double period = 0.01;
  JointStateMachine machine(table, 4.0, period, gait);
  OneState out;
  out.q = {0.0, 0.0};
  std::vector<double> v{0.0, 0.0};
  double t = 0.0;
  for (int i = 0; i < periods; ++i) {
    machine.control(t, out.q, v);
    if (i == 0) std::tie(out.firstV0, out.firstV1) = std::pair{v[0], v[1]};
    if (machine.state() == 1) {
      out.switchTime = t;
      break;
    }
    for (int j = 0; j < 2; ++j) out.q[j] += v[j] * period;
    EXPECT_NEAR(out.q[0] / 0.5, out.q[1] / -0.25, 1e-12) << "at t = " << t;
    t += period;
  }
  return out;
}

// The paper's speed rule, eq. 1 as written: with k = 0.5/s the joints move at 0.25 and
// 0.125 rad/s (the motors are far from their limit). By hand, joint 0 gains 0.0025 rad per period
// and is within the 2° = 0.034907 rad tolerance once 0.5 − 0.0025 n <= 0.034907, at n = 187
// (joint 1, gaining 0.00125 rad, at n = 173): the state passes at t = 1.87 s, about 1 / k.
TEST(AnglesGaitTest, PaperRuleGivesEachJointKTimesItsWay) {
  ASSERT_EQ(GaitParams{}.speedRule, SpeedRule::Paper);
  const OneState s = driveOneState(SpeedRule::Paper, 300);
  EXPECT_DOUBLE_EQ(s.firstV0, 0.25);
  EXPECT_DOUBLE_EQ(s.firstV1, -0.125);
  EXPECT_NEAR(s.switchTime, 1.87, 1e-9);
}

// The servo-fraction rule: the joint with the longest way runs at k × 4 rad/s = 2 rad/s, the
// other at 1 rad/s. By hand, joint 0 gains 0.02 rad per period: at t = 0.23 s it is at 0.46
// (error 0.04 rad, more than the 0.0349 rad tolerance), at t = 0.24 s at 0.48 (error 0.02), and
// joint 1 at −0.24 (error 0.01): both have arrived, so the state passes at t = 0.24 s.
TEST(AnglesGaitTest, JointsAreSynchronisedAndArriveTogether) {
  const OneState s = driveOneState(SpeedRule::ServoFraction, 100);
  EXPECT_DOUBLE_EQ(s.firstV0, 2.0);
  EXPECT_DOUBLE_EQ(s.firstV1, -1.0);
  EXPECT_NEAR(s.switchTime, 0.24, 1e-9);
  // Both within the 2° arrival tolerance at the switch.
  EXPECT_LE(std::abs(s.q[0] - 0.5), 2.0 * std::numbers::pi / 180.0);
  EXPECT_LE(std::abs(s.q[1] + 0.25), 2.0 * std::numbers::pi / 180.0);
}

// k = 0: nothing moves, and the state advances when the state time limit (2 s) runs out.
TEST(AnglesGaitTest, StateTimeLimitAdvancesAStuckState) {
  GaitParams gait;
  AnglesTable table{{{0.5, 0.5}, {0.0, 0.0}}, {0.0, 0.0}};
  JointStateMachine machine(table, 4.0, 0.01, gait);
  std::vector<double> q{0.0, 0.0}, v{9.0, 9.0};
  for (int i = 0; i < 200; ++i) {
    machine.control(0.01 * i, q, v);
    EXPECT_EQ(machine.state(), 0) << "at t = " << 0.01 * i;
    EXPECT_EQ(v[0], 0.0);
  }
  machine.control(2.0, q, v);
  EXPECT_EQ(machine.state(), 1);
}

TEST(AnglesGaitTest, BadGenomesAreRejected) {
  const RobotModel tetra = robot("tetra_l3j");
  const Params params = defaultParams();
  std::vector<double> genome(17, 0.0);
  EXPECT_THAT(testing::inputErrorOf(
                  [&] { makeGaitController(GaitMethod::Angles, GaitPattern::Trot, tetra, params, genome); }),
              HasSubstr("genome: must have 18 genes, got 17"));
  genome.assign(18, 0.0);
  genome[0] = 2.0;  // hip beyond 45°
  EXPECT_THAT(testing::inputErrorOf(
                  [&] { makeGaitController(GaitMethod::Angles, GaitPattern::Trot, tetra, params, genome); }),
              HasSubstr("genome: s0.FL.hip: must be within [-0.785398"));
  EXPECT_THAT(
      testing::inputErrorOf([&] { genomeLayout(GaitMethod::Angles, GaitPattern::Walk, tetra, params); }),
      HasSubstr("takes no phase pattern: it runs as trot"));
}

}  // namespace
}  // namespace leggen

#include "control/gait_pattern.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "leggen/control/gait.h"
#include "test_support.h"

namespace leggen {
namespace {

using ::testing::HasSubstr;

// Leg order (robot_model.h): four legs FL FR BL BR, six legs FL FR ML MR BL BR.
TEST(GaitPatternTest, TrotMovesDiagonalPairsTogetherHalfACycleApart) {
  // FL with BR, FR with BL.
  EXPECT_EQ(gaitPhaseOffsets(GaitPattern::Trot, 4), (std::vector<double>{0.0, 0.5, 0.5, 0.0}));
  // The tripod: FL, MR, BL against FR, ML, BR.
  EXPECT_EQ(gaitPhaseOffsets(GaitPattern::Trot, 6), (std::vector<double>{0.0, 0.5, 0.5, 0.0, 0.0, 0.5}));
}

TEST(GaitPatternTest, WalkIsAFourBeatLateralSequenceOnFourLegs) {
  // BL 0, FL 1/4, BR 1/2, FR 3/4.
  EXPECT_EQ(gaitPhaseOffsets(GaitPattern::Walk, 4), (std::vector<double>{0.25, 0.75, 0.0, 0.5}));
}

TEST(GaitPatternTest, WalkIsABackToFrontWaveOnSixLegs) {
  // Left side BL 0, ML 1/6, FL 2/6; right side half a cycle later: BR 3/6, MR 4/6, FR 5/6.
  const std::vector<double> o = gaitPhaseOffsets(GaitPattern::Walk, 6);
  ASSERT_EQ(o.size(), 6u);
  EXPECT_DOUBLE_EQ(o[4], 0.0);        // BL
  EXPECT_DOUBLE_EQ(o[2], 1.0 / 6.0);  // ML
  EXPECT_DOUBLE_EQ(o[0], 2.0 / 6.0);  // FL
  EXPECT_DOUBLE_EQ(o[5], 3.0 / 6.0);  // BR
  EXPECT_DOUBLE_EQ(o[3], 4.0 / 6.0);  // MR
  EXPECT_DOUBLE_EQ(o[1], 5.0 / 6.0);  // FR
}

// legPhase = frac(t / T − o): by hand for T = 2 s.
TEST(GaitPatternTest, LegPhaseIsTheDelayedFractionOfTheCycle) {
  EXPECT_DOUBLE_EQ(legPhase(0.0, 2.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(legPhase(1.0, 2.0, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(legPhase(0.5, 2.0, 0.25), 0.0);   // 0.25 − 0.25
  EXPECT_DOUBLE_EQ(legPhase(0.0, 2.0, 0.25), 0.75);  // −0.25 wraps to 0.75
  EXPECT_DOUBLE_EQ(legPhase(5.0, 2.0, 0.5), 0.0);    // 2.5 − 0.5 = 2
  EXPECT_DOUBLE_EQ(legPhase(5.5, 2.0, 0.5), 0.25);
  // Tiny negative fractions do not round up to 1.
  const double p = legPhase(0.5 - 1e-17, 2.0, 0.25);
  EXPECT_GE(p, 0.0);
  EXPECT_LT(p, 1.0);
}

// Simulates the phases over two cycles in fine time steps and records when each leg starts its
// swing (its phase crosses the stance fraction β) and how many legs swing at once.
struct SwingEvents {
  std::vector<std::pair<double, int>> starts;  // (time, leg)
  int mostSwingingAtOnce = 0;
};

SwingEvents simulateSwings(const std::vector<double>& offsets, double period, double stance) {
  SwingEvents events;
  const int steps = 24000;  // a multiple of 4 and 6: every event falls on a step
  const double dt = 2.0 * period / steps;
  auto inSwing = [&](std::size_t l, double t) { return legPhase(t, period, offsets[l]) >= stance; };
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt;
    int count = 0;
    for (std::size_t l = 0; l < offsets.size(); ++l) {
      // A swing starts at t when the leg is in the air just after t but not just before.
      if (!inSwing(l, t - 0.5 * dt) && inSwing(l, t + 0.5 * dt))
        events.starts.push_back({t, static_cast<int>(l)});
      count += inSwing(l, t + 0.5 * dt);  // counted between events, never on one
    }
    events.mostSwingingAtOnce = std::max(events.mostSwingingAtOnce, count);
  }
  return events;
}

// Walk: the legs start their swings one at a time, T/L apart, in the pattern's order; with the
// stance at 1 − 1/L no two legs are ever in the air together. Trot: the two diagonal groups
// start together, half a cycle apart.
TEST(GaitPatternTest, WalkStartsOneSwingAtATime) {
  for (int legs : {4, 6}) {
    const double period = 1.2;
    const double stance = 1.0 - 1.0 / legs;
    const SwingEvents e = simulateSwings(gaitPhaseOffsets(GaitPattern::Walk, legs), period, stance);
    ASSERT_EQ(e.starts.size(), 2u * legs) << legs << " legs";
    for (std::size_t i = 1; i < e.starts.size(); ++i)
      EXPECT_NEAR(e.starts[i].first - e.starts[i - 1].first, period / legs, 1e-9)
          << legs << " legs, event " << i;
    EXPECT_EQ(e.mostSwingingAtOnce, 1) << legs << " legs";
    // Order of the swings within a cycle, from the first swing of BL (left back).
    std::vector<int> order;
    for (const auto& [t, leg] : e.starts) order.push_back(leg);
    const auto first = std::find(order.begin(), order.end(), legs - 2);
    ASSERT_TRUE(first != order.end());
    std::vector<int> cycle(first, first + legs);
    if (legs == 4)
      EXPECT_EQ(cycle, (std::vector<int>{2, 0, 3, 1}));  // BL FL BR FR
    else
      EXPECT_EQ(cycle, (std::vector<int>{4, 2, 0, 5, 3, 1}));  // BL ML FL BR MR FR
  }
}

TEST(GaitPatternTest, TrotStartsTheDiagonalGroupsTogether) {
  for (int legs : {4, 6}) {
    const SwingEvents e = simulateSwings(gaitPhaseOffsets(GaitPattern::Trot, legs), 1.0, 0.5);
    ASSERT_EQ(e.starts.size(), 2u * legs);
    EXPECT_EQ(e.mostSwingingAtOnce, legs / 2);
    // Starts come in groups of L/2 at the same time, groups half a cycle apart.
    for (std::size_t i = 0; i < e.starts.size(); ++i) {
      const std::size_t group = i / (legs / 2);
      EXPECT_NEAR(e.starts[i].first, e.starts[0].first + 0.5 * group, 1e-9) << i;
    }
  }
}

// Angles and Locus time every leg by their states and refuse the walk; Ellipse takes both.
TEST(GaitPatternTest, OnlyEllipseCombinesWithWalk) {
  std::string why;
  EXPECT_TRUE(gaitCombinationAllowed(GaitMethod::Ellipse, GaitPattern::Walk));
  EXPECT_TRUE(gaitCombinationAllowed(GaitMethod::Ellipse, GaitPattern::Trot));
  EXPECT_TRUE(gaitCombinationAllowed(GaitMethod::Locus, GaitPattern::Trot));
  EXPECT_FALSE(gaitCombinationAllowed(GaitMethod::Locus, GaitPattern::Walk, &why));
  EXPECT_THAT(why, HasSubstr("takes no phase pattern: it runs as trot"));
  const RobotModel m = loadRobot(testing::repoPath("robots/tetra_l2j.json"));
  EXPECT_THAT(
      testing::inputErrorOf([&] { genomeLayout(GaitMethod::Locus, GaitPattern::Walk, m, defaultParams()); }),
      HasSubstr("method locus with pattern walk: not possible"));
  EXPECT_EQ(genomeLayout(GaitMethod::Ellipse, GaitPattern::Walk, m, defaultParams()).size(), 10u);
}

}  // namespace
}  // namespace leggen

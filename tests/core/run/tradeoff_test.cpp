// The speed–stability front of walks and its hypervolume, against hand-worked values and a grid
// count of the dominated area.
#include "leggen/run/tradeoff.h"

#include <gtest/gtest.h>

#include "leggen/common/rng.h"

namespace leggen {
namespace {

WalkResult walk(double d, double g, double b, WalkOutcome outcome = WalkOutcome::Completed) {
  WalkResult w;
  w.distance = d;
  w.instability = g;
  w.contacts = b;
  w.outcome = outcome;
  return w;
}

// L = 4, |B − 2| <= 1, reference G = 2 rad/s.
const TradeoffRule kRule{4, 1.0, 2.0};

std::vector<WalkResult> handSet() {
  return {walk(1.0, 0.5, 2.0),                     // 0: on the front
          walk(2.0, 1.0, 2.5),                     // 1: on the front
          walk(0.5, 0.8, 2.0),                     // 2: behind 0
          walk(3.0, 0.2, 0.5),                     // 3: on half a leg too few: |0.5 − 2| = 1.5
          walk(2.5, 0.3, 2.0, WalkOutcome::Fell),  // 4: fell
          walk(3.0, 2.5, 2.0),                     // 5: on the front, beyond the reference
          walk(1.0, 0.5, 2.0)};                    // 6: the same as 0
}

TEST(TradeoffTest, ViolationCountsTheContactExcessAndUnfinishedWalks) {
  const std::vector<WalkResult> w = handSet();
  EXPECT_EQ(tradeoffViolation(w[0], kRule), 0.0);
  EXPECT_EQ(tradeoffViolation(w[1], kRule), 0.0);
  EXPECT_EQ(tradeoffViolation(w[3], kRule), 0.5);
  EXPECT_EQ(tradeoffViolation(w[4], kRule), 4.0);
}

TEST(TradeoffTest, FrontKeepsTheFeasibleNonDominatedWalks) {
  EXPECT_EQ(tradeoffFront(handSet(), kRule), (std::vector<std::size_t>{0, 1, 5}));
}

TEST(TradeoffTest, HypervolumeOfTheHandSet) {
  // Strips from the most stable end: 1 m × (1.0 − 0.5) + 2 m × (2.0 − 1.0); walk 5 adds nothing.
  EXPECT_DOUBLE_EQ(tradeoffHypervolume(handSet(), kRule), 2.5);
  EXPECT_EQ(tradeoffHypervolume({}, kRule), 0.0);
  // Walking backwards covers nothing.
  EXPECT_EQ(tradeoffHypervolume(std::vector<WalkResult>{walk(-1.0, 0.1, 2.0)}, kRule), 0.0);
}

TEST(TradeoffTest, HypervolumeEqualsAGridCountOfTheDominatedArea) {
  Rng rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<WalkResult> walks;
    for (int i = 0; i < 30; ++i)
      walks.push_back(walk(rng.uniform(-0.5, 3.0), rng.uniform(0.0, 2.5), rng.uniform(0.5, 3.5)));
    // Count the centres of an n × n grid over [0, 3] × [0, 2] that some feasible walk dominates.
    const int n = 600;
    long inside = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double d = 3.0 * (i + 0.5) / n, g = 2.0 * (j + 0.5) / n;
        for (const WalkResult& w : walks)
          if (tradeoffViolation(w, kRule) == 0.0 && w.distance >= d && w.instability <= g) {
            ++inside;
            break;
          }
      }
    const double grid = 6.0 * static_cast<double>(inside) / (n * n);
    // Only cells the staircase boundary crosses can be miscounted: at most n columns plus n
    // rows of them, each of area 6 / n².
    EXPECT_NEAR(tradeoffHypervolume(walks, kRule), grid, 2.0 * n * 6.0 / (n * n)) << trial;
  }
}

TEST(TradeoffTest, HypervolumeByGenerationGrowsWithTheWalksSoFar) {
  const std::vector<WalkResult> w = handSet();
  const std::vector<WalkRow> rows{
      {0, 0, w[0], {}}, {0, 1, w[2], {}}, {1, 0, w[1], {}}, {1, 1, w[3], {}}, {2, 0, w[5], {}}};
  const std::vector<GenerationHypervolume> hv = hypervolumeByGeneration(rows, kRule);
  ASSERT_EQ(hv.size(), 3u);
  EXPECT_EQ(hv[0].generation, 0);
  EXPECT_DOUBLE_EQ(hv[0].hypervolume, 1.5);  // 1 m × (2 − 0.5)
  EXPECT_EQ(hv[0].frontSize, 1u);
  EXPECT_DOUBLE_EQ(hv[1].hypervolume, 2.5);
  EXPECT_EQ(hv[1].frontSize, 2u);
  EXPECT_DOUBLE_EQ(hv[2].hypervolume, 2.5);
  EXPECT_EQ(hv[2].frontSize, 3u);
}

}  // namespace
}  // namespace leggen

#include "leggen/ga/operators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace leggen {
namespace {

constexpr double kTight = 1e-12;  // hand-computed values below are exact up to round-off

// ---------------------------------------------------------------------------------------------
// Linear scaling
// ---------------------------------------------------------------------------------------------

// Normal branch. Raw {1, 2, 3, 4, 10}: min 1, max 10, mean 4, c = 1.2.
// Prescale test: (c mean - max) / (c - 1) = (4.8 - 10) / 0.2 = -26 < 1, so the plain branch:
// delta = 10 - 4 = 6, a = 0.2 * 4 / 6 = 2/15, b = 4 (10 - 4.8) / 6 = 52/15.
TEST(LinearScalingTest, PlainBranchByHand) {
  const LinearScaling s = linearScalingCoefficients(1.0, 10.0, 4.0);
  EXPECT_NEAR(s.a, 2.0 / 15.0, kTight);
  EXPECT_NEAR(s.b, 52.0 / 15.0, kTight);

  const std::vector<double> raw{1, 2, 3, 4, 10};
  const std::vector<double> scaled = scaleFitness(raw, ScalingMode::Faithful);
  // f' = (2 f + 52) / 15: 54/15, 56/15, 58/15, 60/15 = 4 (the mean stays), 72/15 = 4.8 = c * mean.
  const std::vector<double> expected{54.0 / 15, 56.0 / 15, 58.0 / 15, 4.0, 4.8};
  for (std::size_t i = 0; i < raw.size(); ++i) EXPECT_NEAR(scaled[i], expected[i], kTight) << i;
}

// Stretch branch. Raw {2, 10 x 9}: min 2, max 10, mean 9.2.
// Prescale test: (1.2 * 9.2 - 10) / 0.2 = 5.2 >= 2, so stretch: delta = 9.2 - 2 = 7.2,
// a = 9.2 / 7.2 = 23/18, b = -2 * 9.2 / 7.2 = -23/9. Then 2 -> 0 and 10 -> 230/18 - 46/18 = 92/9.
TEST(LinearScalingTest, StretchBranchByHand) {
  const LinearScaling s = linearScalingCoefficients(2.0, 10.0, 9.2);
  EXPECT_NEAR(s.a, 23.0 / 18.0, kTight);
  EXPECT_NEAR(s.b, -23.0 / 9.0, kTight);

  std::vector<double> raw(10, 10.0);
  raw[0] = 2.0;
  const std::vector<double> scaled = scaleFitness(raw, ScalingMode::Faithful);
  EXPECT_NEAR(scaled[0], 0.0, kTight);
  for (std::size_t i = 1; i < raw.size(); ++i) EXPECT_NEAR(scaled[i], 92.0 / 9.0, 1e-12) << i;
}

TEST(LinearScalingTest, EqualScoresAreNotScaled) {
  const LinearScaling s = linearScalingCoefficients(3.0, 3.0, 3.0);
  EXPECT_EQ(s.a, 1.0);
  EXPECT_EQ(s.b, 0.0);
  // The mean of three 0.1 is 0.10000000000000002 in double, a hair above the max: still "equal".
  const std::vector<double> raw{0.1, 0.1, 0.1};
  const std::vector<double> scaled = scaleFitness(raw, ScalingMode::Faithful);
  for (double f : scaled) EXPECT_EQ(f, 0.1);
}

// GAlib's GALinearScaling: any negative raw score zeroes every scaled fitness.
TEST(LinearScalingTest, FaithfulModeZeroesEverythingOnANegativeScore) {
  const std::vector<double> raw{-1.0, 2.0, 3.0};
  const std::vector<double> scaled = scaleFitness(raw, ScalingMode::Faithful);
  for (double f : scaled) EXPECT_EQ(f, 0.0);
}

// Shift remedy. Raw {-1, 2, 3} becomes {0, 3, 4}: min 0, max 4, mean 7/3.
// Prescale: (1.2 * 7/3 - 4) / 0.2 = -6 < 0, plain branch: delta = 4 - 7/3 = 5/3,
// a = 0.2 (7/3) / (5/3) = 0.28, b = (7/3)(4 - 2.8) / (5/3) = 1.68.
// Scaled: 0 -> 1.68, 3 -> 2.52, 4 -> 2.8 (= 1.2 * 7/3).
TEST(LinearScalingTest, ShiftModeMovesTheWorstToZeroFirst) {
  const std::vector<double> raw{-1.0, 2.0, 3.0};
  const std::vector<double> scaled = scaleFitness(raw, ScalingMode::Shift);
  EXPECT_NEAR(scaled[0], 1.68, kTight);
  EXPECT_NEAR(scaled[1], 2.52, kTight);
  EXPECT_NEAR(scaled[2], 2.8, kTight);
}

TEST(LinearScalingTest, ShiftModeEqualsFaithfulWithoutNegativeScores) {
  const std::vector<double> raw{0.0, 1.5, 7.0, 3.25};
  EXPECT_EQ(scaleFitness(raw, ScalingMode::Shift), scaleFitness(raw, ScalingMode::Faithful));
}

TEST(LinearScalingTest, ModeNamesRoundTrip) {
  for (ScalingMode mode : {ScalingMode::Faithful, ScalingMode::Shift}) {
    EXPECT_EQ(parseScalingMode(scalingModeName(mode)), mode);
  }
  EXPECT_EQ(scalingModeName(ScalingMode::Shift), "shift");
  EXPECT_FALSE(parseScalingMode("linear").has_value());
}

// ---------------------------------------------------------------------------------------------
// Roulette wheel
// ---------------------------------------------------------------------------------------------

// Weights {1, 2, 3, 4, 0}: expected frequencies 0.1, 0.2, 0.3, 0.4, 0. Pearson's chi-square over
// the four non-zero slots has 3 degrees of freedom; 16.27 is its 0.999 quantile, so a correct
// wheel fails this for only 0.1% of seeds (the seed is fixed, so the test is reproducible).
TEST(RouletteWheelTest, FrequenciesProportionalToWeights) {
  const std::vector<double> weights{1, 2, 3, 4, 0};
  const RouletteWheel wheel(weights);
  Rng rng(7);
  const int draws = 100000;
  std::vector<int> counts(weights.size(), 0);
  for (int i = 0; i < draws; ++i) ++counts[wheel.spin(rng)];

  EXPECT_EQ(counts[4], 0) << "a zero-weight slot must never be drawn";
  double chiSquare = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double expected = draws * weights[i] / 10.0;
    chiSquare += (counts[i] - expected) * (counts[i] - expected) / expected;
    EXPECT_NEAR(wheel.probability(i), weights[i] / 10.0, kTight);
  }
  EXPECT_LT(chiSquare, 16.27) << counts[0] << " " << counts[1] << " " << counts[2] << " " << counts[3];
}

// All-equal weights (the faithful mode's all-zero fitness included) give uniform selection.
// 5 slots, 50000 draws: each count ~ Binomial(50000, 0.2), sd = sqrt(50000 * 0.2 * 0.8) = 89.4;
// 5 sd = 447 bounds each count (a correct wheel fails one of five with probability ~3e-6).
TEST(RouletteWheelTest, AllZeroWeightsSelectUniformly) {
  const std::vector<double> weights(5, 0.0);
  const RouletteWheel wheel(weights);
  Rng rng(11);
  std::vector<int> counts(5, 0);
  for (int i = 0; i < 50000; ++i) ++counts[wheel.spin(rng)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 447);
}

TEST(RouletteWheelTest, OneDrawPerSpin) {
  const std::vector<double> weights{1, 3};
  const RouletteWheel wheel(weights);
  Rng a(3);
  Rng b(3);
  wheel.spin(a);
  b.uniform();
  EXPECT_EQ(a.state(), b.state());
}

// ---------------------------------------------------------------------------------------------
// Uniform crossover
// ---------------------------------------------------------------------------------------------

// mom all 0, dad all 1, 1000 genes x 200 crossovers: the number of sister genes taken from mom is
// Binomial(200000, 1/2), sd = 223.6; 5 sd = 1118. Brother is always the complement.
TEST(UniformCrossoverTest, EachGeneFromMomWithRateOneHalf) {
  const Genes mom(1000, 0.0);
  const Genes dad(1000, 1.0);
  Rng rng(5);
  long fromMom = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Genes sister, brother;
    uniformCrossover(mom, dad, sister, brother, rng);
    for (std::size_t i = 0; i < mom.size(); ++i) {
      if (sister[i] == 0.0) ++fromMom;
      EXPECT_EQ(sister[i] + brother[i], 1.0);
    }
  }
  EXPECT_NEAR(fromMom, 100000, 1118);
}

// Single-child form: same 1/2 rate (Binomial(100000, 1/2), sd 158; 5 sd = 791).
TEST(UniformCrossoverTest, SingleChildTakesEachParentHalfTheTime) {
  const Genes mom(1000, 0.0);
  const Genes dad(1000, 1.0);
  Rng rng(6);
  long fromMom = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Genes child = uniformCrossover(mom, dad, rng);
    fromMom += std::count(child.begin(), child.end(), 0.0);
  }
  EXPECT_NEAR(fromMom, 50000, 791);
}

// ---------------------------------------------------------------------------------------------
// Gaussian mutation
// ---------------------------------------------------------------------------------------------

TEST(GaussianMutationTest, PlanFollowsGalib) {
  // p * L < 1: coin flips.
  EXPECT_TRUE(mutationPlan(0.05, 10).perGeneCoin);
  // 0.05 * 26 = 1.3: ceil -> 2 steps for every child.
  EXPECT_FALSE(mutationPlan(0.05, 26).perGeneCoin);
  EXPECT_EQ(mutationPlan(0.05, 26).steps, 2);
  // 0.05f * 20.0f rounds to exactly 1.0f: not < 1, so one counted step.
  EXPECT_FALSE(mutationPlan(0.05, 20).perGeneCoin);
  EXPECT_EQ(mutationPlan(0.05, 20).steps, 1);
  EXPECT_EQ(mutationPlan(1.0, 3).steps, 3);
  EXPECT_EQ(mutationPlan(0.0, 26).steps, 0);
}

TEST(GaussianMutationTest, BoundsAlwaysHeld) {
  // Ranges much narrower than the unit step, and a degenerate one.
  const std::vector<GeneBounds> bounds{{0.0, 0.1}, {-0.2, 0.0}, {5.0, 5.0}, {-1.0, 1.0}};
  Rng rng(9);
  for (int trial = 0; trial < 20000; ++trial) {
    Genes genes{0.05, -0.1, 5.0, 0.9};
    gaussianMutate(genes, bounds, 0.5, rng);
    for (std::size_t i = 0; i < genes.size(); ++i) {
      ASSERT_GE(genes[i], bounds[i].lo);
      ASSERT_LE(genes[i], bounds[i].hi);
    }
  }
}

// Coin regime, L = 10, p = 0.05: the steps per call are Binomial(10, 0.05), mean 0.5, variance
// 0.475. Over 20000 calls the mean has sd sqrt(0.475 / 20000) = 0.0049; 5 sd = 0.025.
// With bounds far wider than any step, each step changes exactly one gene.
TEST(GaussianMutationTest, CoinRegimeStepCountIsBinomial) {
  const std::vector<GeneBounds> bounds(10, GeneBounds{-1e6, 1e6});
  Rng rng(13);
  const int calls = 20000;
  long steps = 0;
  for (int trial = 0; trial < calls; ++trial) {
    Genes genes(10, 0.0);
    const int n = gaussianMutate(genes, bounds, 0.05, rng);
    EXPECT_EQ(n, 10 - std::count(genes.begin(), genes.end(), 0.0));
    steps += n;
  }
  EXPECT_NEAR(static_cast<double>(steps) / calls, 0.5, 0.025);
}

// Counted regime, L = 26, p = 0.05: exactly ceil(1.3) = 2 steps per child, on genes drawn with
// replacement, so 1 gene changes when both draws hit the same gene (probability 1/26) and 2
// otherwise. Over 26000 children the one-gene count is Binomial(26000, 1/26): mean 1000, sd 31;
// 5 sd = 156.
TEST(GaussianMutationTest, CountedRegimeTakesExactlyCeilSteps) {
  const std::vector<GeneBounds> bounds(26, GeneBounds{-1e6, 1e6});
  Rng rng(17);
  int oneGene = 0;
  for (int trial = 0; trial < 26000; ++trial) {
    Genes genes(26, 0.0);
    ASSERT_EQ(gaussianMutate(genes, bounds, 0.05, rng), 2);
    const auto changed = 26 - std::count(genes.begin(), genes.end(), 0.0);
    ASSERT_TRUE(changed == 1 || changed == 2);
    if (changed == 1) ++oneGene;
  }
  EXPECT_NEAR(oneGene, 1000, 156);
}

// The step before clamping is N(0, 1) whatever the range: one gene, p = 1 (one counted step),
// bounds wide enough never to clamp. Over 100000 steps: mean sd 0.0032 (5 sd = 0.016), sample
// variance sd sqrt(2 / 100000) = 0.0045 (5 sd = 0.023).
TEST(GaussianMutationTest, StepHasUnitVarianceBeforeClamping) {
  const std::vector<GeneBounds> bounds{{-1e6, 1e6}};
  Rng rng(19);
  const int n = 100000;
  double sum = 0.0, sumSq = 0.0;
  for (int i = 0; i < n; ++i) {
    Genes genes{0.0};
    gaussianMutate(genes, bounds, 1.0, rng);
    sum += genes[0];
    sumSq += genes[0] * genes[0];
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.016);
  EXPECT_NEAR(sumSq / n - mean * mean, 1.0, 0.023);
}

// The same unit step on a narrow range mostly lands on a bound: range [0, 0.1] from 0.05, the
// step leaves the range unless |z| < 0.05, probability 2 Phi(0.05) - 1 = 0.0399.
TEST(GaussianMutationTest, UnitStepIsClampedOnNarrowRanges) {
  const std::vector<GeneBounds> bounds{{0.0, 0.1}};
  Rng rng(23);
  const int n = 20000;
  int onBound = 0;
  for (int i = 0; i < n; ++i) {
    Genes genes{0.05};
    gaussianMutate(genes, bounds, 1.0, rng);
    if (genes[0] == 0.0 || genes[0] == 0.1) ++onBound;
  }
  // Binomial(20000, 0.9601): mean 19202, sd 27.7; 5 sd = 139.
  EXPECT_NEAR(onBound, 19202, 139);
}

}  // namespace
}  // namespace leggen

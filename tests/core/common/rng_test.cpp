#include "leggen/common/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace leggen {
namespace {

// Reference values of SplitMix64 from seed 0 (Vigna's reference implementation): the first three
// outputs are 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4, 0x06c45d188009454f. Our seeding uses them
// as the xoshiro state, so the state after construction must equal them.
TEST(RngTest, SeedingUsesSplitMix64) {
  Rng rng(0);
  EXPECT_EQ(rng.state()[0], 0xe220a8397b1dcdafULL);
  EXPECT_EQ(rng.state()[1], 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(rng.state()[2], 0x06c45d188009454fULL);
}

// xoshiro256** from state {1, 2, 3, 4}: result = rotl(2 * 5, 7) * 9 = 1280 * 9 = 11520, and the
// next one is computed by hand from the update rule: s = {7, 0, 262146, 0x0000600000000000 | ...}.
TEST(RngTest, XoshiroStepMatchesHandComputation) {
  Rng rng;
  rng.setState({1, 2, 3, 4});
  EXPECT_EQ(rng.next(), 11520u);
  // After one step: t = 2 << 17 = 262144; s2 = 3^1 = 2; s3 = 4^2 = 6; s1 = 2^2 = 0; s0 = 1^6 = 7;
  // s2 ^= t -> 262146; s3 = rotl(6, 45).
  const Rng::State expected{7, 0, 262146, (6ULL << 45) | (6ULL >> 19)};
  EXPECT_EQ(rng.state(), expected);
  // Next output: rotl(0 * 5, 7) * 9 = 0.
  EXPECT_EQ(rng.next(), 0u);
}

TEST(RngTest, UniformMomentsAndRange) {
  Rng rng(42);
  const int n = 200000;
  double sum = 0.0, sumSq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    sum += u;
    sumSq += u * u;
  }
  const double mean = sum / n;
  const double var = sumSq / n - mean * mean;
  // U(-2, 3): mean 0.5, variance 25/12. Standard error of the mean: sqrt(25/12/n) = 0.0032.
  EXPECT_NEAR(mean, 0.5, 5 * 0.0032);
  EXPECT_NEAR(var, 25.0 / 12.0, 0.03);
}

TEST(RngTest, GaussianMoments) {
  Rng rng(7);
  const int n = 200000;
  double sum = 0.0, sumSq = 0.0;
  int within1 = 0;
  for (int i = 0; i < n; ++i) {
    const double g = rng.gaussian();
    sum += g;
    sumSq += g * g;
    if (std::abs(g) < 1.0) ++within1;
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * std::sqrt(1.0 / n));
  EXPECT_NEAR(sumSq / n, 1.0, 0.02);
  // P(|Z| < 1) = erf(1/sqrt 2) = 0.682689.
  EXPECT_NEAR(static_cast<double>(within1) / n, 0.682689, 0.005);
}

TEST(RngTest, BelowIsUniformOverSmallRange) {
  Rng rng(3);
  std::vector<int> counts(7, 0);
  const int n = 70000;
  for (int i = 0; i < n; ++i) ++counts[rng.below(7)];
  // Each count ~ Binomial(n, 1/7): mean 10000, sd 92.6.
  for (int c : counts) EXPECT_NEAR(c, 10000, 5 * 92.6);
}

TEST(RngTest, StateRoundTripRepeatsStream) {
  Rng a(99);
  for (int i = 0; i < 10; ++i) a.next();
  const Rng::State saved = a.state();
  const double first = a.gaussian();
  Rng b;
  b.setState(saved);
  EXPECT_EQ(b.gaussian(), first);
}

TEST(RngTest, DerivedSeedsDifferPerComponent) {
  const std::uint64_t s = Rng::deriveSeed(1, 2, 3, 4);
  EXPECT_EQ(s, Rng::deriveSeed(1, 2, 3, 4));
  EXPECT_NE(s, Rng::deriveSeed(1, 2, 4, 3));
  EXPECT_NE(s, Rng::deriveSeed(2, 2, 3, 4));
  EXPECT_NE(s, Rng::deriveSeed(1, 3, 3, 4));
}

}  // namespace
}  // namespace leggen

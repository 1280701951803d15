#include "leggen/stats/mann_whitney.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "stats_test_support.h"

namespace leggen {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;

constexpr double kTight = 1e-12;   // exact rational values, up to round-off
constexpr double kPrinted = 5e-5;  // values quoted to four decimals in the literature

// ---------------------------------------------------------------------------------------------
// The exact null distribution
// ---------------------------------------------------------------------------------------------

// The counts are the frequencies behind the published tables of P(U <= u) (Mann & Whitney 1947,
// Table I; Siegel 1956, Table J): e.g. n1 = n2 = 3 gives P(U <= 0, 1, 2, 3, 4) = 1/20, 2/20,
// 4/20, 7/20, 10/20 = .050 .100 .200 .350 .500. We re-derived every list below by enumerating all
// C(N, n1) arrangements (and they are the coefficients of the Gaussian binomial [N choose n1]_q).
TEST(MannWhitneyNullTest, SmallTables) {
  EXPECT_THAT(mannWhitneyNullCounts(3, 3), ElementsAre(1, 1, 2, 3, 3, 3, 3, 2, 1, 1));
  EXPECT_THAT(mannWhitneyNullCounts(3, 4), ElementsAre(1, 1, 2, 3, 4, 4, 5, 4, 4, 3, 2, 1, 1));
  EXPECT_THAT(mannWhitneyNullCounts(4, 4), ElementsAre(1, 1, 2, 3, 5, 5, 7, 7, 8, 7, 7, 5, 5, 3, 2, 1, 1));
  EXPECT_THAT(mannWhitneyNullCounts(1, 1), ElementsAre(1, 1));
}

// An independent check of the recurrence: enumerate every way of choosing which n1 of the N
// ranks belong to sample 1 (a bit mask), count the pairs sample 1 wins, and tally.
std::vector<double> enumerateNullCounts(int n1, int n2) {
  const int n = n1 + n2;
  std::vector<double> counts(static_cast<std::size_t>(n1 * n2 + 1), 0.0);
  for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
    if (std::popcount(mask) != n1) continue;
    int u = 0;
    int belowFromSample2 = 0;
    for (int rank = 0; rank < n; ++rank) {
      if (mask & (1u << rank))
        u += belowFromSample2;
      else
        ++belowFromSample2;
    }
    counts[static_cast<std::size_t>(u)] += 1.0;
  }
  return counts;
}

TEST(MannWhitneyNullTest, RecurrenceMatchesBruteForceEnumeration) {
  for (int n1 = 1; n1 <= 7; ++n1) {
    for (int n2 = 1; n2 <= 7; ++n2) {
      EXPECT_THAT(mannWhitneyNullCounts(static_cast<std::size_t>(n1), static_cast<std::size_t>(n2)),
                  ElementsAreArray(enumerateNullCounts(n1, n2)))
          << "n1 = " << n1 << ", n2 = " << n2;
    }
  }
}

// At the largest exact size, 50 + 50: the counts sum to C(100, 50) = 100891344545564193334812497256,
// are symmetric, and P(U <= 1000) = 0.042725607759135885, computed with exact integers by a
// different algorithm (the product formula of the Gaussian binomial, in Python).
TEST(MannWhitneyNullTest, FiftyAndFifty) {
  const std::vector<double> counts = mannWhitneyNullCounts(50, 50);
  ASSERT_EQ(counts.size(), 2501u);
  double total = 0.0;
  for (double c : counts) total += c;
  EXPECT_NEAR(total / 1.00891344545564193334812497256e29, 1.0, 1e-13);
  for (std::size_t u = 0; u <= 1250; ++u) EXPECT_EQ(counts[u], counts[2500 - u]) << u;
  EXPECT_EQ(counts[0], 1.0);
  EXPECT_EQ(counts[10], 42.0);  // partitions of 10 (all fit in a 50 x 50 box)

  double tail = 0.0;
  for (std::size_t u = 0; u <= 1000; ++u) tail += counts[u];
  EXPECT_NEAR(tail / total, 0.042725607759135885, 1e-13);
  EXPECT_NEAR(mannWhitneyExactPValue(1000, 50, 50), 2 * 0.042725607759135885, 1e-13);
}

TEST(MannWhitneyNullTest, SizesCommute) {
  EXPECT_EQ(mannWhitneyNullCounts(3, 9), mannWhitneyNullCounts(9, 3));
}

// Critical values of the published tables (two-sided alpha = 0.05, the largest U with p <= 0.05):
// 5 for 6 + 6, 6 for 5 + 8, 23 for 10 + 10. The exact p just below and above the critical value
// (2 P(U <= u), from the enumerated counts: 2 x 19/924, 2 x 30/924, 2 x 29/1287, 2 x 42/1287,
// 2 x 3996/184756, 2 x 4843/184756).
TEST(MannWhitneyNullTest, CriticalValuesOfThePublishedTables) {
  EXPECT_NEAR(mannWhitneyExactPValue(5, 6, 6), 38.0 / 924.0, kTight);
  EXPECT_NEAR(mannWhitneyExactPValue(6, 6, 6), 60.0 / 924.0, kTight);
  EXPECT_NEAR(mannWhitneyExactPValue(6, 5, 8), 58.0 / 1287.0, kTight);
  EXPECT_NEAR(mannWhitneyExactPValue(7, 5, 8), 84.0 / 1287.0, kTight);
  EXPECT_NEAR(mannWhitneyExactPValue(23, 10, 10), 7992.0 / 184756.0, kTight);
  EXPECT_NEAR(mannWhitneyExactPValue(24, 10, 10), 9686.0 / 184756.0, kTight);
  EXPECT_LE(mannWhitneyExactPValue(23, 10, 10), 0.05);
  EXPECT_GT(mannWhitneyExactPValue(24, 10, 10), 0.05);
}

// ---------------------------------------------------------------------------------------------
// The test, exact p-values
// ---------------------------------------------------------------------------------------------

// Complete separation. 3 + 3: one arrangement of C(6, 3) = 20 gives U = 0, so P(U <= 0) = 1/20
// and the two-sided p is 0.1. 5 + 5: 2 / C(10, 5) = 2/252 = 0.00794.
TEST(MannWhitneyTest, CompleteSeparation) {
  const MannWhitneyResult small = mannWhitneyTest(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6});
  EXPECT_EQ(small.u1, 0.0);
  EXPECT_EQ(small.u2, 9.0);
  EXPECT_EQ(small.u, 0.0);
  EXPECT_EQ(small.method, MannWhitneyMethod::Exact);
  EXPECT_NEAR(small.p, 0.1, kTight);
  EXPECT_EQ(small.probabilityOfSuperiority, 0.0);
  EXPECT_EQ(small.rankBiserial, -1.0);

  const MannWhitneyResult five =
      mannWhitneyTest(std::vector<double>{6, 7, 8, 9, 10}, std::vector<double>{1, 2, 3, 4, 5});
  EXPECT_EQ(five.u1, 25.0);
  EXPECT_EQ(five.u, 0.0);
  EXPECT_NEAR(five.p, 2.0 / 252.0, kTight);
  EXPECT_NEAR(five.p, 0.00794, 5e-6);
  EXPECT_EQ(five.probabilityOfSuperiority, 1.0);
  EXPECT_EQ(five.rankBiserial, 1.0);
}

// Siegel (1956), "Nonparametric Statistics for the Behavioral Sciences", the small-sample U test
// example: experimental scores 9, 11, 15, control scores 6, 8, 10, 13. Pooled order
// C6 C8 E9 C10 E11 C13 E15: the E scores beat 2, 3 and 4 controls, U_E = 9, so U = 12 - 9 = 3;
// Siegel's Table J gives P(U <= 3) = .200 for 3 + 4 (one-tailed), 7/35 from the counts above.
// Two-sided: 0.4.
TEST(MannWhitneyTest, SiegelSmallSampleExample) {
  const std::vector<double> experimental{9, 11, 15};
  const std::vector<double> control{6, 8, 10, 13};
  const MannWhitneyResult r = mannWhitneyTest(experimental, control);
  EXPECT_EQ(r.rankSum1, 3.0 + 5.0 + 7.0);
  EXPECT_EQ(r.u1, 9.0);
  EXPECT_EQ(r.u2, 3.0);
  EXPECT_EQ(r.u, 3.0);
  EXPECT_FALSE(r.hasTies);
  EXPECT_EQ(r.method, MannWhitneyMethod::Exact);
  EXPECT_NEAR(r.p / 2.0, 0.200, kTight);
  EXPECT_NEAR(r.p, 0.4, kTight);
  EXPECT_NEAR(r.probabilityOfSuperiority, 0.75, kTight);
  EXPECT_NEAR(r.rankBiserial, 0.5, kTight);
}

// Wikipedia, "Mann-Whitney U test", the tortoise-and-hare illustration: finishing order
// T H H H H H T T T T T H. As finishing times (1 = first home): tortoises 1, 7, 8, 9, 10, 11, hares
// 2, 3, 4, 5, 6, 12. The page gets U_T = 11 and U_H = 25 (pairs each side wins, a win being a
// smaller time). Here a "win" of sample 1 is a larger value, so with the times U1 = 25 (the hares'
// wins) and U2 = 11; the reported U is 11 either way. Exact two-sided p = 2 x 143/924 = 13/42
// (from the counts of 6 + 6), not significant (the table's critical value is 5), as on the page.
TEST(MannWhitneyTest, TortoiseAndHare) {
  const std::vector<double> tortoises{1, 7, 8, 9, 10, 11};
  const std::vector<double> hares{2, 3, 4, 5, 6, 12};
  const MannWhitneyResult r = mannWhitneyTest(tortoises, hares);
  EXPECT_EQ(r.u1, 25.0);
  EXPECT_EQ(r.u2, 11.0);
  EXPECT_EQ(r.u, 11.0);
  EXPECT_NEAR(r.p, 13.0 / 42.0, kTight);
}

// Hollander & Wolfe (1973), "Nonparametric Statistical Methods", p. 69: permeability constants of
// the human chorioamnion, at term (x) and at 12 to 26 weeks (y). It is the example of R's
// ?wilcox.test, which prints W = 35 (= U1) and, for alternative = "greater", the exact
// p = 0.1272; the two-sided exact p is twice that, 764/3003 = 0.2544. Effect sizes by hand:
// A = 35/50 = 0.7, r = (35 - 15)/50 = 0.4.
const std::vector<double> kAtTerm{0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
const std::vector<double> kEarly{1.15, 0.88, 0.90, 0.74, 1.21};

TEST(MannWhitneyTest, HollanderWolfeExact) {
  const MannWhitneyResult r = mannWhitneyTest(kAtTerm, kEarly);
  EXPECT_EQ(r.n1, 10u);
  EXPECT_EQ(r.n2, 5u);
  EXPECT_EQ(r.u1, 35.0);
  EXPECT_EQ(r.u2, 15.0);
  EXPECT_EQ(r.u, 15.0);
  EXPECT_EQ(r.method, MannWhitneyMethod::Exact);
  EXPECT_NEAR(r.p / 2.0, 0.1272, kPrinted);
  EXPECT_NEAR(r.p, 764.0 / 3003.0, kTight);
  EXPECT_NEAR(r.probabilityOfSuperiority, 0.7, kTight);
  EXPECT_NEAR(r.rankBiserial, 0.4, kTight);
}

// The same data through the normal approximation (no ties, so sigma^2 = n1 n2 (N + 1) / 12 =
// 50 x 16 / 12 = 200/3, sigma = 8.16497, |U1 - mu| = |35 - 25| = 10):
//  - without continuity correction z = 10 / 8.16497 = 1.224745, two-sided p = 0.2207, the value
//    R prints for wilcox.test(x, y, exact = FALSE, correct = FALSE);
//  - with it z = 9.5 / 8.16497 = 1.163508, p = 2 (1 - Phi(1.163508)) = 0.244624.
TEST(MannWhitneyTest, HollanderWolfeNormalApproximation) {
  MannWhitneyOptions options;
  options.method = MannWhitneyMethod::Normal;
  options.continuityCorrection = false;
  const MannWhitneyResult plain = mannWhitneyTest(kAtTerm, kEarly, options);
  EXPECT_EQ(plain.method, MannWhitneyMethod::Normal);
  EXPECT_NEAR(plain.z, 10.0 / std::sqrt(200.0 / 3.0), kTight);
  EXPECT_NEAR(plain.p, 0.2207, kPrinted);

  options.continuityCorrection = true;
  const MannWhitneyResult corrected = mannWhitneyTest(kAtTerm, kEarly, options);
  EXPECT_NEAR(corrected.z, 9.5 / std::sqrt(200.0 / 3.0), kTight);
  EXPECT_NEAR(corrected.p, 0.244624, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// The test with ties: normal approximation, by hand
// ---------------------------------------------------------------------------------------------

// x = 1, 2, 2, 3 and y = 2, 3, 3, 4, 5 (n1 = 4, n2 = 5, N = 9). Pooled sorted:
//   1x | 2x 2x 2y | 3x 3y 3y | 4y | 5y   ranks 1 | 3 3 3 | 6 6 6 | 8 | 9 (mid-ranks of 2-4, 5-7).
// R1 = 1 + 3 + 3 + 6 = 13, U1 = 13 - 4 x 5 / 2 = 3, U2 = 20 - 3 = 17, U = 3.
// Two tie groups of 3: sum(t^3 - t) = 24 + 24 = 48.
// sigma^2 = 20/12 [10 - 48 / (9 x 8)] = (5/3)(28/3) = 140/9, sigma = 3.944053.
// mu = 10, |U1 - mu| - 1/2 = 6.5, z = -6.5 / 3.944053 = -1.648051 (sample 1 is the smaller),
// p = 2 (1 - Phi(1.648051)) = 2 x 0.0496711 = 0.0993422.
TEST(MannWhitneyTest, TiesUseTheTieCorrectedNormalApproximation) {
  const std::vector<double> x{1, 2, 2, 3};
  const std::vector<double> y{2, 3, 3, 4, 5};
  const MannWhitneyResult r = mannWhitneyTest(x, y);
  EXPECT_TRUE(r.hasTies);
  EXPECT_EQ(r.method, MannWhitneyMethod::Normal);
  EXPECT_EQ(r.rankSum1, 13.0);
  EXPECT_EQ(r.u1, 3.0);
  EXPECT_EQ(r.u2, 17.0);
  EXPECT_EQ(r.u, 3.0);
  EXPECT_NEAR(r.z, -6.5 / std::sqrt(140.0 / 9.0), kTight);
  EXPECT_NEAR(r.z, -1.648051, 1e-6);
  EXPECT_NEAR(r.p, 0.0993422, 1e-7);
  EXPECT_NEAR(r.probabilityOfSuperiority, 3.0 / 20.0, kTight);
  EXPECT_NEAR(r.rankBiserial, -0.7, kTight);
}

TEST(MannWhitneyTest, EverythingTiedGivesPOne) {
  const MannWhitneyResult r = mannWhitneyTest(std::vector<double>{2, 2}, std::vector<double>{2, 2, 2});
  EXPECT_EQ(r.method, MannWhitneyMethod::Normal);
  EXPECT_EQ(r.u1, 3.0);
  EXPECT_EQ(r.z, 0.0);
  EXPECT_EQ(r.p, 1.0);
  EXPECT_EQ(r.probabilityOfSuperiority, 0.5);
  EXPECT_EQ(r.rankBiserial, 0.0);
}

// x = 1, 4 and y = 2, 3: U1 = 2 = mu. Exact: 2 P(U <= 2) = 2 x 4/6 > 1, capped at 1. Normal with
// the continuity correction: |U1 - mu| = 0 is clamped at 0, z = 0, p = 1.
TEST(MannWhitneyTest, NoDifferenceGivesPOne) {
  const std::vector<double> x{1, 4};
  const std::vector<double> y{2, 3};
  EXPECT_EQ(mannWhitneyTest(x, y).p, 1.0);
  MannWhitneyOptions normal;
  normal.method = MannWhitneyMethod::Normal;
  EXPECT_EQ(mannWhitneyTest(x, y, normal).p, 1.0);
}

// ---------------------------------------------------------------------------------------------
// Symmetry, method choice, preconditions
// ---------------------------------------------------------------------------------------------

void expectMirrored(const MannWhitneyResult& a, const MannWhitneyResult& b) {
  EXPECT_EQ(a.n1, b.n2);
  EXPECT_EQ(a.u1, b.u2);
  EXPECT_EQ(a.u2, b.u1);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.method, b.method);
  EXPECT_NEAR(a.p, b.p, kTight);
  EXPECT_NEAR(a.z, -b.z, kTight);
  EXPECT_NEAR(a.probabilityOfSuperiority, 1.0 - b.probabilityOfSuperiority, kTight);
  EXPECT_NEAR(a.rankBiserial, -b.rankBiserial, kTight);
}

TEST(MannWhitneyTest, SwappingTheSamplesKeepsP) {
  expectMirrored(mannWhitneyTest(kAtTerm, kEarly), mannWhitneyTest(kEarly, kAtTerm));
  const std::vector<double> x{1, 2, 2, 3};
  const std::vector<double> y{2, 3, 3, 4, 5};
  expectMirrored(mannWhitneyTest(x, y), mannWhitneyTest(y, x));
}

// count values offset, offset + 1, ...
std::vector<double> shiftedRange(int count, double offset) {
  std::vector<double> v;
  for (int i = 0; i < count; ++i) v.push_back(i + offset);
  return v;
}

// Sample 1 = 0.25, 1.25, ..., 49.25 and sample 2 = 10, 11, ..., 59 (no ties). Value i + 0.25
// beats j + 10 for j <= i - 10, so U1 = 1 + 2 + ... + 40 = 820 of 2500. Exact two-sided
// p = 2 P(U <= 820) = 0.002808316638770783 (exact integers, Python, product formula). The normal
// approximation gives z = (820 - 1250 + 0.5) / sqrt(2500 x 101 / 12) = -2.960896 and
// p = 0.0030675, close to the exact value at these sizes. One more value in sample 1 (51 > 50)
// and Auto switches to the normal approximation.
TEST(MannWhitneyTest, AutoIsExactUpToFiftyAndNormalBeyond) {
  const std::vector<double> x = shiftedRange(50, 0.25);
  const std::vector<double> y = shiftedRange(50, 10.0);
  const MannWhitneyResult exact = mannWhitneyTest(x, y);
  EXPECT_EQ(exact.method, MannWhitneyMethod::Exact);
  EXPECT_EQ(exact.u1, 820.0);
  EXPECT_NEAR(exact.p, 0.002808316638770783, 1e-15);

  MannWhitneyOptions normal;
  normal.method = MannWhitneyMethod::Normal;
  const MannWhitneyResult approx = mannWhitneyTest(x, y, normal);
  EXPECT_NEAR(approx.z, -429.5 / std::sqrt(2500.0 * 101.0 / 12.0), kTight);
  EXPECT_NEAR(approx.p, 0.0030675, 1e-7);

  const MannWhitneyResult large = mannWhitneyTest(shiftedRange(51, 0.25), y);
  EXPECT_EQ(large.method, MannWhitneyMethod::Normal);
  EXPECT_EQ(large.n1, 51u);
}

TEST(MannWhitneyTest, PreconditionsAreEnforced) {
  const testing::ThrowOnDemandFailure guard;
  const std::vector<double> none;
  const std::vector<double> some{1, 2};
  const std::vector<double> tied{2, 3};
  EXPECT_THROW(mannWhitneyTest(none, some), testing::DemandFailed);
  EXPECT_THROW(mannWhitneyTest(some, std::vector<double>{std::nan("")}), testing::DemandFailed);
  MannWhitneyOptions exact;
  exact.method = MannWhitneyMethod::Exact;
  EXPECT_THROW(mannWhitneyTest(some, tied, exact), testing::DemandFailed);
  EXPECT_THROW(mannWhitneyExactPValue(2.5, 2, 2), testing::DemandFailed);
  EXPECT_THROW(mannWhitneyNullCounts(0, 3), testing::DemandFailed);
}

}  // namespace
}  // namespace leggen

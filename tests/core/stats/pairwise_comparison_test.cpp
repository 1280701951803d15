#include "leggen/stats/pairwise_comparison.h"

#include <gtest/gtest.h>

#include <vector>

#include "leggen/stats/holm.h"

namespace leggen {
namespace {

constexpr double kTight = 1e-12;

// Hollander & Wolfe (1973), p. 69 (the example of R's ?wilcox.test), see mann_whitney_test.cpp:
// sorted x 0.73 0.80 0.83 1.04 1.38 | 1.45 1.46 1.64 1.89 1.91 -> median (1.38 + 1.45) / 2 = 1.415;
// sorted y 0.74 0.88 0.90 1.15 1.21 -> median 0.90. U1 = 35, exact two-sided p = 764/3003.
TEST(PairwiseComparisonTest, CarriesNamesMediansAndTheTest) {
  const std::vector<double> x{0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y{1.15, 0.88, 0.90, 0.74, 1.21};
  const PairwiseComparison c = compareGroups("x", x, "y", y);
  EXPECT_EQ(c.name1, "x");
  EXPECT_EQ(c.name2, "y");
  EXPECT_EQ(c.test.n1, 10u);
  EXPECT_EQ(c.test.n2, 5u);
  EXPECT_NEAR(c.median1, 1.415, kTight);
  EXPECT_NEAR(c.median2, 0.90, kTight);
  EXPECT_EQ(c.largerByMedian, LargerGroup::First);
  EXPECT_EQ(largerGroupName(c), "x");
  EXPECT_EQ(c.test.u1, 35.0);
  EXPECT_EQ(c.test.u, 15.0);
  EXPECT_NEAR(c.test.p, 764.0 / 3003.0, kTight);
  EXPECT_EQ(c.pAdjusted, c.test.p);  // a family of one
  EXPECT_NEAR(c.test.probabilityOfSuperiority, 0.7, kTight);
  EXPECT_NEAR(c.test.rankBiserial, 0.4, kTight);

  const PairwiseComparison swapped = compareGroups("y", y, "x", x);
  EXPECT_EQ(swapped.largerByMedian, LargerGroup::Second);
  EXPECT_EQ(largerGroupName(swapped), "x");
}

TEST(PairwiseComparisonTest, EqualMediansNameNoGroup) {
  const PairwiseComparison c =
      compareGroups("a", std::vector<double>{1, 2, 3}, "b", std::vector<double>{0, 2, 9});
  EXPECT_EQ(c.largerByMedian, LargerGroup::Neither);
  EXPECT_EQ(largerGroupName(c), "");
}

// Three comparisons: complete separation at 3 + 3 (p = 0.1), at 5 + 5 (p = 2/252) and the
// Siegel example (p = 0.4); Holm over the family, in the family's order.
TEST(PairwiseComparisonTest, HolmOverAFamily) {
  std::vector<PairwiseComparison> family;
  family.push_back(compareGroups("a", std::vector<double>{1, 2, 3}, "b", std::vector<double>{4, 5, 6}));
  family.push_back(
      compareGroups("c", std::vector<double>{1, 2, 3, 4, 5}, "d", std::vector<double>{6, 7, 8, 9, 10}));
  family.push_back(
      compareGroups("E", std::vector<double>{9, 11, 15}, "C", std::vector<double>{6, 8, 10, 13}));
  adjustHolm(family);

  // By hand: sorted 2/252 x 3 = 0.0238..., 0.1 x 2 = 0.2, 0.4 x 1 -> max(0.2, 0.4) = 0.4.
  EXPECT_NEAR(family[0].pAdjusted, 0.2, kTight);
  EXPECT_NEAR(family[1].pAdjusted, 6.0 / 252.0, kTight);
  EXPECT_NEAR(family[2].pAdjusted, 0.4, kTight);
  // The raw p-values are untouched.
  EXPECT_NEAR(family[0].test.p, 0.1, kTight);
  EXPECT_NEAR(family[1].test.p, 2.0 / 252.0, kTight);
  EXPECT_NEAR(family[2].test.p, 0.4, kTight);
}

}  // namespace
}  // namespace leggen

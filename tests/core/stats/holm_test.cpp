#include "leggen/stats/holm.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "stats_test_support.h"

namespace leggen {
namespace {

using ::testing::DoubleNear;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

constexpr double kTight = 1e-15;

// Wikipedia, "Holm-Bonferroni method", example: four hypotheses with p = 0.01, 0.04, 0.03, 0.005
// at alpha = 0.05; H4 and H1 are rejected, H3 and H2 are not. By hand (m = 4), sorted ascending:
//   H4 0.005 x 4 = 0.02                 -> 0.02
//   H1 0.01  x 3 = 0.03, max(0.02, .)   -> 0.03
//   H3 0.03  x 2 = 0.06, max(0.03, .)   -> 0.06
//   H2 0.04  x 1 = 0.04, max(0.06, .)   -> 0.06 (monotone: never below a smaller raw p's value)
// In the input order: 0.03, 0.06, 0.06, 0.02; <= 0.05 exactly for H1 and H4, as in the example.
TEST(HolmTest, WorkedExample) {
  const std::vector<double> p{0.01, 0.04, 0.03, 0.005};
  EXPECT_THAT(holmAdjust(p), ElementsAre(DoubleNear(0.03, kTight), DoubleNear(0.06, kTight),
                                         DoubleNear(0.06, kTight), DoubleNear(0.02, kTight)));
}

// 0.5 x 3, 0.6 x 2 and 0.9 x 1 are 1.5, 1.2 and 0.9: the first two are capped at 1 and the running
// maximum lifts the last to 1 as well.
TEST(HolmTest, CappedAtOne) {
  EXPECT_THAT(holmAdjust(std::vector<double>{0.9, 0.5, 0.6}), ElementsAre(1.0, 1.0, 1.0));
}

// 0.02 x 2 = 0.04, then 0.021 x 1 = 0.021 is raised to 0.04 to keep the order of the raw values.
TEST(HolmTest, MonotoneInTheRawOrder) {
  EXPECT_THAT(holmAdjust(std::vector<double>{0.021, 0.02}),
              ElementsAre(DoubleNear(0.04, kTight), DoubleNear(0.04, kTight)));
}

// Equal raw values get equal adjusted values: 0.01 x 3 = 0.03 and max(0.03, 0.01 x 2) = 0.03.
TEST(HolmTest, TiedPValues) {
  EXPECT_THAT(holmAdjust(std::vector<double>{0.2, 0.01, 0.01}),
              ElementsAre(DoubleNear(0.2, kTight), DoubleNear(0.03, kTight), DoubleNear(0.03, kTight)));
}

TEST(HolmTest, FamiliesOfOneAndNone) {
  EXPECT_THAT(holmAdjust(std::vector<double>{0.042}), ElementsAre(0.042));
  EXPECT_THAT(holmAdjust(std::vector<double>{}), IsEmpty());
}

TEST(HolmTest, RejectsValuesThatAreNotProbabilities) {
  const testing::ThrowOnDemandFailure guard;
  EXPECT_THROW(holmAdjust(std::vector<double>{0.5, 1.2}), testing::DemandFailed);
  EXPECT_THROW(holmAdjust(std::vector<double>{-0.1}), testing::DemandFailed);
}

}  // namespace
}  // namespace leggen

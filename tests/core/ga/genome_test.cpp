#include "leggen/ga/genome.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "leggen/common/error.h"

namespace leggen {
namespace {

using Problems = std::vector<std::string>;

TEST(GenomeTest, ValidBoundsPass) { EXPECT_NO_THROW(validateBounds({{0.0, 1.0}, {-2.0, -2.0}})); }

TEST(GenomeTest, BadBoundsAreAllReported) {
  const double inf = std::numeric_limits<double>::infinity();
  try {
    validateBounds({{0.0, 1.0}, {2.0, 1.0}, {0.0, inf}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems(), (Problems{"bounds[1]: lo must be <= hi, got [2, 1]",
                                      "bounds[2]: must be finite, got [0, inf]"}));
  }
}

TEST(GenomeTest, NoGenesIsAnError) {
  try {
    validateBounds({});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems(), Problems{"bounds: must hold at least one gene, got none"});
  }
}

TEST(GenomeTest, BestTiesGoToFirstWorstTiesToLast) {
  const std::vector<Individual> pop{
      {{0.0}, 3.0, true}, {{1.0}, 5.0, true}, {{2.0}, 1.0, true}, {{3.0}, 5.0, true}, {{4.0}, 1.0, true}};
  EXPECT_EQ(indexOfBest(pop), 1u);
  EXPECT_EQ(indexOfWorst(pop), 4u);
}

}  // namespace
}  // namespace leggen

#include "leggen/ga/optimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace leggen {
namespace {

// Fitness {2, 4, 4, 4, 5, 5, 7, 9}: mean 40/8 = 5, squared deviations 9+1+1+1+0+0+4+16 = 32,
// sample variance 32/7, so the sample standard deviation is sqrt(32/7) = 2.138...
TEST(GenerationStatsTest, HandComputedRecord) {
  std::vector<Individual> pop;
  for (double f : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0}) pop.push_back({{0.0}, f, true});
  const GenerationStats s = computeGenerationStats(pop, 3, 120, 8.0);
  EXPECT_EQ(s.generation, 3);
  EXPECT_EQ(s.evaluations, 120u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
  EXPECT_DOUBLE_EQ(s.stddev, std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(s.best, 9.0);  // max(8, 9)
}

TEST(GenerationStatsTest, BestSoFarCarriesOver) {
  const std::vector<Individual> pop{{{0.0}, -1.0, true}};
  const GenerationStats s = computeGenerationStats(pop, 0, 1, 4.0);
  EXPECT_EQ(s.best, 4.0);
  EXPECT_EQ(s.max, -1.0);
  EXPECT_EQ(s.stddev, 0.0);  // one individual
  const GenerationStats t = computeGenerationStats(pop, 0, 1, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.best, -1.0);
}

}  // namespace
}  // namespace leggen

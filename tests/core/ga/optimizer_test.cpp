// GCC 12 reports a false -Warray-bounds inside nlohmann/json's parser when JSON_DIAGNOSTICS is on
// (json::parse below); the library code is fine.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif

#include "leggen/ga/optimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "leggen/ga/optimizer_settings.h"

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

// setScore on a single-objective optimizer: the fitness drives it, the objectives and violation
// are kept with the individual and in its state (exactly), and setFitness leaves both out.
TEST(OptimizerScoreTest, ObjectivesAreKeptAndSavedExactly) {
  OptimizerSettings s;
  s.ga.population = 3;
  const auto ga = makeOptimizer(s, {{0.0, 1.0}}, 4);
  EXPECT_EQ(ga->objectiveCount(), 0u);
  ga->setScore(0, {2.0, {0.1 + 0.2, 1.0 / 3.0}, 1e-310});
  ga->setFitness(1, 5.0);
  ga->setScore(2, {-1.0, {}, -0.0});
  EXPECT_EQ(ga->population()[0].objectives, (std::vector<double>{0.1 + 0.2, 1.0 / 3.0}));
  EXPECT_EQ(ga->population()[0].violation, 1e-310);
  EXPECT_TRUE(ga->population()[1].objectives.empty());
  EXPECT_FALSE(std::signbit(ga->population()[2].violation));  // -0 stored as 0
  EXPECT_EQ(ga->bestSoFar()->fitness, 5.0);
  const nlohmann::json state = ga->saveState();
  EXPECT_FALSE(state["population"][1].contains("objectives"));
  EXPECT_FALSE(state["population"][1].contains("violation"));
  EXPECT_FALSE(state["population"][2].contains("violation"));
  const auto copy = makeOptimizer(s, {{0.0, 1.0}}, 5);
  copy->loadState(nlohmann::json::parse(state.dump()));
  EXPECT_EQ(copy->population(), ga->population());
}

}  // namespace
}  // namespace leggen

#include "leggen/ga/optimizer_settings.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "leggen/common/error.h"
#include "leggen/ga/cma_es.h"
#include "leggen/ga/simple_ga.h"

namespace leggen {
namespace {

using Problems = std::vector<std::string>;

Problems problemsOf(const OptimizerSettings& settings) {
  try {
    validateSettings(settings);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

// The defaults are the paper's parameters.
TEST(OptimizerSettingsTest, DefaultsAreThePapers) {
  const OptimizerSettings s;
  EXPECT_EQ(s.kind, OptimizerKind::Ga);
  EXPECT_EQ(s.ga.population, 50);
  EXPECT_EQ(s.ga.generations, 100);
  EXPECT_EQ(s.ga.crossover, 0.6);
  EXPECT_EQ(s.ga.mutation, 0.05);
  EXPECT_EQ(s.ga.scaling, ScalingMode::Shift);
  EXPECT_TRUE(s.ga.elitism);
  EXPECT_EQ(s.cmaes.sigma0, 0.3);
  EXPECT_EQ(s.cmaes.population, 0);
  EXPECT_TRUE(problemsOf(s).empty());
  EXPECT_EQ(evaluationBudget(s), 50 * 101);
}

TEST(OptimizerSettingsTest, MessagesNameFieldAndValue) {
  OptimizerSettings s;
  s.ga.mutation = 1.5;
  EXPECT_EQ(problemsOf(s), Problems{"ga.mutation: must be within [0, 1], got 1.5"});
}

TEST(OptimizerSettingsTest, EveryProblemIsReported) {
  OptimizerSettings s;
  s.ga.population = 0;
  s.ga.generations = -1;
  s.ga.crossover = -0.1;
  s.cmaes.population = 1;
  s.cmaes.sigma0 = 0.7;
  s.maxEvaluations = -5;
  EXPECT_EQ(
      problemsOf(s),
      (Problems{"ga.population: must be >= 1, got 0", "ga.generations: must be >= 0, got -1",
                "ga.crossover: must be within [0, 1], got -0.1",
                "cmaes.population: must be 0 (default) or >= 2, got 1",
                "cmaes.sigma0: must be within (0, 0.5], got 0.7", "maxEvaluations: must be >= 0, got -5"}));
}

TEST(OptimizerSettingsTest, NanIsRejected) {
  OptimizerSettings s;
  s.ga.crossover = std::nan("");
  EXPECT_EQ(problemsOf(s), Problems{"ga.crossover: must be within [0, 1], got nan"});
}

TEST(OptimizerSettingsTest, FactoryBuildsTheKindAsked) {
  const std::vector<GeneBounds> bounds(3, GeneBounds{-1.0, 1.0});
  OptimizerSettings s;
  auto ga = makeOptimizer(s, bounds, 1);
  EXPECT_EQ(ga->kindName(), "ga");
  EXPECT_NE(dynamic_cast<SimpleGa*>(ga.get()), nullptr);
  EXPECT_EQ(ga->population().size(), 50u);
  s.kind = OptimizerKind::CmaEs;
  auto cma = makeOptimizer(s, bounds, 1);
  EXPECT_EQ(cma->kindName(), "cmaes");
  EXPECT_EQ(cma->population().size(), 7u);  // 4 + floor(3 ln 3) = 4 + 3
}

TEST(OptimizerSettingsTest, FactoryValidatesFirst) {
  OptimizerSettings s;
  s.ga.mutation = 2.0;
  EXPECT_THROW(makeOptimizer(s, {{0.0, 1.0}}, 1), InputError);
  EXPECT_THROW(makeOptimizer(OptimizerSettings{}, {{1.0, 0.0}}, 1), InputError);
}

// Individuals per generation: the GA's population; CMA-ES's lambda as set, or its default
// 4 + floor(3 ln n): by hand 4 + floor(3 × 2.890) = 12 for 18 genes (a quadruped's Angles genome),
// 4 + floor(3 × 3.258) = 13 for 26 (a hexapod's), 4 + floor(3 × 2.303) = 10 for 10.
TEST(OptimizerSettingsTest, PopulationSizeOfEachOptimizer) {
  OptimizerSettings s;
  EXPECT_EQ(populationSize(s, 18), 50);
  s.kind = OptimizerKind::CmaEs;
  EXPECT_EQ(populationSize(s, 18), 12);
  EXPECT_EQ(populationSize(s, 26), 13);
  EXPECT_EQ(populationSize(s, 10), 10);
  s.cmaes.population = 16;
  EXPECT_EQ(populationSize(s, 18), 16);
}

TEST(OptimizerSettingsTest, KindNamesRoundTrip) {
  for (OptimizerKind kind : {OptimizerKind::Ga, OptimizerKind::CmaEs}) {
    EXPECT_EQ(parseOptimizerKind(optimizerKindName(kind)), kind);
  }
  EXPECT_FALSE(parseOptimizerKind("pso").has_value());
}

}  // namespace
}  // namespace leggen

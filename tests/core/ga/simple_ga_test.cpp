// GCC 12 reports a false -Warray-bounds inside nlohmann/json's parser when JSON_DIAGNOSTICS is on
// (json::parse below); the library code is fine.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif

#include "leggen/ga/simple_ga.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/ga/ga_test_support.h"
#include "leggen/common/error.h"

namespace leggen {
namespace {

using testing::distance;
using testing::negatedSphere;
using testing::runToEnd;
using testing::scorePending;

OptimizerSettings gaSettings() { return OptimizerSettings{}; }

SimpleGa makeGa(const OptimizerSettings& settings, std::size_t genes, std::uint64_t seed,
                GeneBounds range = {-5.0, 5.0}) {
  return SimpleGa(std::vector<GeneBounds>(genes, range), settings, seed);
}

// Finds the parent with exactly these genes, if any.
const Individual* findParent(const std::vector<Individual>& parents, const Genes& genes) {
  for (const Individual& p : parents) {
    if (p.genes == genes) return &p;
  }
  return nullptr;
}

TEST(SimpleGaTest, InitialPopulationIsUniformWithinBounds) {
  const std::vector<GeneBounds> bounds{{0.0, 1.0}, {-3.0, 7.0}, {2.0, 2.0}};
  SimpleGa ga(bounds, gaSettings(), 1);
  ASSERT_EQ(ga.population().size(), 50u);
  EXPECT_EQ(ga.pendingEvaluations().size(), 50u);
  EXPECT_EQ(ga.generation(), 0);
  double sumGene1 = 0.0;
  for (const Individual& ind : ga.population()) {
    ASSERT_EQ(ind.genes.size(), 3u);
    EXPECT_FALSE(ind.evaluated);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_GE(ind.genes[i], bounds[i].lo);
      EXPECT_LE(ind.genes[i], bounds[i].hi);
    }
    sumGene1 += ind.genes[1];
  }
  // Mean of 50 uniforms on [-3, 7]: 2 +- 10 / sqrt(12 * 50) = 0.41; 5 sd = 2.04.
  EXPECT_NEAR(sumGene1 / 50.0, 2.0, 2.04);
}

// With p_c = 0 and p_m = 0 every child is a copy: nothing is pending, no evaluation is spent, and
// the generation closes at once.
TEST(SimpleGaTest, CopiesAreNotEvaluatedAgain) {
  OptimizerSettings s = gaSettings();
  s.ga.crossover = 0.0;
  s.ga.mutation = 0.0;
  SimpleGa ga = makeGa(s, 4, 2);
  scorePending(ga, negatedSphere({0, 0, 0, 0}));
  const std::vector<Individual> parents = ga.population();
  ga.advance();
  EXPECT_TRUE(ga.pendingEvaluations().empty());
  EXPECT_TRUE(ga.generationComplete());
  EXPECT_EQ(ga.evaluationsUsed(), 50u);
  for (const Individual& child : ga.population()) {
    const Individual* parent = findParent(parents, child.genes);
    ASSERT_NE(parent, nullptr);
    EXPECT_EQ(child.fitness, parent->fitness);
  }
}

// At the defaults (p_c 0.6, p_m 0.05, 5 genes: coin-flip mutation) a child that equals a parent
// inherits its score; every pending child differs from every parent; the evaluation count grows
// by exactly the number of pending children.
TEST(SimpleGaTest, OnlyChangedChildrenArePending) {
  SimpleGa ga = makeGa(gaSettings(), 5, 3);
  const auto f = negatedSphere({1, 2, 3, 4, 0});
  for (int g = 0; g < 5; ++g) {
    scorePending(ga, f);
    const std::vector<Individual> parents = ga.population();
    const std::size_t before = ga.evaluationsUsed();
    ga.advance();
    const std::vector<std::size_t> pending = ga.pendingEvaluations();
    int inherited = 0;
    for (std::size_t i = 0; i < ga.population().size(); ++i) {
      const Individual& child = ga.population()[i];
      const Individual* parent = findParent(parents, child.genes);
      if (child.evaluated) {
        ASSERT_NE(parent, nullptr);
        EXPECT_EQ(child.fitness, parent->fitness);
        ++inherited;
      } else {
        EXPECT_EQ(parent, nullptr);
      }
    }
    EXPECT_GT(inherited, 0);  // with p_c 0.6 and p_m L = 0.25, copies are common
    scorePending(ga, f);
    EXPECT_EQ(ga.evaluationsUsed() - before, pending.size());
  }
}

// Crossover happens with probability p_c per pair. With equal scores selection is uniform, and
// with p_m = 0 a pair is pending exactly when it was recombined (barring mom == dad, probability
// 1/N, and all 30 coin flips agreeing, 2^-29). 4000 individuals = 2000 pairs: the recombined count
// is Binomial(2000, 0.6 (1 - 1/4000)), mean 1199.7, sd 21.9; 5 sd = 110.
TEST(SimpleGaTest, CrossoverAppliedAtRatePc) {
  OptimizerSettings s = gaSettings();
  s.ga.population = 4000;
  s.ga.mutation = 0.0;
  SimpleGa ga = makeGa(s, 30, 4);
  scorePending(ga, [](const Genes&) { return 1.0; });
  ga.advance();
  int recombined = 0;
  for (std::size_t i = 0; i < 4000; i += 2) {
    const bool a = ga.population()[i].evaluated;
    const bool b = ga.population()[i + 1].evaluated;
    EXPECT_EQ(a, b) << "both children of a pair are recombined or neither";
    if (!a) ++recombined;
  }
  EXPECT_NEAR(recombined, 1199.7, 110);
}

// An odd population breeds (N - 1) / 2 pairs and one last child.
TEST(SimpleGaTest, OddPopulationKeepsItsSize) {
  OptimizerSettings s = gaSettings();
  s.ga.population = 7;
  SimpleGa ga = makeGa(s, 3, 5);
  const auto f = negatedSphere({0, 0, 0});
  for (int g = 0; g < 20; ++g) {
    scorePending(ga, f);
    ga.advance();
    ASSERT_EQ(ga.population().size(), 7u);
  }
}

// Elitism: the best fitness of each generation never decreases.
TEST(SimpleGaTest, BestNeverDecreases) {
  SimpleGa ga = makeGa(gaSettings(), 8, 6);
  const std::vector<GenerationStats> log = runToEnd(ga, negatedSphere({1, -1, 2, -2, 3, -3, 0, 4}));
  ASSERT_EQ(log.size(), 101u);
  for (std::size_t g = 1; g < log.size(); ++g) {
    EXPECT_GE(log[g].max, log[g - 1].max) << "generation " << g;
    EXPECT_EQ(log[g].best, log[g].max);
  }
}

// If every child scores worse than the previous best, the previous best replaces the worst child
// (the last one among the equally bad). p_c = p_m = 1 makes every child differ from its parents.
TEST(SimpleGaTest, ElitismReplacesTheWorstChild) {
  OptimizerSettings s = gaSettings();
  s.ga.population = 10;
  s.ga.crossover = 1.0;
  s.ga.mutation = 1.0;
  SimpleGa ga = makeGa(s, 3, 7);
  for (std::size_t i : ga.pendingEvaluations()) ga.setFitness(i, static_cast<double>(i));
  const Individual best = ga.population()[9];  // fitness 9
  ga.advance();
  ASSERT_EQ(ga.pendingEvaluations().size(), 10u);
  for (std::size_t i : ga.pendingEvaluations()) ga.setFitness(i, -100.0);
  const std::vector<Individual>& pop = ga.population();
  EXPECT_EQ(pop[9], best);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(pop[i].fitness, -100.0) << i;
  EXPECT_EQ(ga.bestSoFar(), best);
  EXPECT_EQ(ga.stats().max, 9.0);
}

// Maximise -sum (x_i - c_i)^2 over [-5, 5]^5 with the paper's settings. Measured over seeds 1..20
// the best genome ends 0.03..0.34 from c (median 0.15); the unit-variance mutation steps make
// finer convergence slow. 0.5 leaves room for the fixed seeds used here.
TEST(SimpleGaTest, FindsAKnownOptimum) {
  const std::vector<double> c{1.0, -2.0, 3.5, 0.0, -4.2};
  for (std::uint64_t seed : {1, 2, 3}) {
    SimpleGa ga = makeGa(gaSettings(), 5, seed);
    const std::vector<GenerationStats> log = runToEnd(ga, negatedSphere(c));
    EXPECT_EQ(log.back().generation, 100);
    EXPECT_LE(log.back().evaluations, 50u * 101u);
    EXPECT_LT(distance(ga.bestSoFar()->genes, c), 0.5) << "seed " << seed;
  }
}

// All scores negative: GAlib's faithful scaling zeroes them, so selection is random and only
// elitism and mutation make progress; the shift remedy keeps selection pressure. Over seeds 1..20
// the median distance to the optimum was 0.47 (faithful) against 0.15 (shift); compare the medians
// of five fixed seeds.
TEST(SimpleGaTest, ShiftScalingBeatsFaithfulOnNegativeScores) {
  const std::vector<double> c{1.0, -2.0, 3.5, 0.0, -4.2};
  const auto medianDistance = [&](ScalingMode mode) {
    std::vector<double> d;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      OptimizerSettings s = gaSettings();
      s.ga.scaling = mode;
      SimpleGa ga = makeGa(s, 5, seed);
      EXPECT_EQ(ga.scalingMode(), mode);
      runToEnd(ga, negatedSphere(c));
      d.push_back(distance(ga.bestSoFar()->genes, c));
    }
    std::sort(d.begin(), d.end());
    return d[2];
  };
  EXPECT_LT(medianDistance(ScalingMode::Shift), medianDistance(ScalingMode::Faithful));
}

TEST(SimpleGaTest, DoneAfterTheLastGeneration) {
  OptimizerSettings s = gaSettings();
  s.ga.generations = 3;
  SimpleGa ga = makeGa(s, 2, 8);
  const auto f = negatedSphere({0, 0});
  EXPECT_FALSE(ga.done());  // scores pending
  for (int g = 0; g < 3; ++g) {
    scorePending(ga, f);
    EXPECT_FALSE(ga.done());
    ga.advance();
  }
  scorePending(ga, f);
  EXPECT_EQ(ga.generation(), 3);
  EXPECT_TRUE(ga.done());
}

// An explicit budget of 120 evaluations with 50 per generation: generation 0 uses 50; the run is
// done as soon as another 50 might not fit, i.e. once more than 70 are used.
TEST(SimpleGaTest, DoneWhenTheBudgetCannotHoldAGeneration) {
  OptimizerSettings s = gaSettings();
  s.maxEvaluations = 120;
  SimpleGa ga = makeGa(s, 26, 9);
  const std::vector<GenerationStats> log = runToEnd(ga, negatedSphere(std::vector<double>(26, 0.0)));
  EXPECT_LE(log.back().evaluations, 120u);
  EXPECT_GT(log.back().evaluations + 50, 120u);
}

// The order in which scores arrive does not change the run.
TEST(SimpleGaTest, ScoreOrderDoesNotMatter) {
  const auto f = negatedSphere({0.5, -0.5, 1.5});
  SimpleGa a = makeGa(gaSettings(), 3, 10);
  SimpleGa b = makeGa(gaSettings(), 3, 10);
  for (int g = 0; g < 30; ++g) {
    scorePending(a, f);  // last index first
    for (std::size_t i : b.pendingEvaluations()) b.setFitness(i, f(b.population()[i].genes));
    ASSERT_EQ(a.population(), b.population()) << "generation " << g;
    ASSERT_EQ(a.stats(), b.stats());
    a.advance();
    b.advance();
  }
}

// Save in the middle of a generation (half its scores in), serialise to text, load into an
// optimizer built with another seed, and continue: the run equals the uninterrupted one, bit for
// bit, down to every genome and score.
TEST(SimpleGaTest, ResumedRunEqualsUninterruptedRun) {
  const auto f = negatedSphere({1.0, 2.0, -3.0, 0.25, 4.0, -1.5});
  SimpleGa reference = makeGa(gaSettings(), 6, 11);
  for (int g = 0; g < 12; ++g) {
    scorePending(reference, f);
    reference.advance();
  }
  const std::vector<std::size_t> pending = reference.pendingEvaluations();
  ASSERT_GE(pending.size(), 2u);
  for (std::size_t k = 0; k < pending.size() / 2; ++k) {
    reference.setFitness(pending[k], f(reference.population()[pending[k]].genes));
  }
  const std::string saved = reference.saveState().dump();

  SimpleGa resumed = makeGa(gaSettings(), 6, 999);
  resumed.loadState(nlohmann::json::parse(saved));
  EXPECT_EQ(resumed.saveState().dump(), saved);
  for (int g = 0; g < 30; ++g) {
    scorePending(reference, f);
    scorePending(resumed, f);
    ASSERT_EQ(resumed.population(), reference.population()) << "generation " << g;
    ASSERT_EQ(resumed.stats(), reference.stats());
    ASSERT_EQ(resumed.bestSoFar(), reference.bestSoFar());
    reference.advance();
    resumed.advance();
  }
}

std::string loadError(Optimizer& opt, const nlohmann::json& state) {
  try {
    opt.loadState(state);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SimpleGaTest, LoadStateRejectsOtherRuns) {
  SimpleGa ga = makeGa(gaSettings(), 3, 12);
  const nlohmann::json state = ga.saveState();

  nlohmann::json otherKind = state;
  otherKind["kind"] = "cmaes";
  EXPECT_EQ(loadError(ga, otherKind), "optimizer state: /kind: must be \"ga\", got \"cmaes\"");

  OptimizerSettings s = gaSettings();
  s.ga.mutation = 0.1;
  SimpleGa other = makeGa(s, 3, 12);
  EXPECT_EQ(loadError(other, state), "optimizer state: /ga/mutation: differs from this run's setting 0.1");

  SimpleGa wider = makeGa(gaSettings(), 3, 12, {-6.0, 6.0});
  EXPECT_EQ(loadError(wider, state), "optimizer state: /bounds/0: differs from this run's range");

  nlohmann::json outside = state;
  outside["population"][4]["genes"][1] = 7.0;
  EXPECT_EQ(loadError(ga, outside), "optimizer state: /population/4/genes/1: is outside this run's bounds");

  nlohmann::json missing = state;
  missing.erase("rng");
  EXPECT_EQ(loadError(ga, missing), "optimizer state: /rng: is missing");

  // A failed load changes nothing.
  EXPECT_EQ(ga.saveState(), state);
}

}  // namespace
}  // namespace leggen

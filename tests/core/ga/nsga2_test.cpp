// GCC 12 reports a false -Warray-bounds inside nlohmann/json's parser when JSON_DIAGNOSTICS is on
// (json::parse below); the library code is fine.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif

#include "leggen/ga/nsga2.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/ga/nsga2_test_support.h"
#include "leggen/common/error.h"
#include "leggen/ga/pareto.h"
#include "leggen/ga/simple_ga.h"
#include "test_support.h"

namespace leggen {
namespace {

using testing::MultiObjective;
using testing::objectivesOf;
using testing::scorePendingObjectives;
using testing::zdt;

OptimizerSettings nsgaSettings(int population = 20, int generations = 10) {
  OptimizerSettings s;
  s.kind = OptimizerKind::Nsga2;
  s.nsga2.population = population;
  s.nsga2.generations = generations;
  return s;
}

Nsga2 makeNsga(const OptimizerSettings& s, std::size_t genes, std::uint64_t seed) {
  return Nsga2(std::vector<GeneBounds>(genes, GeneBounds{0.0, 1.0}), s, seed);
}

TEST(Nsga2SettingsTest, DefaultsBudgetAndFactory) {
  OptimizerSettings s;
  s.kind = OptimizerKind::Nsga2;
  EXPECT_EQ(s.nsga2.population, 52);
  EXPECT_EQ(s.nsga2.generations, 100);
  EXPECT_EQ(s.nsga2.crossover, 0.9);
  EXPECT_EQ(s.nsga2.etaC, 15.0);
  EXPECT_EQ(s.nsga2.mutation, 0.0);
  EXPECT_EQ(s.nsga2.etaM, 20.0);
  EXPECT_EQ(s.nsga2.objectives, 2);
  EXPECT_EQ(evaluationBudget(s), 52 * 101);  // its own nominal budget, not the GA's 50 × 101
  EXPECT_EQ(populationSize(s, 18), 52);
  s.maxEvaluations = 1000;
  EXPECT_EQ(evaluationBudget(s), 1000);
  EXPECT_EQ(parseOptimizerKind("nsga2"), OptimizerKind::Nsga2);
  EXPECT_EQ(optimizerKindName(OptimizerKind::Nsga2), "nsga2");

  const auto opt = makeOptimizer(s, std::vector<GeneBounds>(4, GeneBounds{-1.0, 2.0}), 3);
  EXPECT_EQ(opt->kindName(), "nsga2");
  EXPECT_EQ(opt->objectiveCount(), 2u);
  EXPECT_EQ(opt->pendingEvaluations().size(), 52u);
  for (const Individual& ind : opt->population()) {
    for (double g : ind.genes) EXPECT_TRUE(g >= -1.0 && g < 2.0);
  }
  EXPECT_DOUBLE_EQ(dynamic_cast<const Nsga2&>(*opt).mutationProbability(), 0.25);  // 1 / 4 genes
}

TEST(Nsga2SettingsTest, BadSettingsAreNamed) {
  OptimizerSettings s = nsgaSettings();
  s.nsga2.population = 50;
  s.nsga2.etaC = -1.0;
  s.nsga2.mutation = 1.5;
  s.nsga2.objectives = 4;
  s.nsga2.generations = -1;
  const std::string message = testing::inputErrorOf([&] { validateSettings(s); });
  EXPECT_NE(message.find("nsga2.population: must be a multiple of 4 and >= 8, got 50"), std::string::npos)
      << message;
  EXPECT_NE(message.find("nsga2.eta_c: must be within [0, 100], got -1"), std::string::npos) << message;
  EXPECT_NE(message.find("nsga2.mutation: must be within [0, 1], got 1.5"), std::string::npos) << message;
  EXPECT_NE(message.find("nsga2.objectives: must be within [2, 3], got 4"), std::string::npos) << message;
  EXPECT_NE(message.find("nsga2.generations: must be >= 0, got -1"), std::string::npos) << message;
  s = nsgaSettings(4);
  EXPECT_NE(testing::inputErrorOf([&] { validateSettings(s); }).find("got 4"), std::string::npos);
}

TEST(Nsga2DeathTest, AScoreWithoutObjectivesIsRefused) {
  Nsga2 opt = makeNsga(nsgaSettings(), 3, 1);
  EXPECT_DEATH(opt.setFitness(0, 1.0), "objectives");
  EXPECT_DEATH(opt.setScore(0, {1.0, {1.0, 2.0, 3.0}, 0.0}), "objectives");
  EXPECT_DEATH(opt.setScore(0, {1.0, {1.0, NAN}, 0.0}), "finite");
  EXPECT_DEATH(opt.setScore(0, {1.0, {1.0, 2.0}, -1.0}), "violation");
}

// The ask/tell cycle: generation 0 becomes the parents; each later population() is N children;
// the survivors are the best N of parents and children by fronts.
TEST(Nsga2Test, GenerationsFollowTheAskTellCycle) {
  const MultiObjective f = zdt(1);
  Nsga2 opt = makeNsga(nsgaSettings(20, 10), 6, 5);
  EXPECT_TRUE(opt.parents().empty());
  scorePendingObjectives(opt, f);
  EXPECT_EQ(opt.parents(), opt.population());  // generation 0 survives whole, in its order
  ASSERT_EQ(opt.parentRanks().size(), 20u);
  for (int g = 1; g <= 5; ++g) {
    const std::vector<Individual> before = opt.parents();
    opt.advance();
    EXPECT_EQ(opt.generation(), g);
    ASSERT_EQ(opt.population().size(), 20u);
    for (const Individual& child : opt.population()) {
      for (double gene : child.genes) EXPECT_TRUE(gene >= 0.0 && gene <= 1.0);
    }
    scorePendingObjectives(opt, f);
    // Ranks in the pool of 2N, computed here: every member of a better front than the worst
    // surviving one survived, and nothing of a worse front did.
    std::vector<Individual> pool = before;
    pool.insert(pool.end(), opt.population().begin(), opt.population().end());
    const auto fronts = nonDominatedFronts(objectivesOf(pool));
    std::vector<std::size_t> rank(pool.size());
    for (std::size_t r = 0; r < fronts.size(); ++r) {
      for (std::size_t i : fronts[r]) rank[i] = r;
    }
    const auto survived = [&](std::size_t i) {
      return std::count(opt.parents().begin(), opt.parents().end(), pool[i]) > 0;
    };
    std::size_t worstKept = 0;
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (survived(i)) worstKept = std::max(worstKept, rank[i]);
    }
    for (std::size_t i = 0; i < pool.size(); ++i) {
      if (rank[i] < worstKept) {
        EXPECT_TRUE(survived(i)) << "generation " << g << " member " << i;
      }
      if (rank[i] > worstKept) {
        EXPECT_FALSE(survived(i)) << "generation " << g << " member " << i;
      }
    }
    EXPECT_EQ(opt.parents().size(), 20u);
    // stats() and bestSoFar() describe the evaluated children and everything evaluated.
    EXPECT_EQ(opt.stats().generation, g);
    EXPECT_GE(opt.bestSoFar()->fitness, opt.stats().max);
  }
}

// Children equal to a parent keep its score: with no crossover and (practically) no mutation,
// every child is a copy, so a generation needs no evaluation at all.
TEST(Nsga2Test, CopiesOfParentsAreNotEvaluatedAgain) {
  OptimizerSettings s = nsgaSettings(12, 3);
  s.nsga2.crossover = 0.0;
  s.nsga2.mutation = 1e-300;
  Nsga2 opt = makeNsga(s, 4, 2);
  scorePendingObjectives(opt, zdt(1));
  EXPECT_EQ(opt.evaluationsUsed(), 12u);
  const std::vector<Individual> parents = opt.parents();
  opt.advance();
  EXPECT_TRUE(opt.generationComplete());
  EXPECT_EQ(opt.evaluationsUsed(), 12u);
  for (const Individual& child : opt.population()) {
    EXPECT_TRUE(std::count(parents.begin(), parents.end(), child) > 0);  // genes and scores
  }
}

// minimise (x, y) on [0, 1]^2 subject to x + y >= 1 (violation 1 - x - y when broken): the
// feasible front is the segment x + y = 1. Half of the random start is infeasible, and every
// infeasible point would dominate the front if constraints were ignored.
TEST(Nsga2Test, ConstrainedProblemEndsOnTheFeasibleFront) {
  const MultiObjective f = [](const Genes& x) {
    const double violation = std::max(0.0, 1.0 - x[0] - x[1]);
    return Optimizer::Score{-(x[0] + x[1]), {x[0], x[1]}, violation};
  };
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Nsga2 opt = makeNsga(nsgaSettings(40, 60), 2, seed);
    testing::runToEnd(opt, f);
    double lowest = 1.0;
    double highest = 0.0;
    std::vector<double> sums;
    for (const Individual& p : opt.parents()) {
      EXPECT_EQ(p.violation, 0.0) << seed;
      sums.push_back(p.genes[0] + p.genes[1]);
      lowest = std::min(lowest, p.genes[0]);
      highest = std::max(highest, p.genes[0]);
    }
    // Near the segment: measured 1.005 (median) and 1.025-1.042 (max) for these seeds.
    std::sort(sums.begin(), sums.end());
    EXPECT_LT(sums[sums.size() / 2], 1.01) << seed;
    EXPECT_LT(sums.back(), 1.06) << seed;
    EXPECT_EQ(paretoFront(opt.parents()).size(), opt.parents().size()) << seed;
    EXPECT_LT(lowest, 0.02) << seed;  // the front is covered end to end
    EXPECT_GT(highest, 0.98) << seed;
  }
}

// The true fronts' hypervolumes under (1.1, 1.1), in closed form: the front f2 = h(f1) for f1 in
// [0, 1] and the strip beyond f1 = 1 (where h = 0): int_0^1 (1.1 - h) + 0.1 × 1.1.
// ZDT1: 0.1 + 2/3 + 0.11; ZDT2: 0.1 + 1/3 + 0.11. Second method: a fine sample of the front.
TEST(Nsga2Test, TrueFrontHypervolumes) {
  const ObjectiveVector ref{1.1, 1.1};
  std::vector<ObjectiveVector> front1;
  std::vector<ObjectiveVector> front2;
  constexpr int kSteps = 100000;
  for (int i = 0; i <= kSteps; ++i) {
    const double x = static_cast<double>(i) / kSteps;
    front1.push_back({x, 1.0 - std::sqrt(x)});
    front2.push_back({x, 1.0 - x * x});
  }
  // The staircase under a sample misses at most one step's width along the front.
  EXPECT_NEAR(hypervolume(front1, ref), 0.1 + 2.0 / 3.0 + 0.11, 2e-5);
  EXPECT_NEAR(hypervolume(front2, ref), 0.1 + 1.0 / 3.0 + 0.11, 2e-5);
}

// Without pagmo: our NSGA-II gets within 4 % of ZDT1's true front's volume in 250 generations
// (nsga2_pagmo_test compares it with pagmo's).
TEST(Nsga2Test, ConvergesOnZdt1) {
  Nsga2 opt = makeNsga(nsgaSettings(52, 250), 30, 1);
  testing::runToEnd(opt, zdt(1));
  EXPECT_EQ(opt.generation(), 250);
  EXPECT_EQ(opt.stats().evaluations, opt.evaluationsUsed());
  EXPECT_LE(opt.evaluationsUsed(), 52u * 251u);
  const double hv = hypervolume(objectivesOf(opt.parents()), {1.1, 1.1});
  EXPECT_GT(hv, 0.96 * (0.1 + 2.0 / 3.0 + 0.11)) << hv;
}

// The run is a function of the seed and the scores: twice the same, whatever the arrival order.
TEST(Nsga2Test, SameSeedSameRunWhateverTheArrivalOrder) {
  const MultiObjective f = zdt(2);
  Nsga2 a = makeNsga(nsgaSettings(16, 8), 5, 9);
  Nsga2 b = makeNsga(nsgaSettings(16, 8), 5, 9);
  for (;;) {
    scorePendingObjectives(a, f);  // last index first
    for (std::size_t i : b.pendingEvaluations()) b.setScore(i, f(b.population()[i].genes));
    ASSERT_EQ(a.saveState(), b.saveState());
    if (a.done()) break;
    a.advance();
    b.advance();
  }
  EXPECT_EQ(a.parents(), b.parents());
  Nsga2 c = makeNsga(nsgaSettings(16, 8), 5, 10);
  EXPECT_NE(c.population(), makeNsga(nsgaSettings(16, 8), 5, 9).population());
}

// Saved with scores pending (half of a generation in) and saved complete (before advance()):
// loaded into a fresh optimizer (through JSON text, as a checkpoint is), each continues
// bit for bit as the run that was not interrupted.
TEST(Nsga2Test, ResumesBitForBit) {
  const MultiObjective f = zdt(3);
  const OptimizerSettings s = nsgaSettings(20, 12);
  Nsga2 whole = makeNsga(s, 8, 4);
  testing::runToEnd(whole, f);
  const std::string expected = whole.saveState().dump();

  for (bool midGeneration : {true, false}) {
    Nsga2 first = makeNsga(s, 8, 4);
    for (int g = 0; g < 5; ++g) {
      scorePendingObjectives(first, f);
      first.advance();
    }
    if (midGeneration) {
      const std::vector<std::size_t> pending = first.pendingEvaluations();
      for (std::size_t k = 0; k < pending.size() / 2; ++k) {
        first.setScore(pending[k], f(first.population()[pending[k]].genes));
      }
    } else {
      scorePendingObjectives(first, f);
    }
    const std::string saved = first.saveState().dump();
    Nsga2 resumed = makeNsga(s, 8, 99);  // another seed: the state replaces the generator's
    resumed.loadState(nlohmann::json::parse(saved));
    EXPECT_EQ(resumed.saveState().dump(), saved);
    EXPECT_EQ(resumed.parentRanks(), first.parentRanks());
    EXPECT_EQ(resumed.parentCrowding(), first.parentCrowding());
    testing::runToEnd(resumed, f);
    EXPECT_EQ(resumed.saveState().dump(), expected) << (midGeneration ? "mid-generation" : "complete");
  }
}

// Objectives and violations survive the state's text exactly; single-objective states carry
// neither key (so they are written as before).
TEST(Nsga2Test, StateKeepsScoresExactly) {
  Nsga2 opt = makeNsga(nsgaSettings(8, 2), 2, 1);
  const std::vector<std::size_t> pending = opt.pendingEvaluations();
  for (std::size_t i : pending) {
    const double x = static_cast<double>(i);
    opt.setScore(i,
                 {0.1 + 0.2 * x, {1.0 / (3.0 + x), std::exp(-x) * 1e-300}, i % 2 ? 0.0 : std::sqrt(2.0) + x});
  }
  const std::string text = opt.saveState().dump();
  Nsga2 copy = makeNsga(nsgaSettings(8, 2), 2, 2);
  copy.loadState(nlohmann::json::parse(text));
  EXPECT_EQ(copy.population(), opt.population());  // bit for bit, operator== on every double
  EXPECT_EQ(copy.parents(), opt.parents());
  EXPECT_EQ(copy.population()[0].violation, std::sqrt(2.0));

  OptimizerSettings gaSettings;
  gaSettings.ga.population = 4;
  SimpleGa ga(std::vector<GeneBounds>(2, GeneBounds{0.0, 1.0}), gaSettings, 1);
  for (std::size_t i : ga.pendingEvaluations()) ga.setFitness(i, 1.0);
  const std::string gaText = ga.saveState().dump();
  EXPECT_EQ(gaText.find("objectives"), std::string::npos);
  EXPECT_EQ(gaText.find("violation"), std::string::npos);
}

TEST(Nsga2Test, BadStatesAreRefused) {
  Nsga2 opt = makeNsga(nsgaSettings(8, 2), 2, 1);
  scorePendingObjectives(opt, zdt(1));
  const nlohmann::json good = opt.saveState();
  const auto refusal = [&](const std::function<void(nlohmann::json&)>& spoil) {
    nlohmann::json state = good;
    spoil(state);
    Nsga2 target = makeNsga(nsgaSettings(8, 2), 2, 1);
    return testing::inputErrorOf([&] { target.loadState(state); });
  };
  EXPECT_NE(refusal([](nlohmann::json& s) {
              s["population"][0]["objectives"] = {1.0, 2.0, 3.0};
            }).find("/population/0/objectives: must hold 2 values"),
            std::string::npos);
  EXPECT_NE(refusal([](nlohmann::json& s) { s["nsga2"]["parents"].erase(0); }).find("/nsga2/parents"),
            std::string::npos);
  EXPECT_NE(refusal([](nlohmann::json& s) { s["nsga2"]["etaC"] = 10.0; }).find("/nsga2/etaC: differs"),
            std::string::npos);
  EXPECT_NE(refusal([](nlohmann::json& s) {
              s["population"][1]["violation"] = -1.0;
            }).find("/population/1/violation: must be > 0"),
            std::string::npos);
  Nsga2 ga = makeNsga(nsgaSettings(8, 2), 2, 1);
  nlohmann::json other = good;
  other["kind"] = "ga";
  EXPECT_THROW(ga.loadState(other), InputError);
}

}  // namespace
}  // namespace leggen

// GCC 12 reports a false -Warray-bounds inside nlohmann/json's parser when JSON_DIAGNOSTICS is on
// (json::parse below); the library code is fine.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif

#include "leggen/ga/cma_es.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/ga/ga_test_support.h"
#include "leggen/common/error.h"

namespace leggen {
namespace {

using testing::negatedSphere;
using testing::Objective;
using testing::scorePending;

OptimizerSettings cmaSettings(int lambda = 0, double sigma0 = 0.3, std::int64_t budget = 100000) {
  OptimizerSettings s;
  s.kind = OptimizerKind::CmaEs;
  s.cmaes.population = lambda;
  s.cmaes.sigma0 = sigma0;
  s.maxEvaluations = budget;
  return s;
}

CmaEs makeCma(const OptimizerSettings& s, std::size_t n, std::uint64_t seed, GeneBounds range) {
  return CmaEs(std::vector<GeneBounds>(n, range), s, seed);
}

// Runs until -F < target (F maximised) or done(); returns the best -F found.
double minimise(CmaEs& cma, const Objective& f, double target) {
  for (;;) {
    scorePending(cma, f);
    if (-cma.bestSoFar()->fitness < target || cma.done()) return -cma.bestSoFar()->fitness;
    cma.advance();
  }
}

Objective negatedRosenbrock() {
  return [](const Genes& x) {
    double f = 0.0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
      f += 100.0 * std::pow(x[i] * x[i] - x[i + 1], 2) + std::pow(1.0 - x[i], 2);
    }
    return -f;
  };
}

Objective negatedRastrigin() {
  return [](const Genes& x) {
    double f = 10.0 * static_cast<double>(x.size());
    for (double v : x) f += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
    return -f;
  };
}

// Tutorial Table 1 for n = 10, worked out independently (Python, double precision):
// lambda = 4 + floor(3 ln 10) = 10, mu = 5, w = ln(5.5) - ln i normalised, mu_eff = 3.16730.
TEST(CmaEsTest, DefaultParametersForTenDimensions) {
  const CmaEsParameters p = cmaEsDefaultParameters(10);
  EXPECT_EQ(p.lambda, 10);
  EXPECT_EQ(p.mu, 5);
  const std::vector<double> w{0.456272646903, 0.270753097002, 0.162231117159, 0.0852335471, 0.025509591836};
  ASSERT_EQ(p.weights.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(p.weights[i], w[i], 1e-11) << i;
  constexpr double kTol = 1e-13;
  EXPECT_NEAR(p.muEff, 3.1672992814107017, kTol);
  EXPECT_NEAR(p.cSigma, 0.28442858794636744, kTol);
  EXPECT_NEAR(p.dSigma, 1.2844285879463675, kTol);
  EXPECT_NEAR(p.cC, 0.29499038303562225, kTol);
  EXPECT_NEAR(p.c1, 0.015283824524751714, kTol);
  EXPECT_NEAR(p.cMu, 0.02015428276120837, kTol);
  EXPECT_NEAR(p.chiN, 3.0847265651690123, kTol);
  EXPECT_EQ(cmaEsDefaultParameters(10, 40).lambda, 40);
  EXPECT_EQ(cmaEsDefaultParameters(10, 40).mu, 20);
}

TEST(CmaEsTest, StartsAtTheCentreWithSigmaAFractionOfTheRange) {
  CmaEs cma = makeCma(cmaSettings(), 4, 1, {-2.0, 6.0});
  EXPECT_EQ(cma.meanGenes(), Genes(4, 2.0));
  EXPECT_EQ(cma.sigma(), 0.3);             // 0.3 of the range = 2.4 gene units
  EXPECT_EQ(cma.population().size(), 8u);  // 4 + floor(3 ln 4) = 4 + floor(4.16)
  EXPECT_EQ(cma.pendingEvaluations().size(), 8u);
}

// The optimum of -sum (x_i - 2)^2 over [-1, 1]^6 is the corner x = 1, outside which the search
// distribution keeps being pushed. Every genome handed out stays within the bounds, the best ends
// at the corner, and the penalty keeps the mean from running away (normalised mean near 1).
TEST(CmaEsTest, GenomesStayWithinBoundsAndFindTheCorner) {
  CmaEs cma = makeCma(cmaSettings(0, 0.3, 3000), 6, 2, {-1.0, 1.0});
  const Objective f = negatedSphere(std::vector<double>(6, 2.0));
  for (;;) {
    for (const Individual& ind : cma.population()) {
      for (double g : ind.genes) {
        ASSERT_GE(g, -1.0);
        ASSERT_LE(g, 1.0);
      }
    }
    scorePending(cma, f);
    if (cma.done()) break;
    cma.advance();
  }
  for (double g : cma.bestSoFar()->genes) EXPECT_GT(g, 1.0 - 1e-6);
  EXPECT_LT(cma.mean().maxCoeff(), 1.5);
}

// One dimension (lambda = 4 + floor(3 ln 1) = 4) and a fixed gene (lo == hi) both work: the
// fixed gene is always handed out at its value, the free one converges to the optimum 0.3.
TEST(CmaEsTest, DegenerateDimensions) {
  CmaEs one = makeCma(cmaSettings(), 1, 8, {0.0, 1.0});
  EXPECT_EQ(one.population().size(), 4u);
  EXPECT_LT(minimise(one, negatedSphere({0.3}), 1e-12), 1e-12);

  const std::vector<GeneBounds> bounds{{0.0, 1.0}, {2.5, 2.5}};
  CmaEs fixed(bounds, cmaSettings(), 9);
  const Objective f = [](const Genes& x) { return -(x[0] - 0.3) * (x[0] - 0.3); };
  for (int g = 0; g < 60 && !fixed.done(); ++g) {
    for (const Individual& ind : fixed.population()) ASSERT_EQ(ind.genes[1], 2.5);
    scorePending(fixed, f);
    fixed.advance();
  }
  scorePending(fixed, f);
  EXPECT_NEAR(fixed.bestSoFar()->genes[0], 0.3, 1e-4);
}

// 10-D Rosenbrock from x0 = 0 in [-5, 5]^10 with sigma0 = 0.5 (0.05 of the range), default
// lambda = 10, until f < 1e-10. The brief cites roughly 6000-7000 evaluations for the standard
// algorithm (Hansen's tutorial; Hansen & Kern 2004); over seeds 1..30 this implementation took
// 5710..7100 (median 6320). Asserted: each of five fixed seeds succeeds within 4500..9000, and
// their median lies within 5500..7500.
TEST(CmaEsTest, RosenbrockTenDimensionsMatchesPublishedEvaluations) {
  std::vector<double> evaluations;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CmaEs cma = makeCma(cmaSettings(0, 0.05), 10, seed, {-5.0, 5.0});
    const double f = minimise(cma, negatedRosenbrock(), 1e-10);
    EXPECT_LT(f, 1e-10) << "seed " << seed;
    EXPECT_GE(cma.evaluationsUsed(), 4500u) << "seed " << seed;
    EXPECT_LE(cma.evaluationsUsed(), 9000u) << "seed " << seed;
    evaluations.push_back(static_cast<double>(cma.evaluationsUsed()));
  }
  std::sort(evaluations.begin(), evaluations.end());
  EXPECT_GE(evaluations[2], 5500.0);
  EXPECT_LE(evaluations[2], 7500.0);
}

// 10-D Rastrigin, set up as Hansen & Kern 2004 describe it (start region around [1, 5]^n: here
// the mean starts at 3, the centre of [-4, 10]; sigma0 = 2, i.e. 2/14 of the range). Their finding:
// the default population converges to a local optimum, and a large population is needed to
// locate the global one. Measured here over 20 seeds: lambda = 10 never (f 8..32), lambda = 200 in
// 8/20, lambda = 400 in 18/20 (median 32800 evaluations). Asserted for five fixed seeds: with
// lambda = 10 every run stops (converged) at a local optimum, f > 1; with lambda = 400 at least
// four reach f < 1e-8 within the 100000-evaluation budget.
TEST(CmaEsTest, RastriginNeedsALargePopulation) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CmaEs cma = makeCma(cmaSettings(0, 2.0 / 14.0), 10, seed, {-4.0, 10.0});
    EXPECT_GT(minimise(cma, negatedRastrigin(), 1e-8), 1.0) << "seed " << seed;
    EXPECT_TRUE(cma.converged()) << "seed " << seed;
  }
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CmaEs cma = makeCma(cmaSettings(400, 2.0 / 14.0), 10, seed, {-4.0, 10.0});
    if (minimise(cma, negatedRastrigin(), 1e-8) < 1e-8) ++found;
  }
  EXPECT_GE(found, 4);
}

// Budget 95 with lambda = 10: nine generations (90 evaluations) fit, a tenth would not.
TEST(CmaEsTest, NeverExceedsTheBudget) {
  CmaEs cma = makeCma(cmaSettings(10, 0.3, 95), 3, 3, {0.0, 1.0});
  const std::vector<GenerationStats> log = testing::runToEnd(cma, negatedSphere({0.2, 0.4, 0.6}));
  EXPECT_EQ(log.size(), 9u);
  EXPECT_EQ(cma.evaluationsUsed(), 90u);
}

// On a flat fitness sigma grows (cmaes.m's rule) but each axis stays within half the range, and
// the run stops by TolFun after three generations.
TEST(CmaEsTest, FlatFitnessWidensThenStops) {
  CmaEs cma = makeCma(cmaSettings(0, 0.1), 5, 4, {0.0, 1.0});
  const double start = cma.sigma();
  const std::vector<GenerationStats> log = testing::runToEnd(cma, [](const Genes&) { return 3.0; });
  EXPECT_GT(cma.sigma(), start);
  EXPECT_LE((cma.sigma() * cma.covariance().diagonal().cwiseSqrt()).maxCoeff(), 0.5 + 1e-12);
  EXPECT_TRUE(cma.converged());
  EXPECT_EQ(log.size(), 3u);
}

TEST(CmaEsTest, ScoreOrderDoesNotMatter) {
  const Objective f = negatedRosenbrock();
  CmaEs a = makeCma(cmaSettings(), 4, 5, {-2.0, 2.0});
  CmaEs b = makeCma(cmaSettings(), 4, 5, {-2.0, 2.0});
  for (int g = 0; g < 40; ++g) {
    scorePending(a, f);
    for (std::size_t i : b.pendingEvaluations()) b.setFitness(i, f(b.population()[i].genes));
    ASSERT_EQ(a.population(), b.population()) << "generation " << g;
    a.advance();
    b.advance();
  }
}

// Save mid-generation, serialise to text, load into a CMA-ES built with another seed, continue:
// identical to the uninterrupted run, bit for bit (genomes, scores, mean, sigma, C).
TEST(CmaEsTest, ResumedRunEqualsUninterruptedRun) {
  const Objective f = negatedRosenbrock();
  CmaEs reference = makeCma(cmaSettings(), 5, 6, {-3.0, 3.0});
  for (int g = 0; g < 25; ++g) {
    scorePending(reference, f);
    reference.advance();
  }
  const std::vector<std::size_t> pending = reference.pendingEvaluations();
  for (std::size_t k = 0; k < pending.size() / 2; ++k) {
    reference.setFitness(pending[k], f(reference.population()[pending[k]].genes));
  }
  const std::string saved = reference.saveState().dump();

  CmaEs resumed = makeCma(cmaSettings(), 5, 12345, {-3.0, 3.0});
  resumed.loadState(nlohmann::json::parse(saved));
  EXPECT_EQ(resumed.saveState().dump(), saved);
  for (int g = 0; g < 40; ++g) {
    scorePending(reference, f);
    scorePending(resumed, f);
    ASSERT_EQ(resumed.population(), reference.population()) << "generation " << g;
    ASSERT_EQ(resumed.stats(), reference.stats());
    ASSERT_EQ(resumed.sigma(), reference.sigma());
    ASSERT_EQ(resumed.mean(), reference.mean());
    ASSERT_EQ(resumed.covariance(), reference.covariance());
    reference.advance();
    resumed.advance();
  }
}

TEST(CmaEsTest, LoadStateRejectsOtherSettings) {
  CmaEs cma = makeCma(cmaSettings(), 3, 7, {0.0, 1.0});
  CmaEs other = makeCma(cmaSettings(12), 3, 7, {0.0, 1.0});
  try {
    other.loadState(cma.saveState());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "optimizer state: /cmaes/lambda: differs from this run's setting 12");
  }
  nlohmann::json broken = cma.saveState();
  broken["cmaes"]["C"][1] = "x";
  try {
    cma.loadState(broken);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "optimizer state: /cmaes/C/1: must be an array");
  }
}

}  // namespace
}  // namespace leggen

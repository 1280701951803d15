// Our NSGA-II and hypervolume against pagmo2's (built only where pagmo is installed; the engine
// itself never links it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/problems/zdt.hpp>
#include <pagmo/utils/hypervolume.hpp>
#include <vector>

#include "core/ga/nsga2_test_support.h"
#include "leggen/common/rng.h"
#include "leggen/ga/nsga2.h"
#include "leggen/ga/pareto.h"
#include "leggen/stats/mann_whitney.h"

namespace leggen {
namespace {

using testing::objectivesOf;
using testing::zdt;

// The comparison's setup: Deb's operator settings, 30 genes, 52 individuals.
constexpr unsigned kGenes = 30;
constexpr int kPopulation = 52;
constexpr double kCrossover = 0.9;
constexpr double kEtaC = 15.0;
constexpr double kEtaM = 20.0;
constexpr int kSeeds = 10;
// (1.1, 1.1): just beyond the nadir of ZDT1-3's true fronts (f1, f2 <= 1), so the volume measures
// how close and how widely a run reaches the true front; the early populations (f2 up to about
// 10) lie beyond it and add nothing. (11, 11) would instead be dominated by the starting points.
const ObjectiveVector kReference{1.1, 1.1};

double ourHypervolume(int problem, int generations, std::uint64_t seed) {
  OptimizerSettings s;
  s.kind = OptimizerKind::Nsga2;
  s.nsga2.population = kPopulation;
  s.nsga2.generations = generations;
  s.nsga2.crossover = kCrossover;
  s.nsga2.etaC = kEtaC;
  s.nsga2.etaM = kEtaM;  // mutation 0: 1 / genes, as given to pagmo
  Nsga2 opt(std::vector<GeneBounds>(kGenes, GeneBounds{0.0, 1.0}), s, seed);
  testing::runToEnd(opt, zdt(problem));
  return hypervolume(objectivesOf(opt.parents()), kReference);
}

double pagmoHypervolume(int problem, int generations, unsigned seed) {
  pagmo::problem prob{pagmo::zdt{static_cast<unsigned>(problem), kGenes}};
  pagmo::population pop{prob, static_cast<pagmo::population::size_type>(kPopulation), seed};
  pagmo::algorithm algo{
      pagmo::nsga2{static_cast<unsigned>(generations), kCrossover, kEtaC, 1.0 / kGenes, kEtaM, seed}};
  pop = algo.evolve(pop);
  return hypervolume(pop.get_f(), kReference);
}

// The true front's volume under the reference: f2 = h(f1) sampled at 10^5 + 1 points of f1 in
// [0, 1] (ZDT3's dominated stretches add nothing, so they need no filtering).
double trueFrontHypervolume(int problem) {
  std::vector<ObjectiveVector> front;
  constexpr int kSteps = 100000;
  for (int i = 0; i <= kSteps; ++i) {
    const double x = static_cast<double>(i) / kSteps;
    double f2 = 1.0 - std::sqrt(x);
    if (problem == 2) f2 = 1.0 - x * x;
    if (problem == 3) f2 = 1.0 - std::sqrt(x) - x * std::sin(10.0 * std::numbers::pi * x);
    front.push_back({x, f2});
  }
  return hypervolume(front, kReference);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Our ZDT functions are pagmo's.
TEST(Nsga2PagmoTest, ZdtFunctionsAgree) {
  Rng rng(3);
  for (int problem : {1, 2, 3}) {
    pagmo::problem prob{pagmo::zdt{static_cast<unsigned>(problem), kGenes}};
    for (int trial = 0; trial < 20; ++trial) {
      Genes x(kGenes);
      for (double& v : x) v = rng.uniform();
      const pagmo::vector_double theirs = prob.fitness(x);
      const Optimizer::Score ours = zdt(problem)(x);
      ASSERT_EQ(theirs.size(), 2u);
      EXPECT_NEAR(ours.objectives[0], theirs[0], 1e-12);
      EXPECT_NEAR(ours.objectives[1], theirs[1], 1e-12);
    }
  }
}

// pagmo's exact hypervolume algorithms against ours, on random sets in 2 and 3 objectives (3-D:
// points near the simplex x + y + z = 1, so that most of them are non-dominated).
TEST(Nsga2PagmoTest, HypervolumeEqualsPagmos) {
  Rng rng(5);
  for (std::size_t m : {2u, 3u}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<ObjectiveVector> points(5 + rng.below(200));
      for (ObjectiveVector& p : points) {
        p.resize(m);
        double sum = 0.0;
        for (double& x : p) sum += (x = rng.uniform(0.01, 1.0));
        if (trial % 2 == 0) {
          for (double& x : p) x = std::min(1.0, x / sum + rng.uniform(0.0, 0.05));
        }
      }
      const ObjectiveVector ref(m, 1.1);
      const double theirs = pagmo::hypervolume(points, true).compute(ref);
      EXPECT_NEAR(hypervolume(points, ref), theirs, 1e-12 * theirs) << m << " " << trial;
    }
  }
}

// ZDT1-3 at equal budgets, 52 × (100 + 1) and 52 × (250 + 1) evaluations, over 10 seeds each:
// ours is not worse than pagmo's (the one-sided Mann-Whitney test of "ours smaller" does not
// reject at 0.05). At the larger budget our median is within 4 % of the true front's volume (52
// points on a front cannot cover all of it: pagmo's median is as far).
TEST(Nsga2PagmoTest, MatchesPagmoOnZdt) {
  for (int generations : {100, 250}) {
    for (int problem : {1, 2, 3}) {
      std::vector<double> ours;
      std::vector<double> theirs;
      for (int seed = 1; seed <= kSeeds; ++seed) {
        ours.push_back(ourHypervolume(problem, generations, static_cast<std::uint64_t>(seed)));
        theirs.push_back(pagmoHypervolume(problem, generations, static_cast<unsigned>(seed)));
      }
      const double best = trueFrontHypervolume(problem);
      const MannWhitneyResult test = mannWhitneyTest(ours, theirs);
      // One-sided p of "ours tends smaller", from the two-sided p of the symmetric null.
      const double pOursWorse = test.probabilityOfSuperiority < 0.5 ? test.p / 2.0 : 1.0 - test.p / 2.0;
      std::printf(
          "ZDT%d, %d x %d evaluations: true front HV %.5f; median HV ours %.5f (%.2f %%), pagmo %.5f "
          "(%.2f %%); A(ours > pagmo) = %.2f, two-sided p = %.3g, one-sided p (ours worse) = %.3g\n",
          problem, kPopulation, generations + 1, best, median(ours), 100.0 * median(ours) / best,
          median(theirs), 100.0 * median(theirs) / best, test.probabilityOfSuperiority, test.p, pOursWorse);
      EXPECT_GE(pOursWorse, 0.05) << "ZDT" << problem << ", " << generations << " generations";
      if (generations == 250) {
        EXPECT_GT(median(ours), 0.96 * best) << "ZDT" << problem;
      }
    }
  }
}

}  // namespace
}  // namespace leggen

// NSGA-II (Deb, Pratap, Agarwal and Meyarivan, 2002), for 2 or 3 minimised objectives with
// constraints, on the ask/tell base.
//
// Genome: bounded real genes. Generation 0: N individuals, each gene uniform in [lo, hi).
// When generation 0 is scored, it becomes the parents P. Each later generation, from P with
// the front rank and crowding distance of each member (pareto.h, under constrained domination):
//
//   s1, s2 = two random permutations of 0..N-1 (Fisher-Yates)
//   for i = 0, 4, 8, ... < N, for s in (s1, s2):
//     a = tournament(s[i], s[i+1]), b = tournament(s[i+2], s[i+3])
//       tournament: the lower front rank wins, then the larger crowding distance, then a coin
//     (c1, c2) = SBX(P[a], P[b])         with probability p_c, else copies of the parents
//       per gene, with probability 1/2 and when the parents differ by more than 1e-14:
//       Deb's bounded SBX with index eta_c (the spread factor is drawn so that children stay
//       within [lo, hi]), then a coin swaps the two children's values
//     polynomialMutation(c1), polynomialMutation(c2)
//       per gene with probability p_m (default 1 / genes): Deb's bounded polynomial mutation
//       with index eta_m, clamped to [lo, hi]
//   A child equal to one of its parents keeps that parent's score and is not evaluated again
//   (as in SimpleGa); every other child is pending. The N children are the new population().
// When the children are scored: the 2N of P and the children (parents first) are sorted into
// fronts; whole fronts are kept while they fit, and the front that does not fit gives its
// members of largest crowding distance (ties: lower index). The N survivors, in that order, are
// the new P; their ranks and crowding distances are computed again among themselves.
//
// Constraints: a score's violation (0 feasible, larger worse) enters through constrained
// domination: feasible beats infeasible, the smaller violation beats the larger, and feasible
// points compare by Pareto dominance.
//
// population() after generation 0 holds the children, the genomes that needed a score this
// generation, so stats() describes what was evaluated in it and bestSoFar() (on the scalar
// fitness, which selection ignores) is the best of every genome ever evaluated. parents() is
// the surviving population, whose first front is the run's current Pareto front.
//
// Randomness: every draw comes from rng() in the order above (the tournament coin only on a
// tie), after all scores are in, so the run is a function of its seed and its scores.
#pragma once

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "leggen/ga/optimizer.h"
#include "leggen/ga/optimizer_settings.h"

namespace leggen {

class Nsga2 final : public Optimizer {
 public:
  /// Builds generation 0 (all pending). Uses settings.nsga2 and the evaluation budget.
  /// Preconditions: settings and bounds validated (makeOptimizer does both).
  Nsga2(std::vector<GeneBounds> bounds, const OptimizerSettings& settings, std::uint64_t seed);

  std::string_view kindName() const override { return "nsga2"; }
  std::size_t objectiveCount() const override { return static_cast<std::size_t>(m_settings.objectives); }
  /// True when generation() has reached settings.nsga2.generations, or when the evaluation
  /// budget cannot hold another full generation (evaluationsUsed() + population > budget).
  bool done() const override;

  const Nsga2Settings& settings() const { return m_settings; }
  /// The per-gene mutation probability in use (settings.mutation, or 1 / genes when it is 0).
  double mutationProbability() const;

  /// The surviving population after the last closed generation (empty until generation 0 is
  /// scored), every member scored.
  const std::vector<Individual>& parents() const { return m_parents; }
  /// Front rank (0 = non-dominated) and crowding distance of each member of parents().
  const std::vector<std::size_t>& parentRanks() const { return m_rank; }
  const std::vector<double>& parentCrowding() const { return m_crowding; }

 private:
  std::vector<Individual> breed() override;
  void closeGeneration() override;
  nlohmann::json saveOwnState() const override;
  void loadOwnState(const nlohmann::json& own, const std::vector<Individual>& population) override;

  std::vector<Individual> randomPopulation();
  std::vector<std::size_t> randomPermutation(std::size_t n);
  std::size_t tournament(std::size_t a, std::size_t b);
  std::pair<Genes, Genes> crossover(const Genes& a, const Genes& b);
  void mutate(Genes& genes);
  void rankParents();

  Nsga2Settings m_settings;
  std::int64_t m_budget = 0;
  std::vector<Individual> m_parents;
  std::vector<std::size_t> m_rank;  // of m_parents
  std::vector<double> m_crowding;   // of m_parents
};

}  // namespace leggen

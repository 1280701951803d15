// The ask/tell interface shared by every optimizer, and the per-generation statistics record.
//
// An optimizer never evaluates anything itself. The caller asks which genomes of the current
// generation still need a score, evaluates them however it likes (worker processes, threads, in
// any order) and tells the scores back; then it asks for the next generation. All randomness
// comes from the one Rng the optimizer owns, consumed in a fixed order that does not depend on
// the order the scores arrive in, so a run is determined by its seed and its scores alone.
// Fitness is MAXIMIZED.
//
//   std::unique_ptr<Optimizer> opt = makeOptimizer(settings, bounds, seed);
//   for (;;) {
//     for (std::size_t i : opt->pendingEvaluations())
//       opt->setFitness(i, evaluate(opt->population()[i].genes));
//     log.push_back(opt->stats());
//     if (opt->done()) break;
//     opt->advance();
//   }
//
// Thread rules: an Optimizer is not thread-safe; one thread owns it (the worker), and the
// genomes it hands out are copied to whoever evaluates them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <vector>

#include "leggen/common/rng.h"
#include "leggen/ga/genome.h"

namespace leggen {

/// Statistics of one fully scored generation (the evolver's log; see GA charts and CSV).
struct GenerationStats {
  int generation = 0;           ///< 0 is the initial population
  std::size_t evaluations = 0;  ///< evaluations used by the run up to and including this one
  double best = 0.0;            ///< best fitness found so far in the run (never decreases)
  double mean = 0.0;            ///< mean fitness of this generation
  double min = 0.0;             ///< lowest fitness of this generation
  double max = 0.0;             ///< highest fitness of this generation
  double stddev = 0.0;          ///< sample standard deviation (n - 1) of this generation; 0 if n = 1

  friend bool operator==(const GenerationStats&, const GenerationStats&) = default;
};

/// Computes the record from a scored population. `bestSoFar` is the best fitness seen earlier in
/// the run (pass -infinity for none): `best` = max(bestSoFar, population max).
/// Precondition: population non-empty, every member evaluated.
GenerationStats computeGenerationStats(const std::vector<Individual>& population, int generation,
                                       std::size_t evaluations, double bestSoFar);

/// Base of the ask/tell optimizers. Non-copyable, non-movable: own it through std::unique_ptr.
class Optimizer {
 public:
  Optimizer(const Optimizer&) = delete;
  Optimizer& operator=(const Optimizer&) = delete;
  virtual ~Optimizer();

  /// "ga", "cmaes" or "nsga2": the kind a run records and a checkpoint checks.
  virtual std::string_view kindName() const = 0;

  /// The current generation. Genes of every member are within bounds(). Members that are already
  /// scored (evaluated == true) keep their fitness; the reference stays valid until advance() or
  /// loadState().
  const std::vector<Individual>& population() const { return m_population; }
  /// Indices into population() that still need a score, in increasing order.
  std::vector<std::size_t> pendingEvaluations() const;
  /// True once every member of the current generation has a score.
  bool generationComplete() const;

  /// What an evaluation reports: the scalar fitness (maximised) and, for a multi-objective
  /// optimizer, the objectives (minimised) and the constraint violation (0 feasible, > 0 worse).
  struct Score {
    double fitness = 0.0;
    std::vector<double> objectives;
    double violation = 0.0;
  };

  /// Reports the score of population()[index]; each call counts as one evaluation. When the last
  /// pending score of a generation arrives, the generation is closed: the optimizer's end-of-
  /// generation rule runs (the GA's elitism may replace its worst member, NSGA-II's survival
  /// selection) and the best-so-far is updated, scanning the population in index order, so the
  /// result does not depend on the order the scores arrived in.
  /// Preconditions (LEG_DEMAND): index is pending; fitness, every objective and the violation are
  /// finite (a failed walk must be given the failure fitness, never NaN); violation >= 0; when
  /// objectiveCount() > 0, exactly that many objectives.
  void setScore(std::size_t index, const Score& score);
  /// setScore with the fitness alone (no objectives, violation 0): the single-objective runs.
  void setFitness(std::size_t index, double fitness);

  /// Objectives each score must carry: 0 for the single-objective optimizers (they keep any they
  /// are given with the individual, and select on the fitness alone).
  virtual std::size_t objectiveCount() const { return 0; }

  /// Breeds the next generation from the scored current one and makes it current.
  /// Precondition (LEG_DEMAND): generationComplete().
  void advance();

  /// True when the run should stop after the current, complete generation: the optimizer's own
  /// limit (generations, evaluation budget, convergence) is reached. Always false while scores
  /// are pending. advance() may still be called to continue beyond it.
  virtual bool done() const = 0;

  /// Generation number of population(); the initial one is 0.
  int generation() const { return m_generation; }
  /// Evaluations reported so far (setScore / setFitness calls). Members that inherit a parent's score are
  /// not evaluated again and are not counted.
  std::size_t evaluationsUsed() const { return m_evaluations; }
  /// The best individual of all closed generations (ties: the first found); nullopt before the
  /// first generation is complete.
  const std::optional<Individual>& bestSoFar() const { return m_best; }
  /// Statistics of the current generation. Precondition: generationComplete().
  GenerationStats stats() const;

  /// The allele ranges, one per gene.
  const std::vector<GeneBounds>& bounds() const { return m_bounds; }
  std::size_t geneCount() const { return m_bounds.size(); }

  /// The complete state, including the RNG: loading it into an optimizer built with the same
  /// settings and bounds and continuing gives bit-for-bit the run that was not interrupted.
  /// May be saved at any time, also while scores are pending.
  nlohmann::json saveState() const;
  /// Replaces the state with one saved by saveState(). Validates everything first and changes
  /// nothing if it fails.
  /// @throws InputError "optimizer state: <json path>: <problem>" for a malformed state, a state
  /// of another kind, other bounds or other settings.
  void loadState(const nlohmann::json& state);

 protected:
  /// Precondition: bounds already validated (validateBounds).
  Optimizer(std::vector<GeneBounds> bounds, std::uint64_t seed);

  /// Builds the next generation from the scored current one (population()) and returns it.
  virtual std::vector<Individual> breed() = 0;
  /// Called once when the last score of a generation arrives, before best-so-far is updated.
  virtual void closeGeneration() {}
  /// The optimizer's own part of the state (stored under its kindName()).
  virtual nlohmann::json saveOwnState() const = 0;
  /// Parses and validates the optimizer's own state (throwing InputError before changing
  /// anything), then commits it. `population` is the already-parsed population of the state.
  virtual void loadOwnState(const nlohmann::json& own, const std::vector<Individual>& population) = 0;

  /// Sets the current generation (used by constructors and breed() results); closes it at once
  /// if nothing in it needs a score.
  void setPopulation(std::vector<Individual> population);
  std::vector<Individual>& mutablePopulation() { return m_population; }
  Rng& rng() { return m_rng; }

 private:
  void closeIfComplete();

  std::vector<GeneBounds> m_bounds;
  Rng m_rng;
  std::vector<Individual> m_population;
  int m_generation = 0;
  std::size_t m_evaluations = 0;
  std::optional<Individual> m_best;
};

}  // namespace leggen

// The settings of an optimizer run, their defaults (in one place: the default member values
// below), their validation, and the factory that builds the optimizer they describe.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "leggen/ga/genome.h"
#include "leggen/ga/operators.h"

namespace leggen {

class Optimizer;

enum class OptimizerKind {
  Ga,     ///< the paper's simple GA (SimpleGa)
  CmaEs,  ///< bounded CMA-ES (CmaEs)
  Nsga2,  ///< multi-objective NSGA-II (Nsga2)
};

/// "ga", "cmaes" or "nsga2".
std::string_view optimizerKindName(OptimizerKind kind);
/// Inverse of optimizerKindName; nullopt for an unknown name.
std::optional<OptimizerKind> parseOptimizerKind(std::string_view name);

/// The simple GA; defaults are the paper's parameters.
struct GaSettings {
  int population = 50;     ///< individuals per generation, >= 1
  int generations = 100;   ///< generations bred after the initial one (GAlib nGenerations), >= 0
  double crossover = 0.6;  ///< probability p_c that a selected pair is recombined, [0, 1]
  double mutation = 0.05;  ///< GAlib mutation probability p_m (see MutationPlan), [0, 1]
  ScalingMode scaling = ScalingMode::Shift;  ///< negative-score treatment of the scaling
  bool elitism = true;                       ///< keep the previous best if the new generation is worse

  friend bool operator==(const GaSettings&, const GaSettings&) = default;
};

/// Bounded CMA-ES (Hansen's tutorial defaults; see CmaEs).
struct CmaEsSettings {
  int population = 0;   ///< lambda, >= 2; 0 means the default 4 + floor(3 ln n)
  double sigma0 = 0.3;  ///< initial step size as a fraction of each gene's range, (0, 0.5]

  friend bool operator==(const CmaEsSettings&, const CmaEsSettings&) = default;
};

/// NSGA-II (see Nsga2); the operator defaults are those of Deb's NSGA-II code.
struct Nsga2Settings {
  /// Individuals per generation, a multiple of 4 and >= 8: each group of four shuffled parents
  /// plays two binary tournaments whose winners breed two children, and each parent enters two
  /// tournaments (two shuffles), so N parents give exactly N children.
  int population = 52;
  int generations = 100;   ///< generations bred after the initial one, >= 0
  double crossover = 0.9;  ///< probability that a pair of parents is recombined by SBX, [0, 1]
  double etaC = 15.0;      ///< SBX distribution index eta_c (larger: children nearer their parents), [0, 100]
  double mutation = 0.0;   ///< per-gene probability of polynomial mutation, [0, 1]; 0 means 1 / genes
  double etaM = 20.0;      ///< polynomial mutation distribution index eta_m, [0, 100]
  int objectives = 2;      ///< objectives each score carries, 2 or 3

  friend bool operator==(const Nsga2Settings&, const Nsga2Settings&) = default;
};

struct OptimizerSettings {
  OptimizerKind kind = OptimizerKind::Ga;
  GaSettings ga;
  CmaEsSettings cmaes;
  Nsga2Settings nsga2;
  /// Evaluation budget shared by every kind, >= 0. 0 means the nominal budget: for the GA and
  /// CMA-ES the GA's, ga.population * (ga.generations + 1), so that a CMA-ES run gets the same
  /// budget as the GA it is compared with; for NSGA-II its own,
  /// nsga2.population * (nsga2.generations + 1). An optimizer reports done() when its next
  /// generation might not fit.
  std::int64_t maxEvaluations = 0;

  friend bool operator==(const OptimizerSettings&, const OptimizerSettings&) = default;
};

/// Checks every field and reports every problem at once.
/// @throws InputError with one message per bad field, named by its path, e.g.
/// "ga.mutation: must be within [0, 1], got 1.5".
void validateSettings(const OptimizerSettings& settings);

/// The evaluation budget the settings give (maxEvaluations, or the nominal budget above).
std::int64_t evaluationBudget(const OptimizerSettings& settings);

/// Individuals per generation for a genome of `genes` genes: the GA's population, CMA-ES's
/// lambda (its default 4 + floor(3 ln n) when the settings leave it 0), or NSGA-II's population.
int populationSize(const OptimizerSettings& settings, std::size_t genes);

/// Builds the optimizer the settings describe, with its initial population ready to be scored.
/// @throws InputError from validateSettings() or validateBounds().
std::unique_ptr<Optimizer> makeOptimizer(const OptimizerSettings& settings, std::vector<GeneBounds> bounds,
                                         std::uint64_t seed);

}  // namespace leggen

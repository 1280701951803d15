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
};

/// "ga" or "cmaes".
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

struct OptimizerSettings {
  OptimizerKind kind = OptimizerKind::Ga;
  GaSettings ga;
  CmaEsSettings cmaes;
  /// Evaluation budget shared by both kinds, >= 0. 0 means the GA's nominal budget,
  /// ga.population * (ga.generations + 1), so that a CMA-ES run gets the same budget as the GA
  /// it is compared with. An optimizer reports done() when its next generation might not fit.
  std::int64_t maxEvaluations = 0;

  friend bool operator==(const OptimizerSettings&, const OptimizerSettings&) = default;
};

/// Checks every field and reports every problem at once.
/// @throws InputError with one message per bad field, named by its path, e.g.
/// "ga.mutation: must be within [0, 1], got 1.5".
void validateSettings(const OptimizerSettings& settings);

/// The evaluation budget the settings give (maxEvaluations, or the GA's nominal budget).
std::int64_t evaluationBudget(const OptimizerSettings& settings);

/// Individuals per generation for a genome of `genes` genes: the GA's population, or CMA-ES's
/// lambda (its default 4 + floor(3 ln n) when the settings leave it 0).
int populationSize(const OptimizerSettings& settings, std::size_t genes);

/// Builds the optimizer the settings describe, with its initial population ready to be scored.
/// @throws InputError from validateSettings() or validateBounds().
std::unique_ptr<Optimizer> makeOptimizer(const OptimizerSettings& settings, std::vector<GeneBounds> bounds,
                                         std::uint64_t seed);

}  // namespace leggen

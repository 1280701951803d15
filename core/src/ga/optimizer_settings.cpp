#include "leggen/ga/optimizer_settings.h"

#include <string>

#include "leggen/common/error.h"
#include "leggen/ga/cma_es.h"
#include "leggen/ga/nsga2.h"
#include "leggen/ga/simple_ga.h"
#include "number_text.h"

namespace leggen {
namespace {

using detail::numberText;

void checkProbability(std::vector<InputProblem>& problems, const char* field, double value) {
  if (!(value >= 0.0 && value <= 1.0))
    problems.push_back({"", field, "must be within [0, 1], got " + numberText(value)});
}

void checkAtLeast(std::vector<InputProblem>& problems, const char* field, std::int64_t value,
                  std::int64_t min) {
  if (value < min)
    problems.push_back({"", field, "must be >= " + std::to_string(min) + ", got " + std::to_string(value)});
}

// A distribution index of SBX or polynomial mutation: 0 spreads children widely, 100 keeps them
// nearly on their parents; beyond it the operators hardly move a gene.
void checkIndex(std::vector<InputProblem>& problems, const char* field, double value) {
  if (!(value >= 0.0 && value <= 100.0))
    problems.push_back({"", field, "must be within [0, 100], got " + numberText(value)});
}

}  // namespace

std::string_view optimizerKindName(OptimizerKind kind) {
  switch (kind) {
    case OptimizerKind::Ga: return "ga";
    case OptimizerKind::CmaEs: return "cmaes";
    case OptimizerKind::Nsga2: return "nsga2";
  }
  return "ga";
}

std::optional<OptimizerKind> parseOptimizerKind(std::string_view name) {
  if (name == "ga") return OptimizerKind::Ga;
  if (name == "cmaes") return OptimizerKind::CmaEs;
  if (name == "nsga2") return OptimizerKind::Nsga2;
  return std::nullopt;
}

void validateSettings(const OptimizerSettings& settings) {
  std::vector<InputProblem> problems;
  const GaSettings& ga = settings.ga;
  checkAtLeast(problems, "ga.population", ga.population, 1);
  checkAtLeast(problems, "ga.generations", ga.generations, 0);
  checkProbability(problems, "ga.crossover", ga.crossover);
  checkProbability(problems, "ga.mutation", ga.mutation);
  const CmaEsSettings& cmaes = settings.cmaes;
  if (cmaes.population != 0 && cmaes.population < 2) {
    problems.push_back(
        {"", "cmaes.population", "must be 0 (default) or >= 2, got " + std::to_string(cmaes.population)});
  }
  if (!(cmaes.sigma0 > 0.0 && cmaes.sigma0 <= 0.5)) {
    problems.push_back({"", "cmaes.sigma0", "must be within (0, 0.5], got " + numberText(cmaes.sigma0)});
  }
  const Nsga2Settings& nsga2 = settings.nsga2;
  if (nsga2.population < 8 || nsga2.population % 4 != 0) {
    problems.push_back({"", "nsga2.population",
                        "must be a multiple of 4 and >= 8, got " + std::to_string(nsga2.population)});
  }
  checkAtLeast(problems, "nsga2.generations", nsga2.generations, 0);
  checkProbability(problems, "nsga2.crossover", nsga2.crossover);
  checkIndex(problems, "nsga2.eta_c", nsga2.etaC);
  checkProbability(problems, "nsga2.mutation", nsga2.mutation);
  checkIndex(problems, "nsga2.eta_m", nsga2.etaM);
  if (nsga2.objectives < 2 || nsga2.objectives > 3) {
    problems.push_back(
        {"", "nsga2.objectives", "must be within [2, 3], got " + std::to_string(nsga2.objectives)});
  }
  checkAtLeast(problems, "maxEvaluations", settings.maxEvaluations, 0);
  if (!problems.empty()) throw InputError(std::move(problems));
}

std::int64_t evaluationBudget(const OptimizerSettings& settings) {
  if (settings.maxEvaluations > 0) return settings.maxEvaluations;
  if (settings.kind == OptimizerKind::Nsga2) {
    return static_cast<std::int64_t>(settings.nsga2.population) *
           (static_cast<std::int64_t>(settings.nsga2.generations) + 1);
  }
  return static_cast<std::int64_t>(settings.ga.population) *
         (static_cast<std::int64_t>(settings.ga.generations) + 1);
}

int populationSize(const OptimizerSettings& settings, std::size_t genes) {
  if (settings.kind == OptimizerKind::Ga) return settings.ga.population;
  if (settings.kind == OptimizerKind::Nsga2) return settings.nsga2.population;
  return cmaEsDefaultParameters(static_cast<int>(genes), settings.cmaes.population).lambda;
}

std::unique_ptr<Optimizer> makeOptimizer(const OptimizerSettings& settings, std::vector<GeneBounds> bounds,
                                         std::uint64_t seed) {
  validateSettings(settings);
  validateBounds(bounds);
  switch (settings.kind) {
    case OptimizerKind::Ga: return std::make_unique<SimpleGa>(std::move(bounds), settings, seed);
    case OptimizerKind::CmaEs: return std::make_unique<CmaEs>(std::move(bounds), settings, seed);
    case OptimizerKind::Nsga2: return std::make_unique<Nsga2>(std::move(bounds), settings, seed);
  }
  return nullptr;
}

}  // namespace leggen

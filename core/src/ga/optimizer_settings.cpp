#include "leggen/ga/optimizer_settings.h"

#include <string>

#include "leggen/common/error.h"
#include "leggen/ga/cma_es.h"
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

}  // namespace

std::string_view optimizerKindName(OptimizerKind kind) {
  switch (kind) {
    case OptimizerKind::Ga: return "ga";
    case OptimizerKind::CmaEs: return "cmaes";
  }
  return "ga";
}

std::optional<OptimizerKind> parseOptimizerKind(std::string_view name) {
  if (name == "ga") return OptimizerKind::Ga;
  if (name == "cmaes") return OptimizerKind::CmaEs;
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
  checkAtLeast(problems, "maxEvaluations", settings.maxEvaluations, 0);
  if (!problems.empty()) throw InputError(std::move(problems));
}

std::int64_t evaluationBudget(const OptimizerSettings& settings) {
  if (settings.maxEvaluations > 0) return settings.maxEvaluations;
  return static_cast<std::int64_t>(settings.ga.population) *
         (static_cast<std::int64_t>(settings.ga.generations) + 1);
}

int populationSize(const OptimizerSettings& settings, std::size_t genes) {
  if (settings.kind == OptimizerKind::Ga) return settings.ga.population;
  return cmaEsDefaultParameters(static_cast<int>(genes), settings.cmaes.population).lambda;
}

std::unique_ptr<Optimizer> makeOptimizer(const OptimizerSettings& settings, std::vector<GeneBounds> bounds,
                                         std::uint64_t seed) {
  validateSettings(settings);
  validateBounds(bounds);
  switch (settings.kind) {
    case OptimizerKind::Ga: return std::make_unique<SimpleGa>(std::move(bounds), settings, seed);
    case OptimizerKind::CmaEs: return std::make_unique<CmaEs>(std::move(bounds), settings, seed);
  }
  return nullptr;
}

}  // namespace leggen

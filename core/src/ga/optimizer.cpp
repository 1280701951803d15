#include "leggen/ga/optimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "leggen/common/assert.h"
#include "state_json.h"

namespace leggen {

using detail::Json;

GenerationStats computeGenerationStats(const std::vector<Individual>& population, int generation,
                                       std::size_t evaluations, double bestSoFar) {
  LEG_DEMAND(!population.empty(), "statistics need a non-empty population");
  GenerationStats s;
  s.generation = generation;
  s.evaluations = evaluations;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (const Individual& ind : population) {
    LEG_DEMAND(ind.evaluated, "statistics need a fully scored population");
    sum += ind.fitness;
    s.min = std::min(s.min, ind.fitness);
    s.max = std::max(s.max, ind.fitness);
  }
  const auto n = static_cast<double>(population.size());
  s.mean = sum / n;
  // Sample variance around the mean, in a second pass (no cancellation).
  double squares = 0.0;
  for (const Individual& ind : population) squares += (ind.fitness - s.mean) * (ind.fitness - s.mean);
  s.stddev = population.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
  s.best = std::max(bestSoFar, s.max);
  return s;
}

Optimizer::Optimizer(std::vector<GeneBounds> bounds, std::uint64_t seed)
    : m_bounds(std::move(bounds)), m_rng(seed) {}

Optimizer::~Optimizer() = default;

std::vector<std::size_t> Optimizer::pendingEvaluations() const {
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < m_population.size(); ++i) {
    if (!m_population[i].evaluated) pending.push_back(i);
  }
  return pending;
}

bool Optimizer::generationComplete() const {
  return std::all_of(m_population.begin(), m_population.end(),
                     [](const Individual& ind) { return ind.evaluated; });
}

void Optimizer::setScore(std::size_t index, const Score& score) {
  LEG_DEMAND(index < m_population.size(), "setScore: index out of range");
  LEG_DEMAND(!m_population[index].evaluated, "setScore: this individual is already scored");
  LEG_DEMAND(std::isfinite(score.fitness), "setScore: fitness must be finite");
  const std::size_t wanted = objectiveCount();
  LEG_DEMAND(wanted == 0 || score.objectives.size() == wanted,
             "setScore: this optimizer needs a value for each of its objectives");
  LEG_DEMAND(std::all_of(score.objectives.begin(), score.objectives.end(),
                         [](double x) { return std::isfinite(x); }),
             "setScore: objectives must be finite");
  LEG_DEMAND(std::isfinite(score.violation) && score.violation >= 0.0,
             "setScore: the constraint violation must be finite and >= 0");
  Individual& ind = m_population[index];
  ind.fitness = score.fitness;
  ind.objectives = score.objectives;
  // + 0.0 turns -0 into +0, so a state (which leaves out a zero violation) reloads it bit for bit.
  ind.violation = score.violation + 0.0;
  ind.evaluated = true;
  ++m_evaluations;
  closeIfComplete();
}

void Optimizer::setFitness(std::size_t index, double fitness) { setScore(index, Score{fitness, {}, 0.0}); }

void Optimizer::advance() {
  LEG_DEMAND(generationComplete(), "advance: scores are still pending");
  std::vector<Individual> next = breed();
  ++m_generation;
  setPopulation(std::move(next));
}

GenerationStats Optimizer::stats() const {
  LEG_DEMAND(generationComplete(), "stats: scores are still pending");
  const double best = m_best ? m_best->fitness : -std::numeric_limits<double>::infinity();
  return computeGenerationStats(m_population, m_generation, m_evaluations, best);
}

void Optimizer::setPopulation(std::vector<Individual> population) {
  LEG_DEMAND(!population.empty(), "a population needs at least one individual");
  m_population = std::move(population);
  closeIfComplete();
}

void Optimizer::closeIfComplete() {
  if (!generationComplete()) return;
  closeGeneration();
  // Best so far, scanned in index order so that the arrival order of the scores does not matter.
  const Individual& best = m_population[indexOfBest(m_population)];
  if (!m_best || best.fitness > m_best->fitness) m_best = best;
}

nlohmann::json Optimizer::saveState() const {
  Json bounds = Json::array();
  for (const GeneBounds& b : m_bounds) bounds.push_back(detail::numbersJson({b.lo, b.hi}));
  Json population = Json::array();
  for (const Individual& ind : m_population) population.push_back(detail::writeIndividual(ind));
  Json state = Json::object();
  state["kind"] = detail::textJson(kindName());
  state["version"] = 1;
  state["bounds"] = std::move(bounds);
  state["rng"] = detail::writeRngState(m_rng.state());
  state["generation"] = m_generation;
  state["evaluations"] = m_evaluations;
  state["population"] = std::move(population);
  state["best"] = m_best ? detail::writeIndividual(*m_best) : Json(nullptr);
  state[std::string(kindName())] = saveOwnState();
  return state;
}

void Optimizer::loadState(const nlohmann::json& state) {
  using namespace detail;
  // Parse and check everything before changing anything.
  const std::string kind = readString(stateField(state, "kind", ""), "/kind");
  if (kind != kindName())
    stateError("/kind", "must be \"" + std::string(kindName()) + "\", got \"" + kind + "\"");
  if (readInteger(stateField(state, "version", ""), "/version", 1) != 1) {
    stateError("/version", "must be 1");
  }
  const Json& bounds = stateField(state, "bounds", "");
  if (!bounds.is_array() || bounds.size() != m_bounds.size()) {
    stateError("/bounds", "must hold the " + std::to_string(m_bounds.size()) + " ranges of this run");
  }
  for (std::size_t i = 0; i < m_bounds.size(); ++i) {
    const std::string path = "/bounds/" + std::to_string(i);
    const std::vector<double> range = readNumbers(bounds[i], path, 2);
    if (range[0] != m_bounds[i].lo || range[1] != m_bounds[i].hi) {
      stateError(path, "differs from this run's range");
    }
  }
  const Rng::State rngState = readRngState(stateField(state, "rng", ""), "/rng");
  const auto generation = readInteger(stateField(state, "generation", ""), "/generation", 0);
  const auto evaluations = readInteger(stateField(state, "evaluations", ""), "/evaluations", 0);
  std::vector<Individual> population =
      readIndividuals(stateField(state, "population", ""), "/population", geneCount());
  for (std::size_t i = 0; i < population.size(); ++i) {
    for (std::size_t g = 0; g < geneCount(); ++g) {
      const double gene = population[i].genes[g];
      if (gene < m_bounds[g].lo || gene > m_bounds[g].hi) {
        stateError("/population/" + std::to_string(i) + "/genes/" + std::to_string(g),
                   "is outside this run's bounds");
      }
    }
  }
  const Json& bestJson = stateField(state, "best", "");
  std::optional<Individual> best;
  if (!bestJson.is_null()) best = readIndividual(bestJson, "/best", geneCount());
  const std::string own(kindName());
  loadOwnState(stateField(state, own, ""), population);

  // Commit.
  m_rng.setState(rngState);
  m_generation = static_cast<int>(generation);
  m_evaluations = static_cast<std::size_t>(evaluations);
  m_population = std::move(population);
  m_best = std::move(best);
}

}  // namespace leggen

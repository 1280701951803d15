#include "leggen/ga/simple_ga.h"

#include "leggen/common/assert.h"
#include "state_json.h"

namespace leggen {

using detail::Json;

SimpleGa::SimpleGa(std::vector<GeneBounds> bounds, const OptimizerSettings& settings, std::uint64_t seed)
    : Optimizer(std::move(bounds), seed), m_settings(settings.ga), m_budget(evaluationBudget(settings)) {
  LEG_DEMAND(m_settings.population >= 1, "SimpleGa needs a population of at least 1");
  setPopulation(randomPopulation());
}

bool SimpleGa::done() const {
  if (!generationComplete()) return false;
  if (generation() >= m_settings.generations) return true;
  const auto used = static_cast<std::int64_t>(evaluationsUsed());
  return used + m_settings.population > m_budget;
}

std::vector<Individual> SimpleGa::randomPopulation() {
  // GAlib's UniformInitializer: each gene uniform within its allele range.
  std::vector<Individual> population(static_cast<std::size_t>(m_settings.population));
  for (Individual& ind : population) {
    ind.genes.reserve(geneCount());
    for (const GeneBounds& b : bounds()) ind.genes.push_back(rng().uniform(b.lo, b.hi));
  }
  return population;
}

std::vector<Individual> SimpleGa::breed() {
  const std::vector<Individual>& parents = population();
  // The parents' best, for elitism once the children are scored.
  m_previousBest = parents[indexOfBest(parents)];

  // Roulette wheel on linearly scaled fitness.
  std::vector<double> raw;
  raw.reserve(parents.size());
  for (const Individual& ind : parents) raw.push_back(ind.fitness);
  const RouletteWheel wheel(scaleFitness(raw, m_settings.scaling));

  // Pairs of children, then the last one of an odd-sized population.
  std::vector<Individual> children;
  children.reserve(parents.size());
  while (children.size() + 1 < parents.size()) breedPair(parents, wheel, children);
  if (children.size() < parents.size()) breedLastChild(parents, wheel, children);
  return children;
}

void SimpleGa::breedPair(const std::vector<Individual>& parents, const RouletteWheel& wheel,
                         std::vector<Individual>& children) {
  const Individual& mom = parents[wheel.spin(rng())];
  const Individual& dad = parents[wheel.spin(rng())];
  Genes sister = mom.genes;
  Genes brother = dad.genes;
  if (rng().bernoulli(m_settings.crossover)) {
    uniformCrossover(mom.genes, dad.genes, sister, brother, rng());
  }
  // Both children are mutated (in this order) before either is judged.
  gaussianMutate(sister, bounds(), m_settings.mutation, rng());
  gaussianMutate(brother, bounds(), m_settings.mutation, rng());
  children.push_back(finishChild(std::move(sister), mom, dad));
  children.push_back(finishChild(std::move(brother), mom, dad));
}

void SimpleGa::breedLastChild(const std::vector<Individual>& parents, const RouletteWheel& wheel,
                              std::vector<Individual>& children) {
  const Individual& mom = parents[wheel.spin(rng())];
  const Individual& dad = parents[wheel.spin(rng())];
  Genes child;
  if (rng().bernoulli(m_settings.crossover)) {
    child = uniformCrossover(mom.genes, dad.genes, rng());
  } else {
    child = rng().bernoulli(0.5) ? mom.genes : dad.genes;  // GARandomBit picks the copy
  }
  gaussianMutate(child, bounds(), m_settings.mutation, rng());
  children.push_back(finishChild(std::move(child), mom, dad));
}

Individual SimpleGa::finishChild(Genes genes, const Individual& mom, const Individual& dad) {
  // An unchanged copy of a parent keeps the parent's score; anything else must be evaluated.
  // (The whole score: objectives and violation too, when the caller gave any.)
  if (genes == mom.genes) return mom;
  if (genes == dad.genes) return dad;
  return {std::move(genes), 0.0, false};
}

void SimpleGa::closeGeneration() {
  // Elitism (GASimpleGA::step): the previous best replaces the worst if it beats the new best.
  if (!m_settings.elitism || !m_previousBest) return;
  std::vector<Individual>& current = mutablePopulation();
  if (m_previousBest->fitness > current[indexOfBest(current)].fitness) {
    current[indexOfWorst(current)] = *m_previousBest;
  }
}

nlohmann::json SimpleGa::saveOwnState() const {
  Json own = Json::object();
  own["previousBest"] = m_previousBest ? detail::writeIndividual(*m_previousBest) : Json(nullptr);
  own["population"] = m_settings.population;
  own["generations"] = m_settings.generations;
  own["crossover"] = m_settings.crossover;
  own["mutation"] = m_settings.mutation;
  own["scaling"] = detail::textJson(scalingModeName(m_settings.scaling));
  own["elitism"] = m_settings.elitism;
  own["budget"] = m_budget;
  return own;
}

void SimpleGa::loadOwnState(const nlohmann::json& own, const std::vector<Individual>& population) {
  using namespace detail;
  const std::string path = "/ga";
  // The state must come from a run with the same settings.
  const Json expected = saveOwnState();
  for (const char* key :
       {"population", "generations", "crossover", "mutation", "scaling", "elitism", "budget"}) {
    if (stateField(own, key, path) != expected[key]) {
      stateError(path + "/" + key, "differs from this run's setting " + expected[key].dump());
    }
  }
  if (population.size() != static_cast<std::size_t>(m_settings.population)) {
    stateError("/population", "must hold " + std::to_string(m_settings.population) + " individuals");
  }
  const Json& previous = stateField(own, "previousBest", path);
  std::optional<Individual> previousBest;
  if (!previous.is_null()) previousBest = readIndividual(previous, path + "/previousBest", geneCount());
  m_previousBest = std::move(previousBest);
}

}  // namespace leggen

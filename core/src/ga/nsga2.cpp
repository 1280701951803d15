#include "leggen/ga/nsga2.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "leggen/common/assert.h"
#include "leggen/ga/pareto.h"
#include "state_json.h"

namespace leggen {

using detail::Json;

namespace {

// Parents closer than this in a gene are treated as equal by SBX (its spread factor divides by
// their difference).
constexpr double kSameGene = 1e-14;

std::vector<ObjectiveVector> objectivesOf(const std::vector<Individual>& members) {
  std::vector<ObjectiveVector> points;
  points.reserve(members.size());
  for (const Individual& ind : members) points.push_back(ind.objectives);
  return points;
}

std::vector<double> violationsOf(const std::vector<Individual>& members) {
  std::vector<double> violations;
  violations.reserve(members.size());
  for (const Individual& ind : members) violations.push_back(ind.violation);
  return violations;
}

// The `count` best of `pool` by fronts, then by crowding distance within the front that does not
// fit whole (largest first, ties by position in the front).
std::vector<std::size_t> survivors(const std::vector<Individual>& pool, std::size_t count) {
  const std::vector<ObjectiveVector> points = objectivesOf(pool);
  std::vector<std::size_t> kept;
  kept.reserve(count);
  for (const std::vector<std::size_t>& front : nonDominatedFronts(points, violationsOf(pool))) {
    if (kept.size() + front.size() <= count) {
      kept.insert(kept.end(), front.begin(), front.end());
      if (kept.size() == count) break;
      continue;
    }
    const std::vector<double> crowding = crowdingDistance(points, front);
    std::vector<std::size_t> order(front.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return crowding[a] > crowding[b]; });
    for (std::size_t k = 0; kept.size() < count; ++k) kept.push_back(front[order[k]]);
    break;
  }
  return kept;
}

// Deb's bounded SBX spread for one child: `gap` is the distance from the nearer parent to its
// bound, `u` the shared uniform draw.
double spreadFactor(double gap, double span, double etaC, double u) {
  const double beta = 1.0 + 2.0 * gap / span;
  const double alpha = 2.0 - std::pow(beta, -(etaC + 1.0));
  if (u <= 1.0 / alpha) return std::pow(u * alpha, 1.0 / (etaC + 1.0));
  return std::pow(1.0 / (2.0 - u * alpha), 1.0 / (etaC + 1.0));
}

Individual childOf(Genes genes, const Individual& mom, const Individual& dad) {
  // An unchanged copy of a parent keeps the parent's score; anything else must be evaluated.
  if (genes == mom.genes) return mom;
  if (genes == dad.genes) return dad;
  Individual child;
  child.genes = std::move(genes);
  return child;
}

}  // namespace

Nsga2::Nsga2(std::vector<GeneBounds> bounds, const OptimizerSettings& settings, std::uint64_t seed)
    : Optimizer(std::move(bounds), seed), m_settings(settings.nsga2), m_budget(evaluationBudget(settings)) {
  LEG_DEMAND(m_settings.population >= 8 && m_settings.population % 4 == 0,
             "Nsga2 needs a population that is a multiple of 4 and at least 8");
  LEG_DEMAND(m_settings.objectives >= 2 && m_settings.objectives <= 3, "Nsga2 handles 2 or 3 objectives");
  setPopulation(randomPopulation());
}

bool Nsga2::done() const {
  if (!generationComplete()) return false;
  if (generation() >= m_settings.generations) return true;
  const auto used = static_cast<std::int64_t>(evaluationsUsed());
  return used + m_settings.population > m_budget;
}

double Nsga2::mutationProbability() const {
  return m_settings.mutation > 0.0 ? m_settings.mutation : 1.0 / static_cast<double>(geneCount());
}

std::vector<Individual> Nsga2::randomPopulation() {
  std::vector<Individual> population(static_cast<std::size_t>(m_settings.population));
  for (Individual& ind : population) {
    ind.genes.reserve(geneCount());
    for (const GeneBounds& b : bounds()) ind.genes.push_back(rng().uniform(b.lo, b.hi));
  }
  return population;
}

std::vector<std::size_t> Nsga2::randomPermutation(std::size_t n) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t k = n - 1; k > 0; --k) std::swap(order[k], order[rng().below(k + 1)]);
  return order;
}

std::size_t Nsga2::tournament(std::size_t a, std::size_t b) {
  if (m_rank[a] != m_rank[b]) return m_rank[a] < m_rank[b] ? a : b;
  if (m_crowding[a] != m_crowding[b]) return m_crowding[a] > m_crowding[b] ? a : b;
  return rng().bernoulli(0.5) ? a : b;
}

std::pair<Genes, Genes> Nsga2::crossover(const Genes& a, const Genes& b) {
  std::pair<Genes, Genes> children{a, b};
  if (!rng().bernoulli(m_settings.crossover)) return children;
  for (std::size_t g = 0; g < geneCount(); ++g) {
    if (!rng().bernoulli(0.5)) continue;
    if (std::abs(a[g] - b[g]) <= kSameGene) continue;
    const double lo = bounds()[g].lo;
    const double hi = bounds()[g].hi;
    const double y1 = std::min(a[g], b[g]);
    const double y2 = std::max(a[g], b[g]);
    const double span = y2 - y1;
    const double u = rng().uniform();
    const double lower = 0.5 * ((y1 + y2) - spreadFactor(y1 - lo, span, m_settings.etaC, u) * span);
    const double upper = 0.5 * ((y1 + y2) + spreadFactor(hi - y2, span, m_settings.etaC, u) * span);
    const double c1 = std::clamp(lower, lo, hi);
    const double c2 = std::clamp(upper, lo, hi);
    if (rng().bernoulli(0.5)) {
      children.first[g] = c1;
      children.second[g] = c2;
    } else {
      children.first[g] = c2;
      children.second[g] = c1;
    }
  }
  return children;
}

void Nsga2::mutate(Genes& genes) {
  const double p = mutationProbability();
  const double power = 1.0 / (m_settings.etaM + 1.0);
  for (std::size_t g = 0; g < geneCount(); ++g) {
    if (!rng().bernoulli(p)) continue;
    const double lo = bounds()[g].lo;
    const double hi = bounds()[g].hi;
    if (!(hi > lo)) continue;  // a fixed gene stays where it is
    const double y = genes[g];
    const double u = rng().uniform();
    double shift = 0.0;
    // The perturbation's density vanishes at the bound on the side it moves towards.
    if (u < 0.5) {
      const double rest = 1.0 - (y - lo) / (hi - lo);
      const double value = 2.0 * u + (1.0 - 2.0 * u) * std::pow(rest, m_settings.etaM + 1.0);
      shift = std::pow(value, power) - 1.0;
    } else {
      const double rest = 1.0 - (hi - y) / (hi - lo);
      const double value = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(rest, m_settings.etaM + 1.0);
      shift = 1.0 - std::pow(value, power);
    }
    genes[g] = std::clamp(y + shift * (hi - lo), lo, hi);
  }
}

std::vector<Individual> Nsga2::breed() {
  const std::size_t n = m_parents.size();
  LEG_DEMAND(n == static_cast<std::size_t>(m_settings.population), "Nsga2: the parents are not ranked yet");
  const std::vector<std::size_t> first = randomPermutation(n);
  const std::vector<std::size_t> second = randomPermutation(n);
  std::vector<Individual> children;
  children.reserve(n);
  for (std::size_t i = 0; i < n; i += 4) {
    for (const std::vector<std::size_t>* order : {&first, &second}) {
      const std::vector<std::size_t>& s = *order;
      const Individual& mom = m_parents[tournament(s[i], s[i + 1])];
      const Individual& dad = m_parents[tournament(s[i + 2], s[i + 3])];
      auto [sister, brother] = crossover(mom.genes, dad.genes);
      // Both children are mutated (in this order) before either is judged.
      mutate(sister);
      mutate(brother);
      children.push_back(childOf(std::move(sister), mom, dad));
      children.push_back(childOf(std::move(brother), mom, dad));
    }
  }
  return children;
}

void Nsga2::closeGeneration() {
  const std::vector<Individual>& current = population();
  if (m_parents.empty()) {  // generation 0: all of it survives, in its own order
    m_parents = current;
    rankParents();
    return;
  }
  std::vector<Individual> pool = m_parents;
  pool.insert(pool.end(), current.begin(), current.end());
  std::vector<Individual> next;
  next.reserve(static_cast<std::size_t>(m_settings.population));
  for (std::size_t i : survivors(pool, static_cast<std::size_t>(m_settings.population))) {
    next.push_back(std::move(pool[i]));
  }
  m_parents = std::move(next);
  rankParents();
}

void Nsga2::rankParents() {
  const std::vector<ObjectiveVector> points = objectivesOf(m_parents);
  m_rank.assign(m_parents.size(), 0);
  m_crowding.assign(m_parents.size(), 0.0);
  const std::vector<std::vector<std::size_t>> fronts = nonDominatedFronts(points, violationsOf(m_parents));
  for (std::size_t r = 0; r < fronts.size(); ++r) {
    const std::vector<double> crowding = crowdingDistance(points, fronts[r]);
    for (std::size_t k = 0; k < fronts[r].size(); ++k) {
      m_rank[fronts[r][k]] = r;
      m_crowding[fronts[r][k]] = crowding[k];
    }
  }
}

nlohmann::json Nsga2::saveOwnState() const {
  Json own = Json::object();
  own["population"] = m_settings.population;
  own["generations"] = m_settings.generations;
  own["crossover"] = m_settings.crossover;
  own["etaC"] = m_settings.etaC;
  own["mutation"] = m_settings.mutation;
  own["etaM"] = m_settings.etaM;
  own["objectives"] = m_settings.objectives;
  own["budget"] = m_budget;
  Json parents = Json::array();
  for (const Individual& ind : m_parents) parents.push_back(detail::writeIndividual(ind));
  own["parents"] = std::move(parents);
  return own;
}

void Nsga2::loadOwnState(const nlohmann::json& own, const std::vector<Individual>& population) {
  using namespace detail;
  const std::string path = "/nsga2";
  // The state must come from a run with the same settings.
  const Json expected = saveOwnState();
  for (const char* key :
       {"population", "generations", "crossover", "etaC", "mutation", "etaM", "objectives", "budget"}) {
    if (stateField(own, key, path) != expected[key]) {
      stateError(path + "/" + key, "differs from this run's setting " + expected[key].dump());
    }
  }
  const auto size = static_cast<std::size_t>(m_settings.population);
  if (population.size() != size)
    stateError("/population", "must hold " + std::to_string(size) + " individuals");
  const auto checkScore = [&](const Individual& ind, const std::string& at) {
    if (ind.evaluated && ind.objectives.size() != objectiveCount())
      stateError(at + "/objectives", "must hold " + std::to_string(objectiveCount()) + " values");
  };
  bool complete = true;
  for (std::size_t i = 0; i < population.size(); ++i) {
    checkScore(population[i], "/population/" + std::to_string(i));
    complete = complete && population[i].evaluated;
  }
  const Json& parentsJson = stateField(own, "parents", path);
  std::vector<Individual> parents;
  if (!(parentsJson.is_array() && parentsJson.empty())) {
    parents = readIndividuals(parentsJson, path + "/parents", geneCount());
  }
  // Generation 0 has no parents until it is scored; afterwards there are always N of them.
  if (parents.size() != size && !(parents.empty() && !complete)) {
    stateError(path + "/parents", "must hold " + std::to_string(size) + " individuals");
  }
  for (std::size_t i = 0; i < parents.size(); ++i) {
    const std::string at = path + "/parents/" + std::to_string(i);
    if (!parents[i].evaluated) stateError(at + "/evaluated", "a parent must be scored");
    checkScore(parents[i], at);
    for (std::size_t g = 0; g < geneCount(); ++g) {
      const double gene = parents[i].genes[g];
      if (gene < bounds()[g].lo || gene > bounds()[g].hi)
        stateError(at + "/genes/" + std::to_string(g), "is outside this run's bounds");
    }
  }
  m_parents = std::move(parents);
  rankParents();
}

}  // namespace leggen

#include "leggen/ga/pareto.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "leggen/common/assert.h"

namespace leggen {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Area dominated by 2-D points within the reference, every point already strictly inside it:
// sorted by the first objective, each point that lowers the best second objective so far adds the
// strip between the two levels.
double area(std::vector<ObjectiveVector> points, double ref0, double ref1) {
  std::sort(points.begin(), points.end());
  double total = 0.0;
  double level = ref1;
  for (const ObjectiveVector& p : points) {
    if (p[1] < level) {
      total += (ref0 - p[0]) * (level - p[1]);
      level = p[1];
    }
  }
  return total;
}

}  // namespace

bool dominates(const ObjectiveVector& a, const ObjectiveVector& b) {
  LEG_DEMAND(a.size() == b.size(), "dominates: the points need the same number of objectives");
  bool better = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] > b[i]) return false;
    if (a[i] < b[i]) better = true;
  }
  return better;
}

bool constrainedDominates(const ObjectiveVector& a, double violationA, const ObjectiveVector& b,
                          double violationB) {
  const bool feasibleA = violationA <= 0.0;
  const bool feasibleB = violationB <= 0.0;
  if (feasibleA && feasibleB) return dominates(a, b);
  if (feasibleA != feasibleB) return feasibleA;
  return violationA < violationB;
}

std::vector<std::vector<std::size_t>> nonDominatedFronts(const std::vector<ObjectiveVector>& points,
                                                         const std::vector<double>& violations) {
  const std::size_t n = points.size();
  LEG_DEMAND(violations.empty() || violations.size() == n, "nonDominatedFronts: one violation per point");
  const auto violation = [&](std::size_t i) { return violations.empty() ? 0.0 : violations[i]; };
  // For each point: whom it dominates, and by how many it is dominated.
  std::vector<std::vector<std::size_t>> dominated(n);
  std::vector<std::size_t> dominators(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (constrainedDominates(points[i], violation(i), points[j], violation(j))) {
        dominated[i].push_back(j);
        ++dominators[j];
      } else if (constrainedDominates(points[j], violation(j), points[i], violation(i))) {
        dominated[j].push_back(i);
        ++dominators[i];
      }
    }
  }
  std::vector<std::vector<std::size_t>> fronts;
  std::vector<std::size_t> current;
  for (std::size_t i = 0; i < n; ++i) {
    if (dominators[i] == 0) current.push_back(i);
  }
  while (!current.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t i : current) {
      for (std::size_t j : dominated[i]) {
        if (--dominators[j] == 0) next.push_back(j);
      }
    }
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts;
}

std::vector<double> crowdingDistance(const std::vector<ObjectiveVector>& points,
                                     const std::vector<std::size_t>& front) {
  const std::size_t n = front.size();
  if (n <= 2) return std::vector<double>(n, kInfinity);
  std::vector<double> distance(n, 0.0);
  const std::size_t objectives = points[front[0]].size();
  std::vector<std::size_t> order(n);
  for (std::size_t m = 0; m < objectives; ++m) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    const auto value = [&](std::size_t k) { return points[front[k]][m]; };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return value(a) < value(b); });
    distance[order.front()] = kInfinity;
    distance[order.back()] = kInfinity;
    const double span = value(order.back()) - value(order.front());
    if (span <= 0.0) continue;  // every member equal in this objective: it separates nobody
    for (std::size_t k = 1; k + 1 < n; ++k) {
      distance[order[k]] += (value(order[k + 1]) - value(order[k - 1])) / span;
    }
  }
  return distance;
}

std::vector<std::size_t> paretoFront(const std::vector<Individual>& population) {
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < population.size(); ++i) {
    const Individual& ind = population[i];
    if (ind.evaluated && ind.violation <= 0.0 && !ind.objectives.empty()) candidates.push_back(i);
  }
  std::vector<std::size_t> front;
  for (std::size_t i : candidates) {
    const bool beaten = std::any_of(candidates.begin(), candidates.end(), [&](std::size_t j) {
      return dominates(population[j].objectives, population[i].objectives);
    });
    if (!beaten) front.push_back(i);
  }
  return front;
}

double hypervolume(const std::vector<ObjectiveVector>& points, const ObjectiveVector& reference) {
  const std::size_t m = reference.size();
  LEG_DEMAND(m == 2 || m == 3, "hypervolume: 2 or 3 objectives");
  std::vector<ObjectiveVector> inside;
  for (const ObjectiveVector& p : points) {
    LEG_DEMAND(p.size() == m, "hypervolume: every point needs as many objectives as the reference");
    bool strictlyBetter = true;
    for (std::size_t i = 0; i < m; ++i) strictlyBetter = strictlyBetter && p[i] < reference[i];
    if (strictlyBetter) inside.push_back(p);
  }
  if (m == 2) return area(std::move(inside), reference[0], reference[1]);

  // 3-D: slices between consecutive third objectives; each slice's cross-section is the area of
  // the points at or below it.
  std::sort(inside.begin(), inside.end(),
            [](const ObjectiveVector& a, const ObjectiveVector& b) { return a[2] < b[2]; });
  double volume = 0.0;
  std::vector<ObjectiveVector> below;
  for (std::size_t k = 0; k < inside.size(); ++k) {
    below.push_back({inside[k][0], inside[k][1]});
    const double top = k + 1 < inside.size() ? inside[k + 1][2] : reference[2];
    const double height = top - inside[k][2];
    if (height > 0.0) volume += height * area(below, reference[0], reference[1]);
  }
  return volume;
}

}  // namespace leggen

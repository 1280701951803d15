#include "leggen/run/tradeoff.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace leggen {
namespace {

// Feasible walks sorted by D descending, then G ascending, then index: a sweep keeps a walk when
// its G is below every G seen so far (every walk seen has D at least its own).
std::vector<std::size_t> sweepFront(std::span<const WalkResult> walks, const TradeoffRule& rule) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < walks.size(); ++i)
    if (tradeoffViolation(walks[i], rule) == 0.0) order.push_back(i);
  std::ranges::stable_sort(order, [&](std::size_t a, std::size_t b) {
    if (walks[a].distance != walks[b].distance) return walks[a].distance > walks[b].distance;
    return walks[a].instability < walks[b].instability;
  });
  std::vector<std::size_t> front;
  double bestG = INFINITY;
  for (std::size_t i : order)
    if (walks[i].instability < bestG) {
      front.push_back(i);
      bestG = walks[i].instability;
    }
  return front;  // D descending, and so G descending
}

}  // namespace

TradeoffRule tradeoffRule(const WalkSetup& setup) {
  return {setup.robot.legs.count, setup.params.tradeoff.contactTolerance,
          setup.params.tradeoff.referenceInstability};
}

Optimizer::Score tradeoffScore(const WalkResult& walk, const TradeoffRule& rule, std::size_t objectives) {
  Optimizer::Score score{walk.fitness, {}, 0.0};
  if (objectives == 0) return score;
  // A blown-up walk's figures may not be numbers; its violation already ranks it last.
  const bool finite =
      std::isfinite(walk.distance) && std::isfinite(walk.instability) && std::isfinite(walk.contacts);
  const double offContacts = std::abs(walk.contacts - rule.legCount / 2.0);
  score.objectives = {finite ? -walk.distance : 0.0, finite ? walk.instability : rule.referenceInstability};
  if (objectives == 3) {
    score.objectives.push_back(finite ? offContacts : rule.legCount);
    score.violation = walk.outcome == WalkOutcome::Completed ? 0.0 : rule.legCount;
  } else {
    score.violation = finite ? tradeoffViolation(walk, rule) : 2.0 * rule.legCount;
  }
  return score;
}

double tradeoffViolation(const WalkResult& walk, const TradeoffRule& rule) {
  const double excess = std::max(0.0, std::abs(walk.contacts - rule.legCount / 2.0) - rule.contactTolerance);
  return excess + (walk.outcome == WalkOutcome::Completed ? 0.0 : rule.legCount);
}

std::vector<std::size_t> tradeoffFront(std::span<const WalkResult> walks, const TradeoffRule& rule) {
  std::vector<std::size_t> front = sweepFront(walks, rule);
  std::ranges::sort(front);
  return front;
}

double tradeoffHypervolume(std::span<const WalkResult> walks, const TradeoffRule& rule) {
  // Walked from the most stable end (G and D ascending): between its G and the next point's,
  // a point is the farthest-walking one that stable, so it adds the strip [0, D] × [G, next G).
  std::vector<std::size_t> front = sweepFront(walks, rule);
  std::ranges::reverse(front);  // G ascending, D ascending
  double area = 0.0;
  for (std::size_t k = 0; k < front.size(); ++k) {
    const WalkResult& w = walks[front[k]];
    if (w.distance <= 0.0 || w.instability >= rule.referenceInstability) continue;
    const double nextG = k + 1 < front.size()
                             ? std::min(walks[front[k + 1]].instability, rule.referenceInstability)
                             : rule.referenceInstability;
    area += w.distance * (nextG - w.instability);
  }
  return area;
}

std::vector<GenerationHypervolume> hypervolumeByGeneration(const std::vector<WalkRow>& rows,
                                                           const TradeoffRule& rule) {
  std::vector<const WalkRow*> sorted;
  for (const WalkRow& r : rows) sorted.push_back(&r);
  std::ranges::stable_sort(sorted, {}, &WalkRow::generation);
  std::vector<GenerationHypervolume> out;
  std::vector<WalkResult> upTo;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    upTo.push_back(sorted[i]->walk);
    if (i + 1 == sorted.size() || sorted[i + 1]->generation != sorted[i]->generation)
      out.push_back({sorted[i]->generation, tradeoffHypervolume(upTo, rule), sweepFront(upTo, rule).size()});
  }
  return out;
}

}  // namespace leggen

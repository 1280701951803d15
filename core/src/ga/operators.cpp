#include "leggen/ga/operators.h"

#include <algorithm>
#include <cmath>

#include "leggen/common/assert.h"

namespace leggen {

// ---------------------------------------------------------------------------------------------
// Linear scaling
// ---------------------------------------------------------------------------------------------

std::string_view scalingModeName(ScalingMode mode) {
  switch (mode) {
    case ScalingMode::Faithful: return "faithful";
    case ScalingMode::Shift: return "shift";
  }
  return "shift";
}

std::optional<ScalingMode> parseScalingMode(std::string_view name) {
  if (name == "faithful") return ScalingMode::Faithful;
  if (name == "shift") return ScalingMode::Shift;
  return std::nullopt;
}

LinearScaling linearScalingCoefficients(double min, double max, double mean, double multiplier) {
  LEG_DEMAND(multiplier > 1.0, "linear scaling needs a multiplier > 1");
  const double c = multiplier;
  // All scores equal: GAlib tests mean == max; with double round-off the mean of equal values can
  // land a hair off them, so any mean outside (min, max) counts as "all equal" too.
  if (max <= min || mean >= max || mean <= min) return {1.0, 0.0};
  // Goldberg's prescale test: the plain scaling keeps the minimum >= 0.
  if (min > (c * mean - max) / (c - 1.0)) {
    const double delta = max - mean;
    return {(c - 1.0) * mean / delta, mean * (max - c * mean) / delta};
  }
  // Otherwise stretch so that the minimum maps to 0.
  const double delta = mean - min;
  return {mean / delta, -min * mean / delta};
}

std::vector<double> scaleFitness(std::span<const double> raw, ScalingMode mode, double multiplier) {
  LEG_DEMAND(!raw.empty(), "scaleFitness needs at least one score");
  const auto [minIt, maxIt] = std::minmax_element(raw.begin(), raw.end());
  const double rawMin = *minIt;
  std::vector<double> zeros(raw.size(), 0.0);

  // GAlib refuses negative scores: every fitness becomes 0 (selection turns uniform).
  if (rawMin < 0.0 && mode == ScalingMode::Faithful) return zeros;
  // The remedy: shift so that the worst score is 0.
  const double shift = rawMin < 0.0 ? -rawMin : 0.0;

  double sum = 0.0;
  for (double f : raw) sum += f + shift;
  const double mean = sum / static_cast<double>(raw.size());
  const LinearScaling s = linearScalingCoefficients(rawMin + shift, *maxIt + shift, mean, multiplier);
  std::vector<double> scaled;
  scaled.reserve(raw.size());
  for (double f : raw) scaled.push_back(std::max(0.0, s.a * (f + shift) + s.b));
  return scaled;
}

// ---------------------------------------------------------------------------------------------
// Roulette wheel
// ---------------------------------------------------------------------------------------------

RouletteWheel::RouletteWheel(std::span<const double> weights) {
  LEG_DEMAND(!weights.empty(), "a roulette wheel needs at least one slot");
  const auto [minIt, maxIt] = std::minmax_element(weights.begin(), weights.end());
  LEG_DEMAND(*minIt >= 0.0 && std::isfinite(*maxIt), "roulette weights must be finite and >= 0");
  const std::size_t n = weights.size();
  m_cumulative.resize(n);
  // Equal weights (all zero included): equal likelihoods, as GAlib's fitmax == fitmin branch.
  if (*minIt == *maxIt) {
    for (std::size_t i = 0; i < n; ++i) {
      m_cumulative[i] = static_cast<double>(i + 1) / static_cast<double>(n);
    }
    return;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) m_cumulative[i] = (sum += weights[i]);
  for (double& c : m_cumulative) c /= sum;
  m_cumulative.back() = 1.0;
}

std::size_t RouletteWheel::spin(Rng& rng) const {
  const double cutoff = rng.uniform();
  const auto it = std::upper_bound(m_cumulative.begin(), m_cumulative.end(), cutoff);
  const auto index = static_cast<std::size_t>(it - m_cumulative.begin());
  return std::min(index, m_cumulative.size() - 1);
}

double RouletteWheel::probability(std::size_t i) const {
  LEG_DEMAND(i < m_cumulative.size(), "roulette slot out of range");
  return i == 0 ? m_cumulative[0] : m_cumulative[i] - m_cumulative[i - 1];
}

// ---------------------------------------------------------------------------------------------
// Uniform crossover
// ---------------------------------------------------------------------------------------------

void uniformCrossover(const Genes& mom, const Genes& dad, Genes& sister, Genes& brother, Rng& rng) {
  LEG_DEMAND(mom.size() == dad.size(), "crossover parents must have the same length");
  sister.resize(mom.size());
  brother.resize(mom.size());
  for (std::size_t i = 0; i < mom.size(); ++i) {
    const bool fromMom = rng.bernoulli(0.5);
    sister[i] = fromMom ? mom[i] : dad[i];
    brother[i] = fromMom ? dad[i] : mom[i];
  }
}

Genes uniformCrossover(const Genes& mom, const Genes& dad, Rng& rng) {
  LEG_DEMAND(mom.size() == dad.size(), "crossover parents must have the same length");
  Genes child(mom.size());
  for (std::size_t i = 0; i < mom.size(); ++i) child[i] = rng.bernoulli(0.5) ? mom[i] : dad[i];
  return child;
}

// ---------------------------------------------------------------------------------------------
// Gaussian mutation
// ---------------------------------------------------------------------------------------------

MutationPlan mutationPlan(double p, std::size_t length) {
  if (p <= 0.0) return {true, 0};
  // GAlib: float nMut = pmut * (float)length; "for (n = 0; n < nMut; n++)" takes ceil(nMut) steps.
  const float nMut = static_cast<float>(p) * static_cast<float>(length);
  if (nMut < 1.0f) return {true, 0};
  return {false, static_cast<int>(std::ceil(static_cast<double>(nMut)))};
}

namespace {

// One unit-variance Gaussian step, clamped to the gene's bounds (GAMax/GAMin in GAlib).
void gaussianStep(double& gene, const GeneBounds& bounds, Rng& rng) {
  gene = std::clamp(gene + rng.gaussian(), bounds.lo, bounds.hi);
}

}  // namespace

int gaussianMutate(Genes& genes, std::span<const GeneBounds> bounds, double p, Rng& rng) {
  LEG_DEMAND(genes.size() == bounds.size(), "mutation needs one bound per gene");
  LEG_DEMAND(p >= 0.0 && p <= 1.0, "mutation probability must be within [0, 1]");
  if (genes.empty()) return 0;
  const MutationPlan plan = mutationPlan(p, genes.size());
  int steps = 0;
  if (plan.perGeneCoin) {
    if (p <= 0.0) return 0;
    for (std::size_t i = 0; i < genes.size(); ++i) {
      if (!rng.bernoulli(p)) continue;
      gaussianStep(genes[i], bounds[i], rng);
      ++steps;
    }
    return steps;
  }
  for (; steps < plan.steps; ++steps) {
    const auto i = static_cast<std::size_t>(rng.below(genes.size()));
    gaussianStep(genes[i], bounds[i], rng);
  }
  return steps;
}

}  // namespace leggen

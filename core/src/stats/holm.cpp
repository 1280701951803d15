#include "leggen/stats/holm.h"

#include <algorithm>
#include <numeric>

#include "leggen/common/assert.h"

namespace leggen {

std::vector<double> holmAdjust(std::span<const double> pValues) {
  LEG_DEMAND(std::all_of(pValues.begin(), pValues.end(), [](double p) { return p >= 0.0 && p <= 1.0; }),
             "Holm's correction needs p-values in [0, 1]");
  const std::size_t m = pValues.size();

  // Indices of the p-values in ascending order (stable: equal p keep their input order).
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pValues[a] < pValues[b]; });

  // Step down: the k-th smallest (k from 0) is multiplied by m - k; a running maximum keeps the
  // adjusted values monotone, and they are capped at 1.
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    const double scaled = static_cast<double>(m - k) * pValues[order[k]];
    running = std::max(running, std::min(1.0, scaled));
    adjusted[order[k]] = running;
  }
  return adjusted;
}

}  // namespace leggen

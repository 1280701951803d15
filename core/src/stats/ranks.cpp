#include "leggen/stats/ranks.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "leggen/common/assert.h"

namespace leggen {

Ranking rankWithTies(std::span<const double> values) {
  LEG_DEMAND(std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); }),
             "ranking needs finite values");
  // Indices in ascending order of value.
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });

  // Each run of equal values [begin, end) occupies ranks begin+1 .. end: all get their mean.
  Ranking ranking;
  ranking.ranks.resize(values.size());
  std::size_t begin = 0;
  while (begin < order.size()) {
    std::size_t end = begin + 1;
    while (end < order.size() && values[order[end]] == values[order[begin]]) ++end;
    const double midRank = 0.5 * static_cast<double>(begin + 1 + end);
    for (std::size_t k = begin; k < end; ++k) ranking.ranks[order[k]] = midRank;
    const auto t = static_cast<double>(end - begin);
    ranking.tieSum += t * t * t - t;
    begin = end;
  }
  return ranking;
}

}  // namespace leggen

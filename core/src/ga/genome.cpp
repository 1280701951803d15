#include "leggen/ga/genome.h"

#include <cmath>
#include <string>

#include "leggen/common/assert.h"
#include "leggen/common/error.h"
#include "number_text.h"

namespace leggen {

void validateBounds(const std::vector<GeneBounds>& bounds) {
  using detail::numberText;
  std::vector<std::string> problems;
  if (bounds.empty()) problems.emplace_back("bounds: must hold at least one gene, got none");
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const GeneBounds& b = bounds[i];
    // Appended piece by piece: "literal" + std::string&& trips a GCC 12 false -Wrestrict.
    std::string where = "bounds[";
    where += std::to_string(i);
    where += "]: ";
    std::string range = "[";
    range += numberText(b.lo);
    range += ", ";
    range += numberText(b.hi);
    range += "]";
    if (!std::isfinite(b.lo) || !std::isfinite(b.hi)) {
      problems.push_back(where + "must be finite, got " + range);
    } else if (b.lo > b.hi) {
      problems.push_back(where + "lo must be <= hi, got " + range);
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

std::size_t indexOfBest(const std::vector<Individual>& population) {
  LEG_DEMAND(!population.empty(), "indexOfBest needs a non-empty population");
  std::size_t best = 0;
  for (std::size_t i = 1; i < population.size(); ++i) {
    if (population[i].fitness > population[best].fitness) best = i;
  }
  return best;
}

std::size_t indexOfWorst(const std::vector<Individual>& population) {
  LEG_DEMAND(!population.empty(), "indexOfWorst needs a non-empty population");
  std::size_t worst = 0;
  for (std::size_t i = 1; i < population.size(); ++i) {
    if (population[i].fitness <= population[worst].fitness) worst = i;
  }
  return worst;
}

}  // namespace leggen

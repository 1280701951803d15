#include "leggen/run/design_history.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "leggen/common/error.h"

namespace leggen {

std::vector<GenerationDesign> championDesignByGeneration(const std::vector<WalkRow>& rows,
                                                         std::size_t designGenes) {
  std::vector<GenerationDesign> out;
  if (designGenes == 0) return out;
  // In generation order, the log's order within one (as it is written).
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::ranges::stable_sort(order, {}, [&](std::size_t i) { return rows[i].generation; });
  const WalkRow* best = nullptr;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const WalkRow& row = rows[order[k]];
    if (row.genes.size() < designGenes)
      throw InputError("walk log: generation " + std::to_string(row.generation) + ", individual " +
                       std::to_string(row.index) + " has " + std::to_string(row.genes.size()) +
                       " genes, fewer than the run's " + std::to_string(designGenes) + " design genes");
    if (!best || row.walk.fitness > best->walk.fitness) best = &row;
    const bool lastOfGeneration = k + 1 == order.size() || rows[order[k + 1]].generation != row.generation;
    if (lastOfGeneration)
      out.push_back(
          {row.generation,
           std::vector<double>(best->genes.begin(), best->genes.begin() + static_cast<long>(designGenes))});
  }
  return out;
}

}  // namespace leggen

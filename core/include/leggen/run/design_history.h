// How a co-design run's body evolved: the design of its champion so far at each generation of its
// walk log, as the window charts it beside the fitness.
#pragma once

#include <cstddef>
#include <vector>

#include "leggen/run/run_folder.h"

namespace leggen {

/// The design genes (in design-gene order, leggen/control/expressed_genome.h) of the run's
/// champion after `generation`.
struct GenerationDesign {
  int generation = 0;
  std::vector<double> values;

  friend bool operator==(const GenerationDesign&, const GenerationDesign&) = default;
};

/// Per generation in `rows` (ascending), the first `designGenes` genes of the champion among the
/// walks of that generation and the earlier ones: the first walk with the highest F, the rule
/// championOf uses for the run's champion. Empty for no rows or no design genes.
/// @throws InputError when a row has fewer than `designGenes` genes.
std::vector<GenerationDesign> championDesignByGeneration(const std::vector<WalkRow>& rows,
                                                         std::size_t designGenes);

}  // namespace leggen

// Inside the control area: the gait method's own genome layout (no design genes) and the check of
// a genome against a layout.
#pragma once

#include <span>

#include "leggen/control/gait.h"

namespace leggen {

/// The layout of the method's genes for `model` (the method and pattern already allowed).
GenomeLayout methodGenomeLayout(GaitMethod method, GaitPattern pattern, const RobotModel& model,
                                const Params& params);

/// @throws InputError on a genome of the wrong size or with a gene out of bounds.
void checkGenome(const GenomeLayout& layout, std::span<const double> genome);

}  // namespace leggen

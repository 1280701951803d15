#include "leggen/control/expressed_genome.h"

#include <cmath>

#include "control/method_genome.h"
#include "leggen/robot/robot_design.h"

namespace leggen {

std::size_t designGeneCount(const RobotModel& model) { return model.spec().design.ranges.size(); }

ExpressedGenome expressGenome(GaitMethod method, GaitPattern pattern, const RobotModel& model,
                              const Params& params, std::span<const double> genome) {
  checkGenome(genomeLayout(method, pattern, model, params), genome);
  ExpressedGenome out;
  if (!hasDesign(model.spec())) {
    out.gaitGenes.assign(genome.begin(), genome.end());
    return out;
  }
  const std::size_t designGenes = designGeneCount(model);
  out.designed = buildRobotModel(designedRobot(model.spec(), genome.first(designGenes)),
                                 model.name() + " (designed by the genome)");
  const GenomeLayout gait = methodGenomeLayout(method, pattern, *out.designed, params);
  const std::span<const double> gaitPart = genome.subspan(designGenes);
  for (std::size_t i = 0; i < gait.size(); ++i)
    // lerp is exact at 0 and 1 and stays within [lo, hi]: the gene meets the designed bounds.
    out.gaitGenes.push_back(gait[i].unit == "m" ? std::lerp(gait[i].lo, gait[i].hi, gaitPart[i])
                                                : gaitPart[i]);
  return out;
}

}  // namespace leggen

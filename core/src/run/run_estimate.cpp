#include "leggen/run/run_estimate.h"

#include <algorithm>
#include <cmath>

#include "leggen/common/error.h"
#include "leggen/ga/optimizer_settings.h"
#include "leggen/sim/bench.h"

namespace leggen {

double measureWalkCpuSeconds(const WalkSetup& setup) {
  checkParams(setup.params, setup.robotSource);
  const RobotModel model = buildRobotModel(setup.robot, setup.robotSource);
  std::vector<double> genome;
  for (const GeneInfo& gene : genomeLayout(setup.method, setup.pattern, model, setup.params))
    genome.push_back(0.5 * (gene.lo + gene.hi));
  Params probe = setup.params;
  probe.walk.time = std::min({setup.params.walk.time, kProbeSeconds,
                              static_cast<double>(kProbeSteps) * setup.params.physics.timeStep});
  const double start = processCpuSeconds();
  WalkSetup probeSetup = setup;
  probeSetup.params = probe;
  const WalkResult walk = scoreWalk(model, probeSetup, genome);
  const double cpu = processCpuSeconds() - start;
  // A probe that fell at once still measured its steps; at least one step's worth is simulated.
  const double simulated = std::max(walk.simulatedTime, setup.params.physics.timeStep);
  return cpu / simulated * setup.params.walk.time * walksPerGenome(setup);
}

std::int64_t walksAtMost(const WalkSetup& setup) { return evaluationBudget(setup.params.optimizer); }

double estimatedSeconds(std::int64_t walks, double walkCpuSeconds, int workers, int cores) {
  const int parallel = std::max(1, std::min(workers, cores));
  return static_cast<double>(walks) * walkCpuSeconds / parallel;
}

BatchEstimate estimateBatch(const std::vector<BatchRun>& plan,
                            const std::function<double(const WalkSetup&)>& measure) {
  BatchEstimate estimate;
  std::string label;  // the experiment measured last: its seeds share its configuration
  double walkSeconds = 0.0;
  std::string problem;
  for (const BatchRun& run : plan) {
    if (run.label != label) {  // (labels are never empty)
      label = run.label;
      problem = run.error;
      if (problem.empty()) try {
          walkSeconds = measure(run.config.setup);
        } catch (const InputError& e) {
          problem = e.what();
        }
      if (!problem.empty()) estimate.problems.push_back(label + ": " + problem);
    }
    if (!problem.empty()) continue;
    ++estimate.runs;
    estimate.walks += walksAtMost(run.config.setup);
    estimate.cpuSeconds += static_cast<double>(walksAtMost(run.config.setup)) * walkSeconds;
  }
  return estimate;
}

}  // namespace leggen

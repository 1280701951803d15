#include "leggen/run/evaluator.h"

namespace leggen {

SerialEvaluator::SerialEvaluator(const WalkSetup& setup)
    : m_setup(setup), m_model(buildRobotModel(setup.robot, setup.robotSource)) {
  checkParams(m_setup.params, m_setup.robotSource);
  checkWorld(m_setup.world, m_setup.robotSource + " (world)");
}

std::vector<WalkResult> SerialEvaluator::evaluate(const std::vector<std::vector<double>>& genomes,
                                                  const WalkProgress& progress) {
  std::vector<WalkResult> results;
  results.reserve(genomes.size());
  for (const std::vector<double>& genes : genomes) {
    results.push_back(scoreWalk(m_model, m_setup, genes));
    if (progress) progress(results.size() - 1, results.back(), results.size(), genomes.size());
  }
  return results;
}

}  // namespace leggen

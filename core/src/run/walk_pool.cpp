#include "leggen/run/walk_pool.h"

#include "leggen/common/assert.h"
#include "leggen/run/pool_evaluator.h"
#include "run/worker_protocol.h"

namespace leggen {

std::size_t WalkPool::addSetup(const WalkSetup& setup) {
  std::string text = run::encodeSetup(setup);
  if (const auto known = m_idOfText.find(text); known != m_idOfText.end()) return known->second;
  const std::size_t id = m_setups.size();
  m_setups.push_back(std::make_unique<WalkSetup>(setup));
  m_idOfText.emplace(text, id);
  m_setupTexts.push_back(std::move(text));
  return id;
}

FinishedWalk SerialWalkPool::next() {
  LEG_DEMAND(!m_queue.empty(), "next() with no walk submitted");
  const QueuedWalk walk = std::move(m_queue.front());
  m_queue.pop_front();
  const WalkSetup& s = setup(walk.setup);
  std::unique_ptr<RobotModel>& model = m_models[walk.setup];
  if (!model) model = std::make_unique<RobotModel>(buildRobotModel(s.robot, s.robotSource));
  return {walk.ticket, scoreWalk(*model, s, walk.genes)};
}

std::vector<WalkResult> evaluateOnPool(WalkPool& pool, std::size_t setupId,
                                       const std::vector<std::vector<double>>& genomes,
                                       const WalkProgress& progress) {
  const std::size_t total = genomes.size();
  for (std::size_t i = 0; i < total; ++i)
    pool.submit({i, setupId, genomes[i], "genome " + std::to_string(i)});
  std::vector<WalkResult> results(total);
  for (std::size_t done = 1; done <= total; ++done) {
    FinishedWalk walk = pool.next();
    results[walk.ticket] = std::move(walk.result);
    if (progress) progress(walk.ticket, results[walk.ticket], done, total);
  }
  return results;
}

}  // namespace leggen

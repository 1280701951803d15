#include <memory>

#include "leggen/run/evaluator.h"
#include "leggen/run/pool_evaluator.h"
#include "leggen/run/process_walk_pool.h"

namespace leggen {

ProcessPoolEvaluator::ProcessPoolEvaluator(const WalkSetup& setup, std::vector<std::string> command,
                                           int workers, WatchdogLimits limits)
    : m_pool(std::make_unique<ProcessWalkPool>(std::move(command), workers, limits)) {
  m_pool->prepare(m_pool->addSetup(setup));  // a bad setup or worker is reported now
}

ProcessPoolEvaluator::~ProcessPoolEvaluator() = default;

int ProcessPoolEvaluator::parallelism() const { return m_pool->parallelism(); }
void ProcessPoolEvaluator::interrupt() { m_pool->interrupt(); }
void ProcessPoolEvaluator::setInterruptHandler(std::function<void()> handler) {
  m_pool->setInterruptHandler(std::move(handler));
}
std::vector<pid_t> ProcessPoolEvaluator::workerPids() const { return m_pool->workerPids(); }
int ProcessPoolEvaluator::restarts() const { return m_pool->restarts(); }

std::vector<WalkResult> ProcessPoolEvaluator::evaluate(const std::vector<std::vector<double>>& genomes,
                                                       const WalkProgress& progress) {
  return evaluateOnPool(*m_pool, 0, genomes, progress);
}

}  // namespace leggen

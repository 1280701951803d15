// One run's generations walked on a WalkPool (e.g. the ranks of an MPI job): an Evaluator for
// EvolutionRun::step over any pool.
#pragma once

#include "leggen/run/walk_pool.h"

namespace leggen {

/// Walks `genomes` of setup `setupId` on `pool` and returns result i for genome i.
std::vector<WalkResult> evaluateOnPool(WalkPool& pool, std::size_t setupId,
                                       const std::vector<std::vector<double>>& genomes,
                                       const WalkProgress& progress = {});

class PoolEvaluator final : public Evaluator {
 public:
  /// `pool` must outlive the evaluator.
  PoolEvaluator(WalkPool& pool, const WalkSetup& setup) : m_pool(pool), m_setup(pool.addSetup(setup)) {}
  std::vector<WalkResult> evaluate(const std::vector<std::vector<double>>& genomes,
                                   const WalkProgress& progress = {}) override {
    return evaluateOnPool(m_pool, m_setup, genomes, progress);
  }
  int parallelism() const override { return m_pool.parallelism(); }

 private:
  WalkPool& m_pool;
  std::size_t m_setup;
};

}  // namespace leggen

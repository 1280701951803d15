// A pool of walkers fed from one queue: the walks of many runs (each run's setup registered
// once) go in, in any order, and come back one at a time as they finish. The batch scheduler
// (batch_queue.h) keeps one pool busy with the walks of every run in flight; an Evaluator walks
// one run's generation at a time.
//
// The result of a walk never depends on the walker that ran it (every walk builds its own world
// from its setup and genome), so results are the same whatever the pool and its size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "leggen/run/evaluator.h"

namespace leggen {

/// A walk to make: which registered setup, which genome, and a ticket the caller picks to know
/// the result again.
struct QueuedWalk {
  std::uint64_t ticket = 0;
  std::size_t setup = 0;  ///< an id from WalkPool::addSetup
  std::vector<double> genes;
  std::string what;  ///< names the walk in messages, e.g. "angles/seed-1 genome 7"
};

struct FinishedWalk {
  std::uint64_t ticket = 0;
  WalkResult result;
  double cpuSeconds = -1.0;  ///< the walker's CPU time for the walk, where the pool measures it
};

class WalkPool {
 public:
  virtual ~WalkPool() = default;

  /// Registers what the walks of a run share; returns its id. A setup equal (as the worker
  /// protocol writes it) to one registered before gets that one's id, so a batch of 120 runs of
  /// 12 experiments sends 12 setups to each walker at most.
  std::size_t addSetup(const WalkSetup& setup);
  const WalkSetup& setup(std::size_t id) const { return *m_setups.at(id); }
  /// The setup as the worker protocol writes it (what travels to a walker once).
  const std::string& setupText(std::size_t id) const { return m_setupTexts.at(id); }
  std::size_t setupCount() const { return m_setups.size(); }

  /// Walks that can run at once.
  virtual int parallelism() const = 0;
  /// Queues a walk; a free walker takes it (first queued, first taken).
  virtual void submit(QueuedWalk walk) = 0;
  /// Blocks until one of the submitted walks has finished and returns it (in the order they
  /// finish). A walk that could not be run (its walker died or hung) comes back as
  /// WalkOutcome::Crashed with the failure fitness and the reason. Precondition: unfinished() > 0.
  virtual FinishedWalk next() = 0;
  /// Submitted walks not yet returned by next().
  virtual std::size_t unfinished() const = 0;
  /// Submitted walks that no walker has taken yet.
  virtual std::size_t waiting() const = 0;

 private:
  std::vector<std::unique_ptr<WalkSetup>> m_setups;
  std::vector<std::string> m_setupTexts;
  std::map<std::string, std::size_t> m_idOfText;
};

/// Walks in the calling thread, one per next() (tests, and a single process with no walkers).
class SerialWalkPool final : public WalkPool {
 public:
  int parallelism() const override { return 1; }
  void submit(QueuedWalk walk) override { m_queue.push_back(std::move(walk)); }
  FinishedWalk next() override;
  std::size_t unfinished() const override { return m_queue.size(); }
  std::size_t waiting() const override { return m_queue.size(); }

 private:
  std::deque<QueuedWalk> m_queue;
  std::map<std::size_t, std::unique_ptr<RobotModel>> m_models;  // per setup id, built once
};

}  // namespace leggen

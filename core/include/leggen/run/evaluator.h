// Evaluators walk batches of genomes for the optimizers.
//
// The result of a batch never depends on how it was evaluated: every walk builds its own world
// from the same model, parameters and genome, and results are returned in the order of the
// genomes. Evaluators differ only in where the walks run:
//  - SerialEvaluator: in the calling thread (tests, tiny runs);
//  - ProcessPoolEvaluator: in worker processes (`leggen-cli worker`), one walk at a time each, so
//    a crash inside ODE costs one walk and ODE's process-wide random seed cannot interfere.
#pragma once

#include <sys/types.h>

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "leggen/control/gait.h"
#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"
#include "leggen/sim/perturbed_walk.h"
#include "leggen/sim/walk.h"

namespace leggen {

/// What every walk of a run shares.
struct WalkSetup {
  RobotSpec robot;
  std::string robotSource;  ///< for messages
  Params params;
  GaitMethod method = GaitMethod::Angles;
  GaitPattern pattern = GaitPattern::Trot;
  WorldSpec world{};  ///< the ground walked on (docs/world-file.md); flat by default
  /// Set: every walk is on this one drawn world of the world's perturbation set (robustness
  /// trials); unset: genomes are scored as scoreGenome says.
  std::optional<PerturbationTrial> trial{};
};

/// Walk options that walk on the setup's world (it must outlive them).
inline WalkOptions worldOptions(const WalkSetup& setup) {
  WalkOptions options;
  options.world = &setup.world;
  return options;
}

/// The score of `genes` under `setup` (scoreGenome on the setup's world and trial); what every
/// evaluator and walker runs. `model` is the setup's robot, built.
inline WalkResult scoreWalk(const RobotModel& model, const WalkSetup& setup, std::span<const double> genes) {
  return scoreGenome(model, setup.params, setup.method, setup.pattern, genes, worldOptions(setup),
                     setup.trial ? &*setup.trial : nullptr);
}

/// The walks one genome costs under `setup`.
inline int walksPerGenome(const WalkSetup& setup) {
  return walksPerGenome(setup.params, &setup.world, setup.trial ? &*setup.trial : nullptr);
}

/// Called after each walk of a batch finishes (in any order): the genome's index in the batch,
/// its result, and the number of walks finished so far.
using WalkProgress =
    std::function<void(std::size_t index, const WalkResult& result, std::size_t done, std::size_t total)>;

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  /// Walks every genome; result i belongs to genome i. A walk that cannot be run (its worker
  /// died) gets WalkOutcome::Crashed with the failure fitness and the reason.
  virtual std::vector<WalkResult> evaluate(const std::vector<std::vector<double>>& genomes,
                                           const WalkProgress& progress = {}) = 0;
  /// Number of walks that can run at once.
  virtual int parallelism() const = 0;
};

class SerialEvaluator final : public Evaluator {
 public:
  /// @throws InputError if the setup is invalid.
  explicit SerialEvaluator(const WalkSetup& setup);
  std::vector<WalkResult> evaluate(const std::vector<std::vector<double>>& genomes,
                                   const WalkProgress& progress = {}) override;
  int parallelism() const override { return 1; }

 private:
  WalkSetup m_setup;
  RobotModel m_model;
};

class ProcessWalkPool;  // process_walk_pool.h: the workers, shared with the batch queue

/// When a walk worker counts as hung (ProcessPoolEvaluator kills it; the walk is crashed). By
/// CPU time, never wall-clock time, so a loaded or niced machine never makes a walk look hung.
struct WatchdogLimits {
  /// A worker with no CPU time for this long (wall-clock seconds) during a walk is stalled.
  double stallSeconds = 60.0;
  /// A walk may take this many times its expected CPU time, plus the floor, before it is hung.
  double costFactor = 20.0;
  double floorSeconds = 10.0;
  /// The expected cost: CPU seconds per simulated second, 1 ms per 10 ms physics step (7 to 18
  /// times what the paper robots cost, docs/benchmark.md), or what the walks measured if more.
  double assumedCostPerSimulatedSecond = 0.1;
};

class ProcessPoolEvaluator final : public Evaluator {
 public:
  /// Starts `workers` (>= 1) processes running `command` (argv, e.g. {"/path/leggen-cli",
  /// "worker"}) and sends each the setup. @throws std::runtime_error if a process cannot start.
  ProcessPoolEvaluator(const WalkSetup& setup, std::vector<std::string> command, int workers,
                       WatchdogLimits limits = {});
  ~ProcessPoolEvaluator() override;
  ProcessPoolEvaluator(const ProcessPoolEvaluator&) = delete;
  ProcessPoolEvaluator& operator=(const ProcessPoolEvaluator&) = delete;

  std::vector<WalkResult> evaluate(const std::vector<std::vector<double>>& genomes,
                                   const WalkProgress& progress = {}) override;
  int parallelism() const override;

  /// Thread-safe: makes the evaluate() in progress (or the next one) call the interrupt handler
  /// in its own thread at once, without waiting for a walk to finish. The handler may throw to
  /// abandon the walks in progress; the pool is then to be destroyed, which ends them. Without a
  /// handler, or if it returns, the walks go on and the results are as without interrupt().
  void interrupt();
  void setInterruptHandler(std::function<void()> handler);

  /// Process ids of the workers (for tests that kill one); restarted workers get new ids. A
  /// worker that hangs (WatchdogLimits) is killed, its walk scored as crashed with the reason.
  std::vector<pid_t> workerPids() const;
  /// Workers restarted after dying, since the pool started.
  int restarts() const;

 private:
  std::unique_ptr<ProcessWalkPool> m_pool;  // with this run's setup as its only one (id 0)
};

/// The worker side (worker_protocol.h): answers each setup line with "ready" (keeping the setup
/// under its id) and each walk line with one result line, until end of input. Returns the
/// process exit status.
int runWorkerLoop(int inFd, int outFd);

}  // namespace leggen

// Walkers as worker processes (`leggen-cli worker`) on this machine, one walk at a time each,
// so a crash inside ODE costs one walk and ODE's process-wide random seed cannot interfere. A
// worker is sent a setup the first time it walks for it, and keeps it (worker_protocol.h).
#pragma once

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "leggen/run/walk_pool.h"

namespace leggen {

namespace run {
class WalkWatchdog;  // src/run/walk_watchdog.h
}

class ProcessWalkPool final : public WalkPool {
 public:
  /// Starts `workers` (>= 1) processes running `command` (argv, e.g. {"/path/leggen-cli",
  /// "worker"}). @throws std::runtime_error if a process cannot be started.
  ProcessWalkPool(std::vector<std::string> command, int workers, WatchdogLimits limits = {});
  ~ProcessWalkPool() override;
  ProcessWalkPool(const ProcessWalkPool&) = delete;
  ProcessWalkPool& operator=(const ProcessWalkPool&) = delete;

  int parallelism() const override { return static_cast<int>(m_workers.size()); }
  void submit(QueuedWalk walk) override;
  FinishedWalk next() override;
  std::size_t unfinished() const override { return m_unfinished; }
  std::size_t waiting() const override { return m_queue.size(); }

  /// Sends setup `id` to every worker now, so that a worker that cannot start or a setup it
  /// refuses is reported here rather than at the first walk.
  /// @throws std::runtime_error if a worker does not start, InputError if it refuses the setup.
  void prepare(std::size_t id);

  /// Thread-safe: makes the next() in progress (or the next one) call the interrupt handler in
  /// its own thread at once, without waiting for a walk to finish. The handler may throw to
  /// abandon the walks in progress; the pool is then to be destroyed, which ends them.
  void interrupt();
  void setInterruptHandler(std::function<void()> handler) { m_onInterrupt = std::move(handler); }

  /// Process ids of the workers; restarted workers get new ids.
  std::vector<pid_t> workerPids() const;
  /// Workers restarted after dying (or being killed as hung), since the pool started.
  int restarts() const { return m_restarts; }

 private:
  struct Worker {
    pid_t pid = -1;
    int toWorker = -1;               // its stdin
    int fromWorker = -1;             // its stdout
    std::string pending;             // bytes read, not yet a whole line
    std::vector<bool> knows;         // setup ids it has been sent
    std::optional<QueuedWalk> walk;  // the walk it is on
  };
  void start(Worker& w);
  void stop(Worker& w);
  void sendSetup(Worker& w, std::size_t id);
  void dispatch(std::size_t w);
  void walkEnded(std::size_t w, WalkResult result, double cpuSeconds);
  void workerEnded(std::size_t w, const std::string& reason);
  void waitForWorkers();

  std::vector<std::string> m_command;
  std::vector<Worker> m_workers;
  std::vector<run::WalkWatchdog> m_watchdogs;  // one per worker
  std::deque<QueuedWalk> m_queue;              // submitted, not yet taken
  std::deque<FinishedWalk> m_finished;         // finished, not yet returned by next()
  std::size_t m_unfinished = 0;
  int m_restarts = 0;
  double m_lastLook = 0.0;  // monotonic s, when the workers were last looked at
  int m_interruptFd = -1;   // an eventfd: interrupt() writes, next() polls it with the workers
  std::function<void()> m_onInterrupt;
};

}  // namespace leggen

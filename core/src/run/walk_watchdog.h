// Tells a walk worker that has hung from one that is merely slow, by the CPU time it spends: a
// worker that gets no CPU time for a while is stopped or blocked; one that spends far more CPU
// time on a walk than the walk's expected cost is looping. Wall-clock time is not used, so a
// loaded or niced machine never makes a walk look hung (a false verdict would change results).
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>

#include "leggen/run/evaluator.h"

namespace leggen::run {

/// One worker's current walk. Times are in seconds; `now` is a monotonic clock.
class WalkWatchdog {
 public:
  WalkWatchdog(double walkTime, WatchdogLimits limits = {});

  /// The walks to come last `walkTime` simulated seconds (a worker may walk for several runs).
  void setWalkTime(double walkTime) { m_walkTime = walkTime; }
  /// The worker `pid` began a walk at `now`.
  void started(pid_t pid, double now);
  /// Why the walk in progress counts as hung, if it does.
  std::optional<std::string> check(double now);
  /// The process watching was itself not running until `now` (stopped with its workers, as
  /// Ctrl+Z stops a terminal's job, or the machine slept): that time is not the worker's stall.
  void excuse(double now) { m_lastProgress = now; }
  /// The walk ended after `simulatedTime` seconds of simulated time: its cost per simulated
  /// second raises the expected cost of the walks to come (never lowers it).
  /// Returns the walk's CPU seconds (negative if unknown).
  double finished(double simulatedTime);

  /// The CPU seconds a whole walk may take before it is hung.
  double cpuBudget() const;

 private:
  double cpuSeconds() const;  // the worker's CPU time so far, or a negative value if unknown

  double m_walkTime;
  WatchdogLimits m_limits;
  double m_costPerSimulatedSecond;
  pid_t m_pid = -1;
  double m_cpuAtStart = 0.0;
  double m_lastCpu = 0.0;
  double m_lastProgress = 0.0;  // `now` when the worker's CPU time last moved
};

}  // namespace leggen::run

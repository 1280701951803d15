// What a run or a batch will cost before it starts: how many walks at most, and about how long.
// One walk's cost is measured, not guessed: a short probe walk of the robot with the run's
// parameters (a genome in the middle of every gene's range), timed in CPU seconds, scaled to the
// whole walk time. A walk that falls ends early, so the figures are upper bounds.
#pragma once

#include <cstdint>
#include <functional>

#include <string>
#include <vector>

#include "leggen/run/batch.h"
#include "leggen/run/evaluator.h"

namespace leggen {

/// The probe walks at most this long (simulated seconds) and this many physics steps, so that
/// measuring stays in the milliseconds even at a fine time step.
constexpr double kProbeSeconds = 1.0;
constexpr long kProbeSteps = 500;

/// CPU seconds that one whole walk of `setup` takes at most (a genome's walks, on a world drawn
/// K times), measured on a probe walk.
/// Not thread-safe against other walks in the same process (ODE's random seed is process-wide):
/// call it only while this process walks nothing else. @throws InputError on a bad setup.
double measureWalkCpuSeconds(const WalkSetup& setup);

/// Walks a run of `setup` takes at most: its evaluation budget.
std::int64_t walksAtMost(const WalkSetup& setup);

/// Wall-clock seconds for `walks` walks of `walkCpuSeconds` each on `workers` worker processes
/// when the machine has `cores` cores: workers beyond the cores share them.
double estimatedSeconds(std::int64_t walks, double walkCpuSeconds, int workers, int cores);

/// What a batch's plan will cost: runs that can start, walks at most, CPU seconds at most (each
/// experiment's walk measured once), and why the others cannot start ("label: reason").
struct BatchEstimate {
  std::size_t runs = 0;  ///< runs that can start
  std::int64_t walks = 0;
  double cpuSeconds = 0.0;
  std::vector<std::string> problems;  ///< one per experiment that cannot start
};
/// `measure` gives one walk's CPU seconds for a setup (measureWalkCpuSeconds, or a cache of it).
BatchEstimate estimateBatch(const std::vector<BatchRun>& plan,
                            const std::function<double(const WalkSetup&)>& measure = measureWalkCpuSeconds);

}  // namespace leggen

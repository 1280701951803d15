// The batch as one unit of scheduling: every run of the batch that has started and not finished
// puts the pending walks of its current generation into one queue (a WalkPool); a free walker
// takes the next walk, whichever run it belongs to; a run records its generation and breeds the
// next as soon as its own walks are in. The barrier of one run (waiting for its slowest walk)
// no longer idles the walkers: other runs' walks fill the gap.
//
// The run folders are byte for byte those of runBatch (one run after another), apart from the
// elapsed seconds: each run's optimizer still gets its scores in index order, and its reference
// check walks through the same queue at the same steps. Interrupted at any moment, the batch
// run again on the same folder resumes every run from its checkpoint and ends identical.
//
// Runs are started in the plan's order, each when the queue holds fewer waiting walks than the
// pool has walkers, so just enough runs are in flight to keep every walker busy (a handful on
// a workstation, about walkers ÷ generation size + 2 on a cluster): memory and open files stay
// small (core/DESIGN.md says how small), and a killed batch leaves few runs half done.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "leggen/run/batch.h"
#include "leggen/run/walk_pool.h"

namespace leggen {

/// Progress of a queued batch; every callback names the run by its index in the plan.
struct BatchQueueProgress {
  /// A run enters the queue (or is found finished before, or cannot start).
  std::function<void(std::size_t index, const BatchRun& run, bool alreadyFinished)> onRunStart;
  /// A run is done (error empty) or failed.
  std::function<void(std::size_t index, const BatchRun& run, const std::string& error)> onRunEnd;
  std::function<void(std::size_t index, const WalkDone& walk)> onWalk;
  /// With onWalk: the walk's CPU seconds as its walker measured them (local worker processes;
  /// negative where the pool does not measure them), for the queue model of docs/cluster.md.
  std::function<void(std::size_t index, const WalkDone& walk, double cpuSeconds)> onWalkCost;
  std::function<void(std::size_t index, const GenerationDone& generation)> onGeneration;
  std::function<void(std::size_t index, const std::vector<double>& timeSteps)> onReferenceCheckStart;
};

/// Runs (or continues) every run of the plan through one queue of walks on `pool`. Writes
/// DIR/batch.json first. Returns the number of runs that failed.
int runBatchQueued(const ExperimentSet& set, const std::vector<BatchRun>& plan, const std::string& dir,
                   WalkPool& pool, const BatchQueueProgress& progress = {});

}  // namespace leggen

// A batch: every experiment of an experiment set × every seed, one run folder each
// (DIR/<label>/seed-<n>/, the same contents as a single run), plus DIR/batch.json, the set as
// it was run. Running a batch again on the same DIR skips finished runs, resumes an interrupted
// one and ends with the same results as an uninterrupted batch. A run that cannot start (a bad
// robot or parameter file, an impossible method and pattern) is reported and the others go on.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "leggen/run/evolution_run.h"
#include "leggen/run/experiment_set.h"
#include "leggen/run/folder_lock.h"

namespace leggen {

struct BatchRun {
  std::string label;
  std::uint64_t seed = 0;
  std::string dir;
  RunConfig config;   ///< valid only when error is empty
  std::string error;  ///< why this run cannot start
};

/// Every run of the set, in order (experiments, then seeds), with its configuration worked out:
/// the set's parameters, its shared overrides, `extraOverrides` (e.g. from --set), then the
/// experiment's own. Problems are recorded per run, never thrown.
std::vector<BatchRun> planBatch(const ExperimentSet& set, const std::string& dir,
                                const std::vector<std::string>& extraOverrides);

/// Called around each run: before (index, run) and after it finished or failed.
struct BatchProgress {
  std::function<void(std::size_t index, const BatchRun& run, bool alreadyFinished)> onRunStart;
  std::function<void(std::size_t index, const BatchRun& run, const std::string& error)> onRunEnd;
  RunProgress run;  ///< progress inside each run
};

/// Makes the evaluator for one run's setup (worker processes in the CLI, serial in tests).
using EvaluatorFactory = std::function<std::unique_ptr<Evaluator>(const WalkSetup&)>;

/// Creates the batch folder, holds it (one batch writes a batch folder at a time) and writes
/// DIR/batch.json. @throws InputError if the folder cannot be made or is held.
std::unique_ptr<FolderLock> holdBatchFolder(const ExperimentSet& set, const std::string& dir);

/// Runs (or continues) every run of the plan, one after another (batch_queue.h runs them
/// together through one queue of walks, with the same results). Writes DIR/batch.json first. Returns the
/// number of runs that failed.
int runBatch(const ExperimentSet& set, const std::vector<BatchRun>& plan, const std::string& dir,
             const EvaluatorFactory& makeEvaluator, const BatchProgress& progress = {});

}  // namespace leggen

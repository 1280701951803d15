#include <sys/resource.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "cli/cluster.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/setup.h"
#include "cli/worker_pool.h"
#include "leggen/common/error.h"
#include "leggen/run/batch.h"
#include "leggen/run/batch_queue.h"
#include "leggen/run/pool_evaluator.h"
#include "leggen/run/process_walk_pool.h"
#include "leggen/run/seed_list.h"

namespace leggen::cli {

namespace {

using RunName = std::function<std::string(std::size_t, const BatchRun&)>;

// All runs through one queue of walks on `workers` worker processes.
int runQueued(const ExperimentSet& set, const std::vector<BatchRun>& plan, const std::string& dir,
              int workers, ProgressDisplay& display, const RunName& runName, const std::string& costFile) {
  // --walk-costs: one row per walk, for the queue model of docs/cluster.md.
  std::FILE* costs = nullptr;
  if (!costFile.empty()) {
    costs = std::fopen(costFile.c_str(), "w");
    if (!costs) throw InputError(costFile + ": cannot write the walk costs: " + std::strerror(errno));
    std::fprintf(costs, "label,seed,generation,index,outcome,simulated_s,cpu_s\n");
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> closeCosts(
      costs, [](std::FILE* f) { return f ? std::fclose(f) : 0; });
  // The walkers: the other ranks of an MPI job, or worker processes here.
  std::unique_ptr<ProcessWalkPool> local;
  WalkPool* cluster = clusterWalkPool();
  if (!cluster) local = std::make_unique<ProcessWalkPool>(workerArgv(), workers);
  WalkPool& pool = cluster ? *cluster : *local;
  std::map<std::size_t, long> walksOfRun;  // evaluations recorded so far, of each run in flight
  long walksOfEndedRuns = 0;
  std::size_t inFlight = 0;
  const auto showDone = [&] {
    long done = walksOfEndedRuns;
    for (const auto& [run, walks] : walksOfRun) done += walks;
    display.setDone(done);
  };
  BatchQueueProgress progress;
  progress.onRunStart = [&](std::size_t i, const BatchRun& run, bool finished) {
    if (finished) display.note(runName(i, run) + ": finished before, skipped");
    if (run.error.empty() && !finished) {
      walksOfRun[i] = 0;
      ++inFlight;
    }
    display.setLabel(std::to_string(inFlight) + " run" + (inFlight == 1 ? "" : "s") + " in flight");
  };
  progress.onWalk = [&](std::size_t, const WalkDone& w) { display.walk(w.generation, w.done, w.total); };
  if (costs)
    progress.onWalkCost = [&](std::size_t i, const WalkDone& w, double cpuSeconds) {
      std::fprintf(costs, "%s,%llu,%d,%zu,%s,%.17g,%.6f\n", plan[i].label.c_str(),
                   static_cast<unsigned long long>(plan[i].seed), w.generation, w.index,
                   toString(w.walk.outcome).c_str(), w.walk.simulatedTime, cpuSeconds);
    };

  progress.onGeneration = [&](std::size_t i, const GenerationDone& g) {
    walksOfRun[i] = static_cast<long>(g.stats.evaluations);
    showDone();
  };
  progress.onReferenceCheckStart = [&](std::size_t i, const std::vector<double>& steps) {
    display.note(runName(i, plan[i]) + ": " + referenceCheckNote(steps));
  };
  progress.onRunEnd = [&](std::size_t i, const BatchRun& run, const std::string& error) {
    if (run.error.empty())
      walksOfEndedRuns += static_cast<long>(evaluationBudget(run.config.setup.params.optimizer));
    if (walksOfRun.erase(i) > 0) {
      --inFlight;
      display.note(error.empty() ? runName(i, run) + ": done (" + run.dir + ")"
                                 : runName(i, run) + ": FAILED: " + error);
    } else if (!error.empty()) {
      display.note(runName(i, run) + ": FAILED: " + error);
    }
    showDone();
  };
  const int failed = runBatchQueued(set, plan, dir, pool, progress);
  if (local && local->restarts() > 0)
    std::printf(
        "%d walk worker%s died and were restarted; their walks are scored as failed "
        "(see individuals.csv, outcome 'crashed')\n",
        local->restarts(), local->restarts() == 1 ? "" : "s");
  return failed;
}

// One run after another, each with its own worker processes and a barrier every generation.
int runSequentially(const ExperimentSet& set, const std::vector<BatchRun>& plan, const std::string& dir,
                    int workers, ProgressDisplay& display) {
  long walksBeforeRun = 0, runWalks = 0;
  bool skipped = false;  // the current run was finished before
  BatchProgress progress;
  progress.onRunStart = [&](std::size_t i, const BatchRun& run, bool finished) {
    skipped = finished;
    display.setLabel("run " + std::to_string(i + 1) + "/" + std::to_string(plan.size()) + " " + run.label +
                     " seed " + std::to_string(run.seed));
    if (finished)
      display.note("run " + std::to_string(i + 1) + "/" + std::to_string(plan.size()) + " " + run.label +
                   " seed " + std::to_string(run.seed) + ": finished before, skipped");
  };
  progress.run.onWalk = [&](const WalkDone& w) { display.walk(w.generation, w.done, w.total); };
  progress.run.onGeneration = [&](const GenerationDone& g) {
    runWalks = static_cast<long>(g.stats.evaluations);
    display.setDone(walksBeforeRun + runWalks);
  };
  progress.run.onReferenceCheckStart = [&](const std::vector<double>& steps) {
    display.note(referenceCheckNote(steps));
  };
  progress.onRunEnd = [&](std::size_t i, const BatchRun& run, const std::string& error) {
    if (run.error.empty())
      walksBeforeRun += static_cast<long>(evaluationBudget(run.config.setup.params.optimizer));
    runWalks = 0;
    display.setDone(walksBeforeRun);
    const std::string name = "run " + std::to_string(i + 1) + "/" + std::to_string(plan.size()) + " " +
                             run.label + " seed " + std::to_string(run.seed);
    if (!skipped || !error.empty())
      display.note(error.empty() ? name + ": done (" + run.dir + ")" : name + ": FAILED: " + error);
  };
  return runBatch(
      set, plan, dir,
      [&](const WalkSetup& setup) -> std::unique_ptr<Evaluator> {
        if (WalkPool* cluster = clusterWalkPool()) return std::make_unique<PoolEvaluator>(*cluster, setup);
        return std::make_unique<ProcessPoolEvaluator>(setup, workerArgv(), workers);
      },
      progress);
}

}  // namespace

int batchCommand(const Args& rawArgs) {
  ArgParser parser("batch", "FILE --out DIR [--seeds N|LIST] [--workers N] [--set KEY=VALUE ...]",
                   "Runs every experiment of an experiment-set file (e.g. experiments/paper.json)\n"
                   "with every seed, one run folder each under DIR/<label>/seed-<n>, then writes\n"
                   "the report (summary.csv, summary.md, figures/). Run it again on the same DIR to\n"
                   "continue: finished runs are skipped, interrupted ones resume exactly. The runs\n"
                   "share one queue of walks: free workers take the next walk of any run.");
  parser.positional("FILE", "The experiment-set file.");
  parser.option("out", "DIR", "Batch folder (required).");
  parser.option("seeds", "N|LIST",
                "Seeds instead of the file's: N is seeds 1..N; a list names them, e.g. 3,7,11-15.");
  parser.option("workers", "N", "Walk worker processes (default: all cores).");
  parser.option("set", "KEY=VALUE", "Override a parameter of every experiment, e.g. walk.time=10.", true);
  parser.option("world", "FILE",
                "World file for every experiment instead of the set's (docs/world-file.md), or the\n"
                "name of one that comes with the program (rough_1cm, slope_up_5, ...).");
  parser.flag("no-report", "Do not write the report at the end.");
  parser.option("walk-costs", "FILE",
                "Write each walk's CPU seconds (as its worker measured them) to FILE, a CSV (for\n"
                "the queue model of docs/cluster.md; not with MPI or --sequential).");
  parser.flag("sequential",
              "Run the runs one after another, each with its own workers (the former way; the\n"
              "same results, slower: for comparison).");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  if (!args.has("out")) throw InputError("--out: required (the batch folder)");
  ExperimentSet set = loadExperimentSet(args.positional().at(0));
  std::vector<std::uint64_t> seeds;
  if (args.has("seeds")) try {
      seeds = parseSeedList(args.value("seeds"));
    } catch (const InputError& e) {
      throw InputError(std::string("--") + e.what());
    }
  // The seeds and overrides become part of the set, so batch.json records what was run; a bad
  // key or value stops here, before anything runs.
  adjustExperimentSet(set, seeds, args.all("set"));
  if (args.has("world")) {
    set.world = std::filesystem::absolute(worldArgument(args.value("world"))).lexically_normal().string();
    for (ExperimentSpec& e : set.experiments) e.world.clear();
    readWorldSpec(set.world);  // a bad world file stops here, before anything runs
  }
  const std::string dir = args.value("out");
  const int workers = workerCountFrom(args);
  const std::vector<BatchRun> plan = planBatch(set, dir, {});

  long budget = 0;
  for (const BatchRun& run : plan)
    if (run.error.empty()) budget += static_cast<long>(evaluationBudget(run.config.setup.params.optimizer));
  std::fprintf(stderr, "Batch %s: %zu experiments × %zu seeds = %zu runs, up to %ld walks, %s -> %s\n",
               set.source.c_str(), set.experiments.size(), set.seeds.size(), plan.size(), budget,
               walkersDescription(workers).c_str(), dir.c_str());
  ProgressDisplay display(budget, 0);
  const auto runName = [&](std::size_t i, const BatchRun& run) {
    return "run " + std::to_string(i + 1) + "/" + std::to_string(plan.size()) + " " + run.label + " seed " +
           std::to_string(run.seed);
  };
  const int failed = args.has("sequential")
                         ? runSequentially(set, plan, dir, workers, display)
                         : runQueued(set, plan, dir, workers, display, runName,
                                     args.has("walk-costs") ? args.value("walk-costs") : "");
  // What coordinating cost this process (walks run elsewhere; with --sequential it also walks
  // the reference checks): for docs/cluster.md's figures.
  rusage self{};
  ::getrusage(RUSAGE_SELF, &self);
  const double cpu = static_cast<double>(self.ru_utime.tv_sec + self.ru_stime.tv_sec) +
                     1e-6 * static_cast<double>(self.ru_utime.tv_usec + self.ru_stime.tv_usec);
  std::fprintf(stderr, "Coordinator: %.2f s of CPU; %.1f walks/s\n", cpu, display.walksPerSecond());
  display.finish();
  std::printf("Batch folder: %s (%zu runs, %d failed)\n", dir.c_str(), plan.size(), failed);
  int status = failed > 0 ? 1 : 0;
  if (!args.has("no-report")) {
    const int reportStatus = reportCommand({dir});
    if (reportStatus != 0) status = reportStatus;
  }
  return status;
}

}  // namespace leggen::cli

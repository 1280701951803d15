#include "leggen/run/batch.h"

#include <filesystem>

#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"
#include "leggen/run/folder_lock.h"

namespace leggen {

namespace fs = std::filesystem;

std::vector<BatchRun> planBatch(const ExperimentSet& set, const std::string& dir,
                                const std::vector<std::string>& extraOverrides) {
  std::vector<BatchRun> plan;
  for (const ExperimentSpec& e : set.experiments) {
    // Work out the experiment's configuration once; every seed shares it.
    RunConfig config;
    std::string error;
    try {
      const RobotModel robot = loadRobot(e.robot);
      config.setup.robot = robot.spec();
      config.setup.robotSource = e.robot;
      config.setup.params = set.params.empty() ? defaultParams() : loadParams(set.params);
      for (const auto* list : {&set.overrides, &extraOverrides, &e.overrides})
        for (const std::string& assignment : *list) applyOverride(config.setup.params, assignment);
      checkParams(config.setup.params, set.source + ": experiment " + e.label);
      config.setup.method = e.method;
      config.setup.pattern = e.pattern;
      if (const std::string& world = e.world.empty() ? set.world : e.world; !world.empty())
        config.setup.world = readWorldSpec(world);
      genomeLayout(e.method, e.pattern, robot, config.setup.params);  // the combination is possible
    } catch (const InputError& problem) {
      error = problem.what();
    }
    for (std::uint64_t seed : set.seeds) {
      BatchRun run{e.label, seed, (fs::path(dir) / e.label / ("seed-" + std::to_string(seed))).string(),
                   config, error};
      run.config.seed = seed;
      plan.push_back(std::move(run));
    }
  }
  return plan;
}

std::unique_ptr<FolderLock> holdBatchFolder(const ExperimentSet& set, const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw InputError(dir + ": cannot create the batch folder: " + error.message());
  auto lock = std::make_unique<FolderLock>(dir);  // one batch writes a batch folder at a time
  writeFileAtomically((fs::path(dir) / "batch.json").string(), experimentSetToJsonText(set));
  return lock;
}

int runBatch(const ExperimentSet& set, const std::vector<BatchRun>& plan, const std::string& dir,
             const EvaluatorFactory& makeEvaluator, const BatchProgress& progress) {
  const auto batchLock = holdBatchFolder(set, dir);
  int failed = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const BatchRun& run = plan[i];
    std::string problem = run.error;
    if (problem.empty()) {
      try {
        // A folder with a run in it is continued (or skipped when finished); otherwise started.
        const bool exists = fs::exists(fs::path(run.dir) / run_files::kConfig);
        std::unique_ptr<EvolutionRun> evolution =
            exists ? EvolutionRun::open(run.dir) : EvolutionRun::create(run.dir, run.config);
        if (progress.onRunStart) progress.onRunStart(i, run, evolution->finished());
        if (!evolution->finished()) {
          std::unique_ptr<Evaluator> evaluator = makeEvaluator(evolution->config().setup);
          evolution->run(*evaluator, progress.run);
        }
      } catch (const std::exception& e) {
        problem = e.what();
      }
    } else if (progress.onRunStart) {
      progress.onRunStart(i, run, false);
    }
    if (!problem.empty()) ++failed;
    if (progress.onRunEnd) progress.onRunEnd(i, run, problem);
  }
  return failed;
}

}  // namespace leggen

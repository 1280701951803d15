#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli/cluster.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "cli/setup.h"
#include "cli/worker_pool.h"
#include "leggen/common/error.h"
#include "leggen/robot/robot_design.h"
#include "leggen/run/evolution_run.h"
#include "leggen/run/pool_evaluator.h"
#include "leggen/run/reference_check.h"
#include "leggen/run/run_folder.h"

namespace leggen::cli {
namespace {

// The champion's figures, its reference check (if made) and where the run folder is.
void printChampion(const EvolutionRun& run) {
  const Champion& c = *run.champion();
  std::printf("Champion (generation %d, individual %zu): F %+.6f  D %+.4f m  G %.4f rad/s  B %.3f\n",
              c.generation, c.index, c.walk.fitness, c.walk.distance, c.walk.instability, c.walk.contacts);
  if (const auto& ref = run.reference())
    std::printf(
        "  at the reference step %g s: F %+.6f  D %+.4f m  G %.4f rad/s  B %.3f "
        "(gap in D %.1f%%)\n",
        ref->reference().timeStep, ref->reference().result.fitness, ref->reference().result.distance,
        ref->reference().result.instability, ref->reference().result.contacts,
        100.0 * referenceGap(c.walk.distance, ref->reference().result.distance));
  std::printf("Run folder: %s\n  replay the champion: leggen-cli replay %s/champion.json\n",
              run.dir().c_str(), run.dir().c_str());
  if (hasDesign(run.config().setup.robot))
    std::printf("  the champion's robot (co-design): %s/%s\n", run.dir().c_str(), run_files::kChampionRobot);
}

// Runs `run` to its end with a progress display, then says where the results are.
int runToEnd(EvolutionRun& run, int workers) {
  // The walkers: the other ranks of an MPI job, or worker processes here.
  std::unique_ptr<ProcessPoolEvaluator> local;
  std::unique_ptr<PoolEvaluator> onCluster;
  if (WalkPool* cluster = clusterWalkPool())
    onCluster = std::make_unique<PoolEvaluator>(*cluster, run.config().setup);
  else
    local = std::make_unique<ProcessPoolEvaluator>(run.config().setup, workerArgv(), workers);
  Evaluator& evaluator = local ? static_cast<Evaluator&>(*local) : *onCluster;
  const auto& setup = run.config().setup;
  std::fprintf(stderr, "Evolving %s, %s %s, %s, seed %llu%s, %s: %s\n", run.model().name().c_str(),
               toString(setup.method).c_str(), toString(setup.pattern).c_str(),
               std::string(optimizerKindName(setup.params.optimizer.kind)).c_str(),
               static_cast<unsigned long long>(run.config().seed),
               isDefaultWorld(setup.world) ? "" : (", on the world \"" + setup.world.name + "\"").c_str(),
               walkersDescription(workers).c_str(), run.dir().c_str());
  ProgressDisplay display(static_cast<long>(run.evaluationBudget()),
                          static_cast<long>(run.evaluationsUsed()));
  RunProgress progress;
  progress.onWalk = [&](const WalkDone& w) { display.walk(w.generation, w.done, w.total); };
  progress.onGeneration = [&](const GenerationDone& g) {
    const GenerationStats& s = g.stats;
    const WalkResult& c = g.champion.walk;
    display.generation(s.generation, static_cast<long>(s.evaluations), s.best, s.mean, c.distance,
                       c.instability, c.contacts);
  };
  progress.onReferenceCheckStart = [&](const std::vector<double>& steps) {
    display.note(referenceCheckNote(steps));
  };
  run.run(evaluator, progress);
  display.finish();
  printChampion(run);
  if (local && local->restarts() > 0)
    std::printf(
        "  %d walk worker%s died and were restarted; their walks are scored as failed "
        "(see individuals.csv, outcome 'crashed')\n",
        local->restarts(), local->restarts() == 1 ? "" : "s");
  return 0;
}

}  // namespace

int evolveCommand(const Args& rawArgs) {
  ArgParser parser("evolve", "--robot FILE --out DIR [options]",
                   "Evolves a gait: walks every genome of every generation in worker processes,\n"
                   "and writes the run folder DIR (config.json, generations.csv, individuals.csv,\n"
                   "champion.json, checkpoint.json). An interrupted run continues with\n"
                   "`leggen-cli resume DIR` to exactly the result it would have had.");
  addWalkOptions(parser);
  parser.option("optimizer", "ga|cmaes|nsga2",
                "Optimizer (default: the parameter file's, the paper's GA); nsga2: a front of distance\n"
                "against instability (docs/method.md).");
  parser.option("seed", "N", "Seed of the run (default 1).");
  parser.option("workers", "N", "Walk worker processes (default: all cores).");
  parser.option("out", "DIR", "Run folder to create (required).");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  if (!args.has("out")) throw InputError("--out: required (the run folder to create)");
  WalkFromFlags setup = loadWalkFromFlags(args);
  if (args.has("optimizer")) {
    const auto kind = parseOptimizerKind(args.value("optimizer"));
    if (!kind)
      throw InputError("--optimizer: must be ga, cmaes or nsga2, got '" + args.value("optimizer") + "'");
    setup.params.optimizer.kind = *kind;
  }
  const long seed = args.integer("seed", 1, 0, static_cast<long>(kMaxRunSeed));
  RunConfig config{
      {setup.robot.spec(), setup.robotPath, setup.params, setup.method, setup.pattern, setup.world},
      static_cast<std::uint64_t>(seed)};
  const int workers = workerCountFrom(args);
  std::unique_ptr<EvolutionRun> run = EvolutionRun::create(args.value("out"), config);
  return runToEnd(*run, workers);
}

int resumeCommand(const Args& rawArgs) {
  ArgParser parser("resume", "DIR [--workers N]",
                   "Continues the run in DIR from its last checkpoint (after a kill at any\n"
                   "moment) and ends with exactly the result the uninterrupted run would have had.");
  parser.positional("DIR", "The run folder.");
  parser.option("workers", "N", "Walk worker processes (default: all cores).");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  std::unique_ptr<EvolutionRun> run = EvolutionRun::open(args.positional().at(0));
  if (run->finished()) {
    std::printf("%s: the run is already finished.\n", run->dir().c_str());
    // A run stopped while its champion was being checked gets the check now.
    RunProgress progress;
    progress.onReferenceCheckStart = [](const std::vector<double>& steps) {
      std::fprintf(stderr, "%s\n", referenceCheckNote(steps).c_str());
    };
    run->checkChampion(progress);
    printChampion(*run);
    return 0;
  }
  std::fprintf(stderr, "Resuming at generation %d.\n", run->generation());
  return runToEnd(*run, workerCountFrom(args));
}

int workerCommand(const Args& rawArgs) {
  ArgParser parser("worker", "[--nice N]",
                   "Runs walks for evolving runs: reads setup lines (kept by their id) and walk lines\n"
                   "(a genome and its setup's id) on standard input, answers each with one line on\n"
                   "standard output (started by evolve, resume, batch and the workbench; not for\n"
                   "people).");
  parser.option("nice", "N", "Run at this nice value, 0-19 (the workbench's workers yield to its window).");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  const long nice = args.integer("nice", 0);
  if (nice < 0 || nice > 19) throw InputError("--nice: must be 0 to 19, got " + args.value("nice"));
  if (nice > 0) ::setpriority(PRIO_PROCESS, 0, static_cast<int>(nice));
  // A worker ends with the program that started it, even in the middle of an hour-long walk
  // (the program may have been killed: nobody reads the result).
  const pid_t parent = ::getppid();
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) return 1;  // it went before the line above
  return runWorkerLoop(STDIN_FILENO, STDOUT_FILENO);
}

}  // namespace leggen::cli

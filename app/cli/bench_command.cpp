#include <stdlib.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/setup.h"
#include "cli/worker_pool.h"
#include "leggen/common/error.h"
#include "leggen/control/genome_file.h"
#include "leggen/run/evaluator.h"
#include "leggen/run/evolution_run.h"
#include "leggen/sim/bench.h"

namespace leggen::cli {
namespace {

struct Configuration {
  std::string robotPath;
  GaitMethod method;
  GaitPattern pattern;
};

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Walks per second (wall) of `genomes` walked by `workers` worker processes.
double poolThroughput(const WalkSetup& setup, const std::vector<std::vector<double>>& genomes, int workers) {
  ProcessPoolEvaluator pool(setup, workerArgv(), workers);
  const double start = wallSeconds();
  pool.evaluate(genomes);
  return static_cast<double>(genomes.size()) / (wallSeconds() - start);
}

// A whole evolution run at the configuration's parameters (the paper's: 50 × 100 × 60 s) with
// `workers` worker processes, in a scratch folder that is removed afterwards, against its
// bare-physics limit: the nominal budget × the bare ODE time of one complete walk ÷ workers. The
// complete walk is the champion's, replayed by the bare loop for the whole walk time.
nlohmann::ordered_json fullRunFigure(const WalkSetup& setup, const RobotModel& robot, int workers) {
  char scratch[] = "/tmp/leggen-bench-XXXXXX";
  if (!::mkdtemp(scratch)) throw std::runtime_error("cannot make a scratch folder in /tmp");
  const std::filesystem::path dir = std::filesystem::path(scratch) / "run";
  nlohmann::ordered_json f;
  try {
    std::unique_ptr<EvolutionRun> run = EvolutionRun::create(dir.string(), RunConfig{setup, 1});
    ProcessPoolEvaluator pool(setup, workerArgv(), workers);
    const double start = wallSeconds();
    run->run(pool);
    const double seconds = wallSeconds() - start;
    std::vector<double> commands;
    WalkOptions record;
    record.recordCommands = &commands;
    runWalk(robot, setup.params, setup.method, setup.pattern, run->champion()->genes, record);
    const long steps = std::lround(setup.params.walk.time / setup.params.physics.timeStep);
    const double bareWalk = timeBareOdeWalk(robot, setup.params, commands, steps);
    const double limit = static_cast<double>(run->evaluationBudget()) * bareWalk / workers;
    f["workers"] = workers;
    f["nominal_walks"] = run->evaluationBudget();
    f["walks_made"] = run->evaluationsUsed();
    f["minutes"] = seconds / 60.0;
    f["bare_ode_cpu_seconds_per_complete_walk"] = bareWalk;
    f["bare_physics_limit_minutes"] = limit / 60.0;
    f["ratio_to_limit"] = seconds / limit;
    f["champion_fitness"] = run->champion()->walk.fitness;
  } catch (...) {
    std::filesystem::remove_all(scratch);
    throw;
  }
  std::filesystem::remove_all(scratch);
  return f;
}

// The cost of a walk on each world against the flat ground: for each robot and method the same
// random genomes walked on the flat ground and on every world, one core, the fastest of `repeats`
// timings of each walk. A walk that falls stops early, so the cost is per simulated second (CPU
// seconds per walk of the whole walk time), and its ratio to the flat ground's.
int worldCosts(const ParsedArgs& args, const std::vector<std::string>& robots,
               const std::vector<GaitMethod>& methods, const Params& params, long walks, long repeats) {
  std::vector<std::pair<std::string, WorldSpec>> worlds{{"flat (no world)", WorldSpec{}}};
  for (const std::string& given : args.all("world")) {
    const std::string file = worldArgument(given);
    worlds.emplace_back(std::filesystem::path(file).stem().string(), readWorldSpec(file));
  }
  nlohmann::ordered_json out;
  out["walk_time"] = params.walk.time;
  out["overrides"] = args.all("set");
  out["worlds"] = nlohmann::ordered_json::array();
  if (!args.has("json"))
    std::printf("%-9s %-8s %-5s %-20s %9s %8s %9s %9s %7s\n", "robot", "method", "gait", "world", "walk CPU",
                "vs flat", "walks/s", "mean D", "stopped");
  for (const std::string& robotPath : robots) {
    const RobotModel robot = loadRobot(robotPath);
    for (GaitMethod method : methods) {
      const GaitPattern pattern =
          method == GaitMethod::Ellipse && robot.legCount() == 4 ? GaitPattern::Walk : GaitPattern::Trot;
      const GenomeLayout layout = genomeLayout(method, pattern, robot, params);
      std::vector<std::vector<double>> genomes;
      Rng rng(1);
      for (long i = 0; i < walks; ++i) genomes.push_back(randomGenome(layout, rng));
      double flat = 0.0;
      for (const auto& [name, world] : worlds) {
        WalkOptions options;
        options.world = &world;
        double cpuSum = 0.0, simulated = 0.0, distance = 0.0;
        long fell = 0;
        for (std::size_t g = 0; g < genomes.size(); ++g) {
          // On a world with a perturbation set, each genome walks one drawn world of it (trial g).
          const PerturbationTrial trial{static_cast<int>(g), kAllPerturbationKinds};
          const PerturbationTrial* drawn = variesAnything(world.perturbations) ? &trial : nullptr;
          double best = INFINITY;
          WalkResult r;
          for (long k = 0; k < repeats; ++k) {
            const double t0 = processCpuSeconds();
            r = scoreGenome(robot, params, method, pattern, genomes[g], options, drawn);
            best = std::min(best, processCpuSeconds() - t0);
          }
          cpuSum += best;
          simulated += r.simulatedTime;
          distance += r.distance / walks;
          fell += r.outcome != WalkOutcome::Completed;
        }
        const double cpu = cpuSum / simulated * params.walk.time;  // per whole walk
        if (flat == 0.0) flat = cpu;
        nlohmann::ordered_json c;
        c["robot"] = robot.name();
        c["method"] = toString(method);
        c["pattern"] = toString(pattern);
        c["world"] = name;
        c["cpu_seconds_per_walk"] = cpu;
        c["ratio_to_flat"] = cpu / flat;
        c["mean_distance"] = distance;
        c["stopped_early"] = fell;
        if (!args.has("json"))
          std::printf("%-9s %-8s %-5s %-20s %8.3fs %8.2f %9.2f %8.3fm %5ld/%ld\n", robot.name().c_str(),
                      toString(method).c_str(), toString(pattern).c_str(), name.c_str(), cpu, cpu / flat,
                      1.0 / cpu, distance, fell, walks);
        std::fflush(stdout);
        out["worlds"].push_back(std::move(c));
      }
    }
  }
  if (args.has("json")) std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int benchCommand(const Args& rawArgs) {
  ArgParser parser("bench", "[--robot FILE ...] [--method M ...] [--json]",
                   "Measures, for each robot and gait method (default: the four paper robots and\n"
                   "the three methods, with the paper's pattern): walks per second and the\n"
                   "real-time factor on one core; the same world stepped by a bare ODE loop, and\n"
                   "our walk's cost as a ratio to it; walks per second with 1 and with all worker\n"
                   "processes; IK solves per second; the GA's own time per generation.\n"
                   "Figures depend on what else the machine is doing: run it on free cores.");
  parser.option("robot", "FILE", "A robot file (default: the four in robots/).", true);
  parser.option("method", "M", "angles, locus or ellipse (default: all three).", true);
  parser.option("walk-time", "S", "Walk time, s (default 60, the paper's).");
  parser.option("walks", "N", "Walks timed per figure (default 3).");
  parser.option("repeats", "N", "Times each walk is timed, keeping the fastest (default 3).");
  parser.option("workers", "N", "Workers for the parallel figure (default: all cores).");
  parser.option("parallel-walks", "N",
                "Walks timed for the parallel figure (default 50: one\n"
                "generation of the paper's GA, tail included).");
  parser.flag("no-parallel", "Skip the worker-process figures.");
  parser.flag("full-run",
              "Also time a whole evolution run of each configuration at the paper's\n"
              "budget with all workers, against its bare-physics limit (slow: about\n"
              "10 minutes for TetraL3J / Angles on 2 cores).");
  parser.option("set", "KEY=VALUE",
                "Override a parameter, e.g. physics.time_step=0.005, to\n"
                "measure what a setting costs.",
                true);
  parser.option("world", "FILE",
                "Instead of the figures above: the CPU time of a walk on this world against the\n"
                "flat ground, for each robot and method (repeat for several worlds; a file or the\n"
                "name of one that comes with the program, e.g. rough_1cm). On a world with a\n"
                "perturbation set, each walk is on one drawn world of it.",
                true);
  parser.flag("json", "Print one JSON object with a list `configurations` (with --world: `worlds`).");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  const std::vector<std::string> robots = robotsToMeasure(args);
  const std::vector<GaitMethod> methods = methodsToMeasure(args);
  const double walkTime = args.number("walk-time", 60.0);
  if (!(walkTime > 0)) throw InputError("--walk-time: must be > 0 s");
  Params params = defaultParams();
  for (const std::string& assignment : args.all("set")) applyOverride(params, assignment);
  params.walk.time = walkTime;
  checkParams(params, "bench");
  const long walks = args.integer("walks", 3);
  if (walks < 1) throw InputError("--walks: must be >= 1");
  const long repeats = args.integer("repeats", 3);
  if (repeats < 1) throw InputError("--repeats: must be >= 1");
  const int workers = workerCountFrom(args);
  const long parallelWalks = args.integer("parallel-walks", 50);
  if (parallelWalks < workers) throw InputError("--parallel-walks: must be >= the number of workers");
  if (args.has("world")) return worldCosts(args, robots, methods, params, walks, repeats);

  nlohmann::ordered_json out;
  out["walk_time"] = walkTime;
  out["overrides"] = args.all("set");
  out["configurations"] = nlohmann::ordered_json::array();
  if (!args.has("json"))
    std::printf("%-9s %-8s %-5s %8s %7s %9s %9s %8s %7s %10s %7s %10s %9s\n", "robot", "method", "gait",
                "walks/s", "RTF", "walk CPU", "bare CPU", "overhead", "workers", "walks/s N", "effic.",
                "IK/s", "GA s/gen");
  for (const std::string& robotPath : robots) {
    const RobotModel robot = loadRobot(robotPath);
    for (GaitMethod method : methods) {
      // The paper's pattern: walk for the quadrupeds' ellipse, trot otherwise (docs/method.md).
      const GaitPattern pattern =
          method == GaitMethod::Ellipse && robot.legCount() == 4 ? GaitPattern::Walk : GaitPattern::Trot;
      WalkSetup setup{robot.spec(), robotPath, params, method, pattern, WorldSpec{}};
      const GenomeLayout layout = genomeLayout(method, pattern, robot, setup.params);
      std::vector<std::vector<double>> genomes;
      Rng rng(1);
      for (long i = 0; i < std::max(walks, parallelWalks); ++i) genomes.push_back(randomGenome(layout, rng));

      // One core, side by side: our walk and the bare ODE loop of the same world, alternately,
      // `repeats` times each; the fastest of each is the one least disturbed by the machine.
      double ours = 0.0, bare = 0.0;
      std::vector<double> commands;
      for (long i = 0; i < walks; ++i) {
        // The walk once recording its motor commands, replayed by the bare loop for as many
        // steps as the walk took.
        commands.clear();
        WalkOptions record;
        record.recordCommands = &commands;
        const WalkResult r = runWalk(robot, setup.params, method, pattern, genomes[i], record);
        const long steps = std::lround(r.simulatedTime / setup.params.physics.timeStep);
        double oursBest = INFINITY, bareBest = INFINITY;
        for (long k = 0; k < repeats; ++k) {
          const double t0 = processCpuSeconds();
          runWalk(robot, setup.params, method, pattern, genomes[i]);
          oursBest = std::min(oursBest, processCpuSeconds() - t0);
          bareBest = std::min(bareBest, timeBareOdeWalk(robot, setup.params, commands, steps));
        }
        ours += oursBest;
        bare += bareBest;
      }
      ours /= walks;
      bare /= walks;
      nlohmann::ordered_json c;
      c["robot"] = robot.name();
      c["method"] = toString(method);
      c["pattern"] = toString(pattern);
      c["walks_per_second"] = 1.0 / ours;
      c["realtime_factor"] = walkTime / ours;
      c["cpu_seconds_per_walk"] = ours;
      c["bare_ode_cpu_seconds_per_walk"] = bare;
      c["overhead_vs_bare_ode"] = ours / bare;
      c["physics_share"] = bare / ours;
      c["workers"] = workers;
      if (!args.has("no-parallel")) {
        const std::vector<std::vector<double>> batch(genomes.begin(), genomes.begin() + parallelWalks);
        const double one = poolThroughput(setup, batch, 1);
        const double all = poolThroughput(setup, batch, workers);
        c["walks_per_second_one_worker"] = one;
        c["walks_per_second_all_workers"] = all;
        c["parallel_efficiency"] = all / (workers * one);
      }
      if (method != GaitMethod::Angles) c["ik_solves_per_second"] = measureIkSolvesPerSecond(robot);
      c["ga_seconds_per_generation"] =
          measureGaSecondsPerGeneration(layout.size(), setup.params.optimizer.ga.population, 20);
      if (args.has("full-run")) c["full_run"] = fullRunFigure(setup, robot, workers);
      if (!args.has("json")) {
        std::printf("%-9s %-8s %-5s %8.2f %7.0f %8.3fs %8.3fs %8.3f %7d %10s %7s %10s %9.2e\n",
                    robot.name().c_str(), toString(method).c_str(), toString(pattern).c_str(), 1.0 / ours,
                    walkTime / ours, ours, bare, ours / bare, workers,
                    c.contains("walks_per_second_all_workers")
                        ? std::to_string(c["walks_per_second_all_workers"].get<double>()).substr(0, 6).c_str()
                        : "-",
                    c.contains("parallel_efficiency")
                        ? std::to_string(c["parallel_efficiency"].get<double>()).substr(0, 5).c_str()
                        : "-",
                    c.contains("ik_solves_per_second")
                        ? std::to_string(static_cast<long>(c["ik_solves_per_second"].get<double>())).c_str()
                        : "-",
                    c["ga_seconds_per_generation"].get<double>());
        if (c.contains("full_run")) {
          const auto& f = c["full_run"];
          std::printf(
              "  full run, %d workers: %.1f min for %lld walks (nominal %lld); bare-physics "
              "limit %.1f min (%.3f s per complete bare walk); ratio %.3f\n",
              workers, f["minutes"].get<double>(), f["walks_made"].get<long long>(),
              f["nominal_walks"].get<long long>(), f["bare_physics_limit_minutes"].get<double>(),
              f["bare_ode_cpu_seconds_per_complete_walk"].get<double>(), f["ratio_to_limit"].get<double>());
        }
        std::fflush(stdout);
      }
      out["configurations"].push_back(std::move(c));
    }
  }
  if (args.has("json")) std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace leggen::cli

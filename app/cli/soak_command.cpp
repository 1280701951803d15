// `leggen-cli soak`: many random genomes per robot and method, each walked in this process, to
// show that nothing the genome space holds crashes the walk, blows up without saying so, or leaks:
// every walk ends completed, fell or blew_up (with a reason and the failure fitness), its figures
// finite, and the process's memory (resident set) is the same at the end as after the first
// walks. Exits 1 if any of it fails. A benchmark, not a test: 10 000 genomes take minutes.
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

#include "cli/commands.h"
#include "cli/setup.h"
#include "leggen/control/genome_file.h"
#include "leggen/robot/robot_model.h"
#include "leggen/sim/walk.h"

namespace leggen::cli {
namespace {

// The resident set size in MiB, from /proc/self/statm (its second field, in pages).
double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct Tally {
  std::map<WalkOutcome, long> outcomes;
  long unreported = 0;  // a blow-up without a reason or the failure fitness, or non-finite figures
  double seconds = 0.0;
};

}  // namespace

int soakCommand(const Args& rawArgs) {
  ArgParser parser("soak", "[--genomes N] [--walk-time S] [--robot FILE ...] [--method M ...] [--seed N]",
                   "Walks N random genomes per robot and method in this process and checks each\n"
                   "walk's end (completed, fell, or blew_up with its reason and the failure fitness;\n"
                   "finite figures) and the process's memory at the start and the end. Exit status\n"
                   "1 if a walk ended otherwise or the resident memory grew by more than 10 %.");
  parser.option("genomes", "N", "Random genomes per robot and method (default 10000).");
  parser.option("walk-time", "S", "Walk time, s (default 1).");
  parser.option("robot", "FILE", "A robot file (default: the four in robots/).", true);
  parser.option("method", "M", "angles, locus or ellipse (default: all three).", true);
  parser.option("seed", "N", "Seed of the first genome (default 1).");
  parser.option("set", "KEY=VALUE", "Override a parameter, e.g. walk.time=2.", true);
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  const long genomes = args.integer("genomes", 10000, 1, 100000000);
  const long seed = args.integer("seed", 1, 0, LONG_MAX);
  const std::vector<std::string> robots = robotsToMeasure(args);
  const std::vector<GaitMethod> methods = methodsToMeasure(args);
  Params params = defaultParams();
  for (const std::string& assignment : args.all("set")) applyOverride(params, assignment);
  params.walk.time = args.number("walk-time", 1.0);
  checkParams(params, "soak");

  std::printf("%-10s %-8s %8s %8s %8s %8s %10s %9s\n", "robot", "method", "walks", "complete", "fell",
              "blew_up", "unreported", "walks/s");
  double rssAfterFirst = -1.0, rssEnd = 0.0;
  long totalUnreported = 0, totalWalks = 0;
  for (const std::string& file : robots) {
    const RobotModel model = loadRobot(file);
    for (GaitMethod method : methods) {
      const GaitPattern pattern = GaitPattern::Trot;
      const GenomeLayout layout = genomeLayout(method, pattern, model, params);
      Tally tally;
      const auto start = std::chrono::steady_clock::now();
      for (long g = 0; g < genomes; ++g) {
        Rng rng(static_cast<std::uint64_t>(seed + g));
        const WalkResult r = runWalk(model, params, method, pattern, randomGenome(layout, rng));
        ++tally.outcomes[r.outcome];
        const bool finite = std::isfinite(r.distance) && std::isfinite(r.instability) &&
                            std::isfinite(r.contacts) && std::isfinite(r.fitness);
        const bool reported = r.outcome != WalkOutcome::BlewUp ||
                              (!r.reason.empty() && r.fitness == params.walk.failureFitness);
        if (!finite || !reported || r.outcome == WalkOutcome::Crashed) {
          ++tally.unreported;
          std::fprintf(stderr, "%s %s seed %ld: %s (%s)\n", model.name().c_str(), toString(method).c_str(),
                       seed + g, toString(r.outcome).c_str(), r.reason.c_str());
        }
        if (rssAfterFirst < 0.0 && g == 99) rssAfterFirst = residentMiB();
      }
      tally.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("%-10s %-8s %8ld %8ld %8ld %8ld %10ld %9.1f\n", model.name().c_str(),
                  toString(method).c_str(), genomes, tally.outcomes[WalkOutcome::Completed],
                  tally.outcomes[WalkOutcome::Fell], tally.outcomes[WalkOutcome::BlewUp], tally.unreported,
                  static_cast<double>(genomes) / tally.seconds);
      std::fflush(stdout);
      totalUnreported += tally.unreported;
      totalWalks += genomes;
    }
  }
  rssEnd = residentMiB();
  if (rssAfterFirst < 0.0) rssAfterFirst = rssEnd;
  const bool memoryFlat = rssEnd <= 1.10 * rssAfterFirst;
  std::printf("%ld walks: %ld ended otherwise than completed, fell or a reported blow-up; ODE warnings %ld\n",
              totalWalks, totalUnreported, sim::odeWarningCount());
  std::printf("resident memory: %.1f MiB after the first 100 walks, %.1f MiB at the end (%s)\n",
              rssAfterFirst, rssEnd, memoryFlat ? "flat" : "GREW");
  return totalUnreported == 0 && memoryFlat ? 0 : 1;
}

}  // namespace leggen::cli

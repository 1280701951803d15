#include <time.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/setup.h"
#include "leggen/common/error.h"
#include "leggen/control/genome_file.h"
#include "leggen/io/atomic_file.h"
#include "leggen/io/trajectory.h"
#include "leggen/sim/walk.h"

namespace leggen::cli {
namespace {

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

ArgParser simulateParser() {
  ArgParser p("simulate", "--robot FILE (--genome FILE | --random-genome [--seed N]) [options]",
              "Walks the robot once with one genome and prints the paper's figures: distance D,\n"
              "instability G, mean contacts B and fitness F, the simulated time, and whether the\n"
              "fall rule (or a physics blow-up) stopped the walk.");
  addWalkOptions(p);
  p.option("genome", "FILE", "Genome file to walk (its method and pattern are used).");
  p.flag("random-genome", "Walk a genome drawn uniformly within the gene bounds.");
  p.option("seed", "N", "Seed of the random genome (default 1).");
  p.option("save-genome", "FILE", "Write the genome that was walked to FILE (genome-file JSON).");
  p.option("trajectory", "FILE",
           "Write the walk's trajectory (body pose, gyroscope, joint angles, feet, contacts) as CSV.");
  p.option("rate", "HZ", "Rows per second of the trajectory CSV (default: every control period).");
  p.flag("json", "Print one JSON object instead of text.");
  return p;
}

}  // namespace

int simulateCommand(const Args& rawArgs) {
  const ArgParser parser = simulateParser();
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  if (args.has("genome") == args.has("random-genome"))
    throw InputError("leggen-cli simulate: give exactly one of --genome FILE or --random-genome");
  WalkFromFlags setup = loadWalkFromFlags(args);

  // The genome: from a file (whose method and pattern win unless the flags contradict them), or
  // drawn at random.
  std::vector<double> genome;
  std::string genomeSource;
  if (args.has("genome")) {
    genomeSource = args.value("genome");
    const GenomeFile file = readGenomeFile(genomeSource);
    if (args.has("method") && file.method != setup.method)
      throw InputError("--method " + toString(setup.method) + ": " + genomeSource + " holds a " +
                       toString(file.method) + " genome");
    setup.method = file.method;
    if (!args.has("pattern")) setup.pattern = file.pattern;
    genome = genesInLayout(file, genomeLayout(setup.method, setup.pattern, setup.robot, setup.params),
                           genomeSource);
  } else {
    const long seed = args.integer("seed", 1, 0, LONG_MAX);
    genomeSource = "random (seed " + std::to_string(seed) + ")";
    Rng rng(static_cast<std::uint64_t>(seed));
    genome = randomGenome(genomeLayout(setup.method, setup.pattern, setup.robot, setup.params), rng);
  }
  if (args.has("save-genome")) {
    const GenomeLayout layout = genomeLayout(setup.method, setup.pattern, setup.robot, setup.params);
    const std::string text =
        genomeToJsonText(setup.robot.name(), setup.method, setup.pattern, layout, genome);
    writeFileAtomically(args.value("save-genome"), text);
  }

  const double rate = args.number("rate", 0.0);
  if (args.has("rate") && !(rate > 0.0))
    throw InputError("--rate: must be > 0 Hz, got " + args.value("rate"));
  TrajectoryRecorder trajectory(setup.robot, rate);
  WalkOptions options;
  options.world = &setup.world;
  if (args.has("trajectory")) options.onSample = [&](const WalkSample& s) { trajectory.record(s); };

  const double cpu0 = cpuSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  const WalkResult r = runWalk(setup.robot, setup.params, setup.method, setup.pattern, genome, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu = cpuSeconds() - cpu0;

  if (args.has("trajectory")) trajectory.save(args.value("trajectory"));
  if (args.has("json")) {
    nlohmann::ordered_json out;
    out["robot"] = setup.robot.name();
    out["method"] = toString(setup.method);
    out["pattern"] = toString(setup.pattern);
    if (!setup.worldPath.empty()) out["world"] = setup.world.name;
    out.update(walkFiguresJson(r));
    out["wall_seconds"] = wall;
    out["cpu_seconds"] = cpu;
    std::cout << out.dump() << "\n";
  } else {
    std::printf("robot        %s (%s)\n", setup.robot.name().c_str(), setup.robotPath.c_str());
    std::printf("gait         %s, %s; genome %s\n", toString(setup.method).c_str(),
                toString(setup.pattern).c_str(), genomeSource.c_str());
    if (!setup.worldPath.empty())
      std::printf("world        %s (%s)\n", setup.world.name.c_str(), setup.worldPath.c_str());
    std::printf("outcome      %s after %.2f s simulated (%ld samples)%s%s\n", toString(r.outcome).c_str(),
                r.simulatedTime, r.samples, r.reason.empty() ? "" : ": ", r.reason.c_str());
    std::printf("D distance     %+.4f m\n", r.distance);
    std::printf("G instability  %.4f rad/s\n", r.instability);
    std::printf("B contacts     %.4f of %d endpoints on the ground\n", r.contacts, setup.robot.legCount());
    std::printf("F fitness      %+.6f\n", r.fitness);
    std::printf("cost         %.3f s wall, %.3f s CPU (%.0f x real time)\n", wall, cpu,
                cpu > 0 ? r.simulatedTime / cpu : 0.0);
  }
  return r.outcome == WalkOutcome::BlewUp ? 1 : 0;
}

}  // namespace leggen::cli

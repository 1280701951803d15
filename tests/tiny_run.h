// A tiny run folder for tests that read one: TetraL3J, Angles trot, 4 individuals, 2 s walks,
// the initial generation only (walked serially in this process).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>

#include "leggen/run/evolution_run.h"
#include "test_support.h"

namespace leggen::testing {

/// A tiny run of the robot file `robot` (repository-relative): `population` individuals,
/// `generations` bred after the first, 2 s walks, the paper's other parameters.
inline RunConfig tinyRunConfig(const std::string& robot, int population, int generations,
                               std::uint64_t seed) {
  RunConfig c;
  c.setup.robotSource = repoPath(robot);
  c.setup.robot = loadRobot(c.setup.robotSource).spec();
  c.setup.params = defaultParams();
  c.setup.params.optimizer.ga.population = population;
  c.setup.params.optimizer.ga.generations = generations;
  c.setup.params.walk.time = 2.0;
  c.seed = seed;
  return c;
}

/// Makes a tiny TetraL3J run (4 × 1 generation bred) in `dir` (emptied first), its first
/// generation walked, and returns `dir`.
inline std::string makeTinyRunFolder(const std::string& dir, std::uint64_t seed) {
  std::filesystem::remove_all(dir);
  const RunConfig c = tinyRunConfig("robots/tetra_l3j.json", 4, 1, seed);
  auto run = EvolutionRun::create(dir, c);
  SerialEvaluator evaluator(c.setup);
  run->step(evaluator);
  return dir;
}

/// Runs `config` to its end three ways, each in a fresh folder named `<name>_one`, `_two` and
/// `_cut`: on one worker process, on two, and in this process stopped after its first generation
/// and resumed from its folder. Returns the three folders.
inline std::array<std::string, 3> runOneTwoAndResumed(const RunConfig& config, const std::string& name) {
  const std::array<std::string, 3> dirs{freshDir(name + "_one", FreshDir::Absent),
                                        freshDir(name + "_two", FreshDir::Absent),
                                        freshDir(name + "_cut", FreshDir::Absent)};
  for (int workers : {1, 2}) {
    ProcessPoolEvaluator evaluator(config.setup, {LEG_CLI_PATH, "worker"}, workers);
    EvolutionRun::create(dirs[static_cast<std::size_t>(workers - 1)], config)->run(evaluator);
  }
  SerialEvaluator evaluator(config.setup);
  EvolutionRun::create(dirs[2], config)->step(evaluator);
  EvolutionRun::open(dirs[2])->run(evaluator);
  return dirs;
}

}  // namespace leggen::testing

// A tiny run folder for tests that read one: TetraL3J, Angles trot, 4 individuals, 2 s walks,
// the initial generation only (walked serially in this process).
#pragma once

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

}  // namespace leggen::testing

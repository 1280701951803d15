// A tiny run folder for tests that read one: TetraL3J, Angles trot, 4 individuals, 2 s walks,
// the initial generation only (walked serially in this process).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "leggen/evolution_run.h"
#include "test_support.h"

namespace leggen::testing {

/// Makes the run in `dir` (emptied first) and returns `dir`.
inline std::string makeTinyRunFolder(const std::string& dir, std::uint64_t seed) {
  std::filesystem::remove_all(dir);
  RunConfig c;
  c.setup.robotSource = repoPath("robots/tetra_l3j.json");
  c.setup.robot = loadRobot(c.setup.robotSource).spec();
  c.setup.params = defaultParams();
  c.setup.params.optimizer.ga.population = 4;
  c.setup.params.optimizer.ga.generations = 1;
  c.setup.params.walk.time = 2.0;
  c.seed = seed;
  auto run = EvolutionRun::create(dir, c);
  SerialEvaluator evaluator(c.setup);
  run->step(evaluator);
  return dir;
}

}  // namespace leggen::testing

#include "workbench/genome_replay.h"

#include <filesystem>

#include "leggen/common/error.h"
#include "leggen/control/gait.h"
#include "leggen/control/genome_file.h"
#include "leggen/robot/robot_model.h"

namespace leggen::ui {

ReplayRequest genomeReplay(const std::string& path, const RobotSpec& robot, const std::string& robotSource,
                           const Params& params) {
  const GenomeFile genome = readGenomeFile(path);
  const RobotModel model = buildRobotModel(robot, robotSource);
  ReplayRequest r;
  r.setup = {robot, robotSource, params, genome.method, genome.pattern};
  try {
    r.genes = genesInLayout(genome, genomeLayout(genome.method, genome.pattern, model, params), path);
  } catch (const InputError& e) {
    throw InputError("the genome " + path + " does not fit the robot " + robot.name +
                     " with the Evolution panel's parameters:\n" + e.what());
  }
  r.label = "genome " + std::filesystem::path(path).filename().string();
  return r;
}

}  // namespace leggen::ui

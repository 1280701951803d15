#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/robot_argument.h"
#include "leggen/common/error.h"
#include "leggen/control/genome_file.h"
#include "leggen/robot/params.h"
#include "leggen/robot/robot_design.h"
#include "leggen/robot/robot_model.h"
#include "leggen/sim/world_spec.h"

namespace leggen::cli {
namespace {

enum class FileKind { Robot, Params, Genome, World };

// The kind of a file: by its "schema" key, else by its keys (a robot has "legs", a genome
// "genes"), else a parameter file. Unreadable or non-JSON files are reported by the loader.
FileKind guessKind(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return FileKind::Params;  // its loader names it
  std::ifstream in(path);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(in, nullptr, false);
  if (!j.is_object()) return FileKind::Params;
  const auto schema = j.find("schema");
  const std::string name = schema != j.end() && schema->is_string() ? schema->get<std::string>() : "";
  if (name.rfind("leggen.robot", 0) == 0 || (name.empty() && j.contains("legs"))) return FileKind::Robot;
  if (name.rfind("leggen.genome", 0) == 0 || (name.empty() && j.contains("genes"))) return FileKind::Genome;
  if (name.rfind("leggen.world", 0) == 0) return FileKind::World;
  return FileKind::Params;
}

}  // namespace

int validateCommand(const Args& rawArgs) {
  ArgParser parser("validate", "FILE [--robot ROBOT]",
                   "Checks a robot, parameter, genome or world file and reports every problem with the\n"
                   "file, the field and what is wrong. Exit status 0 when valid, 2 when not.");
  parser.positional("FILE", "The file to check (its kind is told by its \"schema\" key), or a robot's name.");
  parser.option("robot", "ROBOT", "For a genome file: also check its genes against this robot.");
  parser.option("params", "FILE", "For a genome file: parameters that shape the genome (states).");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  // A bare name ("tetra_l3j") is a robot that comes with the program.
  const std::string path = robotArgument(args.positional().at(0));
  switch (guessKind(path)) {
    case FileKind::Robot: {
      const RobotModel robot = loadRobot(path);
      std::cout << path << ": valid robot file (" << robot.name() << ", " << robot.legCount() << " legs, "
                << robot.jointsPerLeg() << " joints per leg, " << robot.totalMass() << " kg)\n";
      if (hasDesign(robot.spec())) {
        const auto [smallest, largest] = designExtremes(robot.spec());
        std::cout << "  design ranges: " << robot.spec().design.ranges.size() << " design genes, masses "
                  << (robot.spec().design.masses == DesignMasses::Density ? "by density" : "fixed") << "; "
                  << buildRobotModel(smallest, path).totalMass() << " to "
                  << buildRobotModel(largest, path).totalMass() << " kg\n";
      }
      break;
    }
    case FileKind::Params:
      loadParams(path);
      std::cout << path << ": valid parameter file\n";
      break;
    case FileKind::Genome: {
      const GenomeFile file = readGenomeFile(path);
      if (args.has("robot")) {
        const RobotModel robot = loadRobot(robotArgument(args.value("robot")));
        const Params params = args.has("params") ? loadParams(args.value("params")) : defaultParams();
        genesInLayout(file, genomeLayout(file.method, file.pattern, robot, params), path);
      }
      std::cout << path << ": valid genome file (" << toString(file.method) << ", " << file.genes.size()
                << " genes" << (args.has("robot") ? ", matches " + args.value("robot") : "") << ")\n";
      break;
    }
    case FileKind::World: {
      const WorldSpec world = readWorldSpec(path);
      std::string varied;
      for (int k = 0; k < kPerturbationKinds; ++k)
        if (varies(world.perturbations, static_cast<PerturbationKind>(k)))
          varied += (varied.empty() ? "" : ", ") + toString(static_cast<PerturbationKind>(k));
      std::cout << path << ": valid world file (" << world.name << ", " << toString(world.ground.kind)
                << " ground, " << world.features.size() << " feature"
                << (world.features.size() == 1 ? "" : "s")
                << (varied.empty() ? "" : "; perturbations of " + varied) << ")\n";
      break;
    }
  }
  return 0;
}

}  // namespace leggen::cli

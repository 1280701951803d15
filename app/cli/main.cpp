// leggen-cli: the headless command line of LegGen Workbench.
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/cluster.h"
#include "cli/commands.h"
#if LEG_HAS_MPI
#include "cli/mpi_job.h"
#endif
#include "leggen/common/error.h"
#include "leggen/common/version.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const leggen::cli::Args&);
};

constexpr Command kCommands[] = {
    {"simulate", "walk a robot once with one genome and print D, G, B, F", leggen::cli::simulateCommand},
    {"validate", "check a robot, parameter or genome file", leggen::cli::validateCommand},
    {"params", "list every run parameter: value, default, allowed values, meaning",
     leggen::cli::paramsCommand},
    {"genome", "print the genome layout of a gait method for a robot", leggen::cli::genomeCommand},
    {"evolve", "evolve a gait and write a run folder", leggen::cli::evolveCommand},
    {"resume", "continue an interrupted run", leggen::cli::resumeCommand},
    {"batch", "run experiments x seeds and write the report", leggen::cli::batchCommand},
    {"report", "summary tables, statistics and figures of a batch", leggen::cli::reportCommand},
    {"robustness", "walk champions on drawn perturbed worlds: D, G, B, F and falls as distributions",
     leggen::cli::robustnessCommand},
    {"verify", "re-walk champions at the reference steps and record both figures",
     leggen::cli::verifyCommand},
    {"replay", "re-walk a champion or genome and write its trajectory", leggen::cli::replayCommand},
    {"export", "write a robot as URDF, SDF or MJCF for ROS, Gazebo or MuJoCo", leggen::cli::exportCommand},
    {"bench", "measure walks per second, overhead against bare ODE, workers, IK, GA",
     leggen::cli::benchCommand},
    {"soak", "walk many random genomes and check every end and the memory", leggen::cli::soakCommand},
    {"worker", "(internal) run walks for evolve, resume and batch", leggen::cli::workerCommand},
};

void printUsage() {
  std::printf(
      "Usage: leggen-cli COMMAND [options]   (leggen-cli COMMAND --help for its options)\n\n"
      "LegGen Workbench %s: evolves stable gaits for simulated legged robots.\n\n"
      "Commands:\n",
      leggen::versionString());
  for (const Command& c : kCommands) std::printf("  %-10s %s\n", c.name, c.summary);
  std::printf(
      "\nOptions:\n  --help      show this help\n  --version   print the version\n"
      "\nExit status: 0 success, 1 failure (e.g. a walk whose physics blew up), "
      "2 bad input (a bad file or flag).\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "batch" || std::string(argv[1]) == "evolve" ||
                   std::string(argv[1]) == "resume")) {
    if (const std::string problem = leggen::cli::srunWithoutMpiProblem(LEG_HAS_MPI); !problem.empty()) {
      std::cerr << "error: " << problem << "\n";
      return 2;
    }
  }
#if LEG_HAS_MPI
  // Under mpirun or srun, rank 0 runs the command and the other ranks walk for it.
  std::unique_ptr<leggen::cli::MpiJob> job;
  if (argc > 1 && leggen::cli::MpiJob::wanted(argv[1])) {
    job = std::make_unique<leggen::cli::MpiJob>(argc, argv);
    if (job->rank() > 0) return job->serveWalks();
    leggen::cli::setClusterWalkPool(job->pool());
  }
#endif
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    printUsage();
    return all.empty() ? 2 : 0;
  }
  if (all[0] == "--version") {
    std::printf("leggen-cli %s\n", leggen::versionString());
    return 0;
  }
  for (const Command& c : kCommands) {
    if (all[0] != c.name) continue;
    try {
      return c.run(std::vector<std::string>(all.begin() + 1, all.end()));
    } catch (const leggen::InputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "error: unknown command '" << all[0] << "' (see leggen-cli --help)\n";
  return 2;
}

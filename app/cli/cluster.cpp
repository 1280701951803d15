#include "cli/cluster.h"

#include <cstdlib>

namespace leggen::cli {
namespace {
WalkPool* g_clusterPool = nullptr;  // set by main() for the job's lifetime
}

WalkPool* clusterWalkPool() { return g_clusterPool; }
void setClusterWalkPool(WalkPool* pool) { g_clusterPool = pool; }

std::string srunWithoutMpiProblem(bool builtWithMpi) {
  // srun sets SLURM_STEP_NUM_TASKS for the tasks of a step (a batch script has none); an MPI
  // launch sets PMIX_RANK (srun --mpi=pmix) or OMPI_COMM_WORLD_SIZE (mpirun).
  const char* tasks = std::getenv("SLURM_STEP_NUM_TASKS");
  if (!tasks || std::atol(tasks) <= 1) return "";
  if (std::getenv("PMIX_RANK") || std::getenv("OMPI_COMM_WORLD_SIZE")) return "";
  return std::string("srun started this as one of ") + tasks +
         " tasks, but not as an MPI job, so every task " + "would run the whole command: " +
         (builtWithMpi ? "start it with `srun --mpi=pmix ...`"
                       : "this leggen-cli was built without MPI (install libopenmpi-dev and build again)") +
         ", or as one task (`srun -n 1 ...`, with --workers) (docs/cluster.md)";
}

std::string walkersDescription(int localWorkers) {
  if (g_clusterPool) {
    const int ranks = g_clusterPool->parallelism();
    return std::to_string(ranks) + " MPI walker rank" + (ranks == 1 ? "" : "s");
  }
  return std::to_string(localWorkers) + " worker" + (localWorkers == 1 ? "" : "s");
}

}  // namespace leggen::cli

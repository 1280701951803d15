// The walkers of a cluster job. When leggen-cli is rank 0 of an MPI job of several ranks
// (mpirun, or srun under Slurm), batch, evolve and resume walk on the other ranks (mpi_job.h)
// instead of starting worker processes here. Builds without MPI never have one.
#pragma once

#include <string>

#include "leggen/run/walk_pool.h"

namespace leggen::cli {

/// The MPI job's walkers (ranks 1..N−1), or nullptr outside a job of several ranks.
WalkPool* clusterWalkPool();
void setClusterWalkPool(WalkPool* pool);
/// Why this process must not run a walking command: srun started it as one of several tasks of a
/// step that is not an MPI job (srun without --mpi=pmix, where the site's default is none), so
/// each task would run the whole batch. Empty when there is no such problem.
std::string srunWithoutMpiProblem(bool builtWithMpi);
/// "3 MPI ranks" or "2 workers": who walks, for the first line a command prints.
std::string walkersDescription(int localWorkers);

}  // namespace leggen::cli

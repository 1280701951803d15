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
/// "3 MPI ranks" or "2 workers": who walks, for the first line a command prints.
std::string walkersDescription(int localWorkers);

}  // namespace leggen::cli

// leggen-cli as one rank of an MPI job (built only when Open MPI is found): rank 0 runs the
// command and coordinates (optimizers, files), ranks 1..N−1 walk, one walk at a time each, as
// rank 0 hands them out (a rank that finishes takes the next walk). Setups travel once per rank
// as text, walks and results as compact binary messages (src/run/walk_messages.h), so doubles
// arrive exactly and results are those of one process.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "leggen/run/walk_pool.h"

namespace leggen::cli {

class MpiJob {
 public:
  /// Whether this process was started as a rank of an MPI job (mpirun, srun --mpi=pmix) to run
  /// `command`: only the commands that walk (batch, evolve, resume) join the job.
  static bool wanted(const std::string& command);
  /// Joins the job (MPI_Init). @throws std::runtime_error if MPI cannot start.
  MpiJob(int& argc, char**& argv);
  /// Rank 0: stops the walkers; every rank: MPI_Finalize.
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;

  int rank() const { return m_rank; }
  int size() const { return m_size; }
  /// Ranks 1..N−1: walks what rank 0 sends until it says stop; returns the exit status.
  int serveWalks();
  /// Rank 0 of a job of several ranks: the walkers. nullptr otherwise.
  WalkPool* pool() { return m_pool.get(); }

 private:
  int m_rank = 0, m_size = 1;
  std::unique_ptr<WalkPool> m_pool;
};

}  // namespace leggen::cli

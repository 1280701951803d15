#include "cli/cluster.h"

namespace leggen::cli {
namespace {
WalkPool* g_clusterPool = nullptr;  // set by main() for the job's lifetime
}

WalkPool* clusterWalkPool() { return g_clusterPool; }
void setClusterWalkPool(WalkPool* pool) { g_clusterPool = pool; }

std::string walkersDescription(int localWorkers) {
  if (g_clusterPool) {
    const int ranks = g_clusterPool->parallelism();
    return std::to_string(ranks) + " MPI walker rank" + (ranks == 1 ? "" : "s");
  }
  return std::to_string(localWorkers) + " worker" + (localWorkers == 1 ? "" : "s");
}

}  // namespace leggen::cli

// A run folder's walk log replaced by hand-written walks, for tests whose fronts and volumes are
// worked out by hand (the report's fronts, the Charts panel's front).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "leggen/run/run_folder.h"

namespace leggen::testing {

/// One hand-written row: generation, index, D, G, B and how the walk ended (F = D).
struct HandWalk {
  int generation;
  int index;
  double distance, instability, contacts;
  WalkOutcome outcome = WalkOutcome::Completed;
};

/// Replaces `run`'s individuals.csv by `walks`, each with the genes of its first real walk.
inline void writeWalkLog(const std::filesystem::path& run, const std::vector<HandWalk>& walks) {
  const std::filesystem::path file = run / run_files::kIndividuals;
  std::string header;
  std::getline(std::ifstream(file), header);
  const std::vector<double> genes = readWalkLog(run.string()).front().genes;
  std::string text = header + "\n";
  for (const HandWalk& w : walks) {
    WalkRow row;
    row.generation = w.generation;
    row.index = static_cast<std::size_t>(w.index);
    row.walk.outcome = w.outcome;
    if (w.outcome != WalkOutcome::Completed) row.walk.reason = "fell";
    row.walk.distance = w.distance;
    row.walk.instability = w.instability;
    row.walk.contacts = w.contacts;
    row.walk.fitness = w.distance;
    row.genes = genes;
    text += formatWalkRow(row);
  }
  std::ofstream(file, std::ios::trunc) << text;
}

}  // namespace leggen::testing

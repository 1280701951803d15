#include "leggen/replay/replay_source.h"

#include <filesystem>

#include "leggen/common/error.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/run_folder.h"

namespace leggen {

ReplayRequest championReplay(const std::string& path) {
  const ChampionFile c = readChampionFile(path);
  ReplayRequest r;
  r.setup = c.setup;
  r.genes = c.genes;
  r.recorded = c.figures;
  r.generation = c.generation;
  r.index = static_cast<int>(c.index);
  r.label = "champion (generation " + std::to_string(c.generation) + ", individual " +
            std::to_string(c.index) + ")";
  return r;
}

ReplayRequest individualReplay(const std::string& runDir, int generation, int index) {
  namespace fs = std::filesystem;
  const std::string championPath = (fs::path(runDir) / run_files::kChampion).string();
  if (!fs::exists(championPath))
    throw InputError(runDir + ": no " + std::string(run_files::kChampion) +
                     " yet (a run writes it after its first generation)");
  ReplayRequest r = championReplay(championPath);
  const std::string csvPath = (fs::path(runDir) / run_files::kIndividuals).string();
  const std::optional<WalkRow> row = findWalk(runDir, generation, static_cast<std::size_t>(index));
  if (!row)
    throw InputError(csvPath + ": no walk of generation " + std::to_string(generation) + ", individual " +
                     std::to_string(index) +
                     " (an unchanged copy of a parent is not walked again and has no row of its own)");
  // The log's genes must be the champion's genome layout.
  if (row->genes.size() != r.genes.size())
    throw InputError(csvPath + ": " + std::to_string(row->genes.size()) + " genes per walk, expected " +
                     std::to_string(r.genes.size()) + " for this run's genome");
  r.genes = row->genes;
  r.recorded = row->walk;
  r.generation = generation;
  r.index = index;
  r.label = "generation " + std::to_string(generation) + ", individual " + std::to_string(index);
  return r;
}

}  // namespace leggen

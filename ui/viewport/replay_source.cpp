#include "viewport/replay_source.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "leggen/champion_file.h"
#include "leggen/error.h"
#include "leggen/evolution_run.h"

namespace leggen::ui {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  return out;
}

double parseNumber(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) throw InputError(where + ": not a number: '" + text + "'");
  return v;
}

WalkOutcome parseOutcome(const std::string& text, const std::string& where) {
  for (WalkOutcome o : {WalkOutcome::Completed, WalkOutcome::Fell, WalkOutcome::BlewUp, WalkOutcome::Crashed})
    if (toString(o) == text) return o;
  throw InputError(where + ": unknown outcome '" + text + "'");
}

}  // namespace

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
  const std::string csvPath = (fs::path(runDir) / run_files::kIndividuals).string();
  if (!fs::exists(championPath))
    throw InputError(runDir + ": no " + std::string(run_files::kChampion) +
                     " yet (a run writes it after its first generation)");
  ReplayRequest r = championReplay(championPath);
  std::ifstream in(csvPath);
  if (!in) throw InputError(csvPath + ": cannot be read");

  // The header names the genes; they must be the champion's genome layout.
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = splitCsv(line);
  constexpr std::size_t kFirstGene = 8;  // generation,index,fitness,distance,instability,contacts,fell,outcome
  if (header.size() != kFirstGene + r.genes.size())
    throw InputError(csvPath + ": the header has " + std::to_string(header.size()) + " columns, expected " +
                     std::to_string(kFirstGene + r.genes.size()) + " for this run's genome");
  const std::string key = std::to_string(generation) + "," + std::to_string(index) + ",";
  for (long row = 2; std::getline(in, line); ++row) {
    if (line.compare(0, key.size(), key) != 0) continue;
    const std::vector<std::string> cells = splitCsv(line);
    const std::string where = csvPath + ": line " + std::to_string(row);
    if (cells.size() != header.size()) throw InputError(where + ": " + std::to_string(cells.size()) + " columns, expected " + std::to_string(header.size()));
    WalkResult rec;
    rec.fitness = parseNumber(cells[2], where + ": fitness");
    rec.distance = parseNumber(cells[3], where + ": distance");
    rec.instability = parseNumber(cells[4], where + ": instability");
    rec.contacts = parseNumber(cells[5], where + ": contacts");
    rec.outcome = parseOutcome(cells[7], where + ": outcome");
    for (std::size_t g = 0; g < r.genes.size(); ++g)
      r.genes[g] = parseNumber(cells[kFirstGene + g], where + ": " + header[kFirstGene + g]);
    r.recorded = rec;
    r.generation = generation;
    r.index = index;
    r.label = "generation " + std::to_string(generation) + ", individual " + std::to_string(index);
    return r;
  }
  throw InputError(csvPath + ": no walk of generation " + std::to_string(generation) + ", individual " +
                   std::to_string(index) +
                   " (an unchanged copy of a parent is not walked again and has no row of its own)");
}

}  // namespace leggen::ui

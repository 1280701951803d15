#include "leggen/run/run_folder.h"

#include <array>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <utility>

#include "io/json_archive.h"
#include "leggen/common/error.h"
#include "leggen/common/version.h"
#include "leggen/ga/optimizer_settings.h"
#include "run/worker_protocol.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using io::Json;

constexpr const char* kRunSchema = "leggen.run/1";
constexpr const char* kCheckpointSchema = "leggen.checkpoint/1";

// The fixed columns of the two logs; individuals.csv's genes follow its fixed columns.
constexpr std::array<const char*, 8> kWalkColumns = {"generation",  "index",    "fitness", "distance",
                                                     "instability", "contacts", "fell",    "outcome"};
constexpr std::array<const char*, 11> kGenerationColumns = {
    "generation",  "evaluations",   "best_fitness",     "mean_fitness",  "min_fitness", "max_fitness",
    "std_fitness", "best_distance", "best_instability", "best_contacts", "elapsed_s"};

std::string filePath(const std::string& dir, const char* file) { return (fs::path(dir) / file).string(); }

template <std::size_t N>
std::string headerLine(const std::array<const char*, N>& columns) {
  std::string line;
  for (const char* c : columns) line += (line.empty() ? "" : ",") + std::string(c);
  return line;
}

void appendNumber(std::string& out, double value) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, r.ptr);
}

// The cells of one line (the logs never quote).
std::vector<std::string_view> cellsOf(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// A cell read exactly (std::from_chars: the shortest text a double was written with reads back
// as that double), or an error naming the column.
template <typename T>
T cellValue(std::string_view cell, const std::string& where, const char* column) {
  T v{};
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || r.ec != std::errc() || r.ptr != cell.data() + cell.size())
    throw InputError(where + ": " + column +
                     (std::is_floating_point_v<T> ? ": not a number: '" : ": not a whole number: '") +
                     std::string(cell) + "'");
  return v;
}

WalkOutcome outcomeCell(std::string_view cell, const std::string& where) {
  if (const auto o = walkOutcomeNamed(cell)) return *o;
  throw InputError(where + ": outcome: unknown outcome '" + std::string(cell) + "'");
}

void expectCells(const std::vector<std::string_view>& cells, std::size_t count, const std::string& where) {
  if (cells.size() != count)
    throw InputError(where + ": " + std::to_string(cells.size()) + " columns, expected " +
                     std::to_string(count));
}

// Calls `onLine(line, lineNumber)` for every whole line of `file` from byte `offset` on, and
// advances `offset` past them; a last line without its newline is still being written.
template <typename OnLine>
void readWholeLines(const std::string& file, std::uintmax_t& offset, long& lineNumber, OnLine onLine) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open the file for reading");
  in.seekg(static_cast<std::streamoff>(offset));
  std::string line;
  while (std::getline(in, line)) {
    if (in.eof()) break;
    offset += line.size() + 1;
    onLine(std::string_view(line), ++lineNumber);
  }
}

std::string lineOf(const std::string& file, long line) { return file + ": line " + std::to_string(line); }

// The number of genes named by individuals.csv's header line, after checking its fixed columns.
std::size_t genesOfWalkLog(std::string_view header, const std::string& where) {
  const std::vector<std::string_view> cells = cellsOf(header);
  for (std::size_t i = 0; i < kWalkColumns.size(); ++i)
    if (i >= cells.size() || cells[i] != kWalkColumns[i])
      throw InputError(where + ": not the header of a walk log (column " + std::to_string(i + 1) +
                       " must be " + kWalkColumns[i] + ")");
  return cells.size() - kWalkColumns.size();
}

Json championToJson(const Champion& c) {
  Json j;
  j["generation"] = c.generation;
  j["index"] = c.index;
  j["genes"] = c.genes;
  j["walk"] = Json::parse(run::encodeResult(c.walk));
  return j;
}

Champion championFromJson(const Json& j) {
  Champion c;
  c.generation = io::wholeNumber<int>(j, "generation");
  c.index = io::wholeNumber<std::size_t>(j, "index");
  c.genes = j.at("genes").get<std::vector<double>>();
  c.walk = run::decodeResult(j.at("walk").dump());
  return c;
}

}  // namespace

std::string walkLogHeader(const GenomeLayout& layout) {
  std::string header = headerLine(kWalkColumns);
  for (const GeneInfo& g : layout) header += "," + g.name;
  return header + "\n";
}

std::string formatWalkRow(const WalkRow& row) {
  std::string line = std::to_string(row.generation) + "," + std::to_string(row.index) + ",";
  const WalkResult& w = row.walk;
  for (double v : {w.fitness, w.distance, w.instability, w.contacts}) {
    appendNumber(line, v);
    line += ',';
  }
  line += (w.outcome == WalkOutcome::Fell ? "1," : "0,") + toString(w.outcome);
  for (double g : row.genes) {
    line += ',';
    appendNumber(line, g);
  }
  return line + "\n";
}

WalkRow parseWalkRow(std::string_view line, std::size_t genes, const std::string& where) {
  const std::vector<std::string_view> cells = cellsOf(line);
  expectCells(cells, kWalkColumns.size() + genes, where);
  WalkRow row;
  row.generation = cellValue<int>(cells[0], where, kWalkColumns[0]);
  row.index = cellValue<std::size_t>(cells[1], where, kWalkColumns[1]);
  row.walk.fitness = cellValue<double>(cells[2], where, kWalkColumns[2]);
  row.walk.distance = cellValue<double>(cells[3], where, kWalkColumns[3]);
  row.walk.instability = cellValue<double>(cells[4], where, kWalkColumns[4]);
  row.walk.contacts = cellValue<double>(cells[5], where, kWalkColumns[5]);
  row.walk.outcome = outcomeCell(cells[7], where);
  row.genes.reserve(genes);
  for (std::size_t g = 0; g < genes; ++g)
    row.genes.push_back(cellValue<double>(cells[kWalkColumns.size() + g], where, "gene"));
  return row;
}

std::string generationLogHeader() { return headerLine(kGenerationColumns) + "\n"; }

std::string formatGenerationRow(const GenerationRow& row) {
  const GenerationStats& s = row.stats;
  std::string line = std::to_string(s.generation) + "," + std::to_string(s.evaluations);
  for (double v : {s.best, s.mean, s.min, s.max, s.stddev, row.champion.distance, row.champion.instability,
                   row.champion.contacts, row.elapsedSeconds}) {
    line += ',';
    appendNumber(line, v);
  }
  return line + "\n";
}

GenerationRow parseGenerationRow(std::string_view line, const std::string& where) {
  const std::vector<std::string_view> cells = cellsOf(line);
  expectCells(cells, kGenerationColumns.size(), where);
  GenerationRow row;
  GenerationStats& s = row.stats;
  s.generation = cellValue<int>(cells[0], where, kGenerationColumns[0]);
  s.evaluations = cellValue<std::size_t>(cells[1], where, kGenerationColumns[1]);
  double* const numbers[] = {&s.best,
                             &s.mean,
                             &s.min,
                             &s.max,
                             &s.stddev,
                             &row.champion.distance,
                             &row.champion.instability,
                             &row.champion.contacts,
                             &row.elapsedSeconds};
  for (std::size_t i = 0; i < std::size(numbers); ++i)
    *numbers[i] = cellValue<double>(cells[2 + i], where, kGenerationColumns[2 + i]);
  return row;
}

std::vector<GenerationRow> readGenerationLog(const std::string& dir) {
  const std::string file = filePath(dir, run_files::kGenerations);
  std::vector<GenerationRow> rows;
  std::uintmax_t offset = 0;
  long lineNumber = 0;
  readWholeLines(file, offset, lineNumber, [&](std::string_view line, long n) {
    if (n == 1) {
      if (line != headerLine(kGenerationColumns))
        throw InputError(lineOf(file, n) + ": not the header of a generation log");
      return;
    }
    rows.push_back(parseGenerationRow(line, lineOf(file, n)));
  });
  return rows;
}

WalkLogReader::WalkLogReader(std::string dir) : m_file(filePath(dir, run_files::kIndividuals)) {}

std::vector<WalkRow> WalkLogReader::readNew() {
  std::vector<WalkRow> rows;
  long lineNumber = m_offset == 0 ? 0 : 1 + static_cast<long>(m_rows);
  readWholeLines(m_file, m_offset, lineNumber, [&](std::string_view line, long n) {
    if (n == 1) {
      m_genes = genesOfWalkLog(line, lineOf(m_file, n));
      return;
    }
    rows.push_back(parseWalkRow(line, m_genes, lineOf(m_file, n)));
  });
  m_rows += rows.size();
  return rows;
}

std::vector<WalkRow> readWalkLog(const std::string& dir) { return WalkLogReader(dir).readNew(); }

std::optional<WalkRow> championOf(const std::vector<WalkRow>& walks) {
  std::optional<WalkRow> best;
  for (const WalkRow& w : walks)
    if (!best || w.walk.fitness > best->walk.fitness) best = w;
  return best;
}

std::optional<WalkRow> findWalk(const std::string& dir, int generation, std::size_t index) {
  const std::string file = filePath(dir, run_files::kIndividuals);
  const std::string key = std::to_string(generation) + "," + std::to_string(index) + ",";
  std::optional<WalkRow> found;
  std::size_t genes = 0;
  std::uintmax_t offset = 0;
  long lineNumber = 0;
  readWholeLines(file, offset, lineNumber, [&](std::string_view line, long n) {
    if (n == 1) {
      genes = genesOfWalkLog(line, lineOf(file, n));
      return;
    }
    if (!found && line.substr(0, key.size()) == key) found = parseWalkRow(line, genes, lineOf(file, n));
  });
  return found;
}

std::string runConfigJsonText(const RunConfig& c) {
  Json j;
  j["schema"] = kRunSchema;
  j["version"] = versionString();
  j["seed"] = c.seed;
  j["method"] = toString(c.setup.method);
  j["pattern"] = toString(c.setup.pattern);
  j["optimizer"] = std::string(optimizerKindName(c.setup.params.optimizer.kind));
  j["scaling"] = std::string(scalingModeName(c.setup.params.optimizer.ga.scaling));
  j["robot_source"] = c.setup.robotSource;
  j["robot"] = Json::parse(robotToJsonText(c.setup.robot));
  j["params"] = Json::parse(paramsToJsonText(c.setup.params));
  // The world walked on, whole; left out when flat, so a flat run's file is what it always was.
  if (!isDefaultWorld(c.setup.world)) j["world"] = Json::parse(worldToJsonText(c.setup.world));
  return io::dumpJson(j);
}

RunConfig readRunConfig(const std::string& dir) {
  const std::string file = filePath(dir, run_files::kConfig);
  if (!fs::exists(file)) throw InputError(dir + ": holds no run (no " + run_files::kConfig + ")");
  const Json j = io::readJsonFile(file);
  if (io::schemaOf(j) != kRunSchema)
    throw InputError(file + ": schema: must be \"" + std::string(kRunSchema) + "\" (a run's config.json)");
  RunConfig c;
  try {
    c.seed = io::wholeNumber<std::uint64_t>(j, "seed");
    c.setup.robotSource = j.at("robot_source").get<std::string>();
    c.setup.robot = parseRobot(j.at("robot").dump(), file + ": robot").spec();
    c.setup.params = parseParams(j.at("params").dump(), file + ": params");
    c.setup.method = parseGaitMethod(j.at("method").get<std::string>(), file + ": method");
    c.setup.pattern = parseGaitPattern(j.at("pattern").get<std::string>(), file + ": pattern");
    if (j.contains("world")) c.setup.world = parseWorld(j.at("world").dump(), file + ": world");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file + ": not a complete run configuration: " + io::describeJsonError(e));
  }
  return c;
}

std::string checkpointJsonText(const Checkpoint& c) {
  Json j;
  j["schema"] = kCheckpointSchema;
  j["generation"] = c.generation;
  j["finished"] = c.finished;
  j["elapsed_s"] = c.elapsedSeconds;
  Json files;
  files[run_files::kGenerations] = c.generationLogBytes;
  files[run_files::kIndividuals] = c.walkLogBytes;
  j["files"] = files;
  if (!c.configSha256.empty()) {
    Json sha;
    sha[run_files::kConfig] = c.configSha256;
    sha[run_files::kGenerations] = c.generationLogSha256;
    sha[run_files::kIndividuals] = c.walkLogSha256;
    j["sha256"] = sha;
  }
  j["champion"] = c.champion ? championToJson(*c.champion) : Json();
  j["optimizer"] = Json::parse(c.optimizer.dump());
  return j.dump() + "\n";
}

Checkpoint readCheckpoint(const std::string& dir) {
  const std::string file = filePath(dir, run_files::kCheckpoint);
  const Json j = io::readJsonFile(file);
  try {
    if (io::schemaOf(j) != kCheckpointSchema)
      throw InputError(file + ": schema: must be \"" + std::string(kCheckpointSchema) + "\"");
    Checkpoint c;
    c.generation = io::wholeNumber<int>(j, "generation");
    c.finished = j.at("finished").get<bool>();
    c.elapsedSeconds = j.at("elapsed_s").get<double>();
    c.generationLogBytes = io::wholeNumber<std::uintmax_t>(j.at("files"), run_files::kGenerations);
    c.walkLogBytes = io::wholeNumber<std::uintmax_t>(j.at("files"), run_files::kIndividuals);
    if (j.contains("sha256")) {
      const Json& sha = j.at("sha256");
      c.configSha256 = sha.at(run_files::kConfig).get<std::string>();
      c.generationLogSha256 = sha.at(run_files::kGenerations).get<std::string>();
      c.walkLogSha256 = sha.at(run_files::kIndividuals).get<std::string>();
    }
    if (!j.at("champion").is_null()) c.champion = championFromJson(j.at("champion"));
    c.optimizer = nlohmann::json::parse(j.at("optimizer").dump());
    return c;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file + ": damaged checkpoint: " + io::describeJsonError(e));
  }
}

RunFolderInfo readRunFolderInfo(const std::string& dir) {
  RunFolderInfo info;
  info.config = readRunConfig(dir);
  if (fs::exists(filePath(dir, run_files::kCheckpoint))) {
    const Checkpoint checkpoint = readCheckpoint(dir);
    info.resumable = true;
    info.finished = checkpoint.finished;
    info.nextGeneration = checkpoint.generation;
  } else {
    // A published run keeps its inputs, logs and champion only: nothing can continue it. Its
    // current generation is its last, as a finished run's checkpoint says.
    info.finished = true;
    std::error_code error;
    if (fs::exists(filePath(dir, run_files::kGenerations), error)) {
      const std::vector<GenerationRow> log = readGenerationLog(dir);
      info.nextGeneration = log.empty() ? 0 : log.back().stats.generation;
    }
  }
  return info;
}

}  // namespace leggen

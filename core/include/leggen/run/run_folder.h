// The run folder (docs/run-folder.md), owned here: the file names, the rows of its two CSV logs
// with one format and one parse each, the configuration and checkpoint files, and the readers that
// every other part uses (the run itself, the batch report, the window, replay). Readers only read
// whole lines, so a folder that a run is still writing can be read at any moment.
//
// A new column of a log is a change to this file's row type and to run_folder.cpp alone.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "leggen/ga/optimizer.h"
#include "leggen/run/evaluator.h"

namespace leggen {

/// The file names inside a run folder.
namespace run_files {
inline constexpr const char* kConfig = "config.json";
inline constexpr const char* kGenerations = "generations.csv";
inline constexpr const char* kIndividuals = "individuals.csv";
inline constexpr const char* kChampion = "champion.json";
inline constexpr const char* kCheckpoint = "checkpoint.json";
/// The champion's robot as an ordinary robot file: written beside champion.json when the run's
/// robot has design ranges (co-design), so the evolved body can be opened, replayed and exported.
inline constexpr const char* kChampionRobot = "champion_robot.json";
}  // namespace run_files

/// A run's inputs (config.json).
struct RunConfig {
  WalkSetup setup;
  std::uint64_t seed = 1;  ///< at most kMaxRunSeed
};

/// The largest seed of a run: the command line's --seed and experiment sets' seeds alike.
inline constexpr std::uint64_t kMaxRunSeed = 9223372036854775807ull;  // 2^63 − 1

/// The best walk of a run so far.
struct Champion {
  int generation = -1;
  std::size_t index = 0;
  std::vector<double> genes;
  WalkResult walk;
};

/// One row of individuals.csv: one walk of a generation, as scored (a fitness that was not finite
/// is recorded as the failure fitness).
struct WalkRow {
  int generation = 0;
  std::size_t index = 0;  ///< in the generation's population
  WalkResult walk;        ///< fitness, distance, instability, contacts and outcome
  std::vector<double> genes;
};

/// One row of generations.csv.
struct GenerationRow {
  GenerationStats stats;
  WalkResult champion;        ///< the run's champion so far: its distance, instability, contacts
  double elapsedSeconds = 0;  ///< wall-clock time of the run so far, every session summed
};

/// individuals.csv's header line (with its newline) for a genome of `layout`.
std::string walkLogHeader(const GenomeLayout& layout);
/// One line of individuals.csv (with its newline). Numbers are written shortest-exact.
std::string formatWalkRow(const WalkRow& row);
/// Parses one line (without its newline) of a log whose genome has `genes` genes.
/// @throws InputError starting with `where`.
WalkRow parseWalkRow(std::string_view line, std::size_t genes, const std::string& where);

/// generations.csv's header line (with its newline).
std::string generationLogHeader();
std::string formatGenerationRow(const GenerationRow& row);
/// @throws InputError starting with `where`.
GenerationRow parseGenerationRow(std::string_view line, const std::string& where);

/// Every whole row of the generation log in `dir`. @throws InputError naming the file and line
/// when a whole line is damaged, or the file cannot be read.
std::vector<GenerationRow> readGenerationLog(const std::string& dir);

/// Reads individuals.csv of `dir` as it grows: each call returns the whole rows appended since
/// the last one (a line still being written waits for its newline).
class WalkLogReader {
 public:
  explicit WalkLogReader(std::string dir);
  /// @throws InputError on a damaged header or row, or a file that cannot be read.
  std::vector<WalkRow> readNew();
  /// Rows returned so far.
  std::size_t rowsRead() const { return m_rows; }

 private:
  std::string m_file;
  std::uintmax_t m_offset = 0;  // bytes of whole lines read, the header included
  std::size_t m_genes = 0;
  std::size_t m_rows = 0;
};

/// Every whole row of individuals.csv in `dir`.
std::vector<WalkRow> readWalkLog(const std::string& dir);

/// The champion among `walks`: the first with the highest F (the run's own rule).
std::optional<WalkRow> championOf(const std::vector<WalkRow>& walks);

/// The row of walk `index` of generation `generation`, if the log has one (an unchanged copy of a
/// parent is not walked again and has none). @throws InputError on a damaged log.
std::optional<WalkRow> findWalk(const std::string& dir, int generation, std::size_t index);

/// config.json's text for `config` (`version` is the program's).
std::string runConfigJsonText(const RunConfig& config);
/// @throws InputError naming the file and the field.
RunConfig readRunConfig(const std::string& dir);

/// checkpoint.json: what a run needs to continue exactly where it stopped.
struct Checkpoint {
  int generation = 0;  ///< the generation the next step walks
  bool finished = false;
  double elapsedSeconds = 0;
  std::uintmax_t generationLogBytes = 0, walkLogBytes = 0;  ///< the logs' sizes it saw
  /// SHA-256 (hex) of config.json and of the logs' first generationLogBytes / walkLogBytes
  /// bytes: what the checkpoint vouches for. Empty in checkpoints written before they existed.
  std::string configSha256, generationLogSha256, walkLogSha256;
  std::optional<Champion> champion;
  nlohmann::json optimizer;  ///< the optimizer's saveState()
};
std::string checkpointJsonText(const Checkpoint& checkpoint);
/// @throws InputError naming the file and the field.
Checkpoint readCheckpoint(const std::string& dir);

/// What a run folder holds, for lists and for opening it.
struct RunFolderInfo {
  RunConfig config;
  bool finished = false;
  /// Whether it has a checkpoint to continue from. A published finished run may have only its
  /// config.json and champion.json (and its logs): it is finished, and not resumable.
  bool resumable = false;
  int nextGeneration = 0;  ///< the generation the next step walks (a finished run's last one)
};
/// @throws InputError when `dir` holds no run (no config.json) or its files are damaged.
RunFolderInfo readRunFolderInfo(const std::string& dir);

}  // namespace leggen

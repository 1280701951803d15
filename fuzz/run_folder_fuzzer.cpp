// A run folder (docs/run-folder.md). The input holds up to four files cut by the byte 0x1E
// (ASCII record separator), in this order: config.json, checkpoint.json, generations.csv,
// individuals.csv; a file left out or empty is absent from the folder. On that folder: the
// whole-folder readers readRunFolderInfo, readRunConfig, readCheckpoint, readGenerationLog,
// readWalkLog and findWalk, then WalkLogReader reading individuals.csv as it grows (the first half
// of the bytes, then the rest). Only InputError may escape, and a log that reads whole must read
// the same, row for row, in two steps.
#include <cstdint>
#include <optional>
#include <vector>

#include "fuzz_support.h"
#include "leggen/run/run_folder.h"

using namespace leggen;

namespace {

constexpr std::string_view kSeparator = "\x1e";
constexpr const char* kFiles[] = {run_files::kConfig, run_files::kCheckpoint, run_files::kGenerations,
                                  run_files::kIndividuals};

std::string textOf(const std::vector<WalkRow>& rows) {
  std::string out;
  for (const WalkRow& row : rows) out += formatWalkRow(row);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = fuzz::textOf(data, size);
  const std::vector<std::string_view> parts = fuzz::splitAt(input, kSeparator);
  const std::string dir = fuzz::scratchDir() + "/run";
  static const bool made = std::filesystem::create_directories(dir);
  (void)made;
  std::string walkLog;
  for (std::size_t i = 0; i < std::size(kFiles); ++i) {
    const std::string path = dir + "/" + kFiles[i];
    const std::string_view part = i < parts.size() ? parts[i] : std::string_view();
    if (part.empty())
      fuzz::removeFile(path);
    else
      fuzz::writeFile(path, part);
    if (i == 3) walkLog = part;  // individuals.csv
  }

  fuzz::allowOnly("readRunFolderInfo", [&] { readRunFolderInfo(dir); });
  fuzz::allowOnly("readRunConfig", [&] { readRunConfig(dir); });
  fuzz::allowOnly("readCheckpoint", [&] { readCheckpoint(dir); });
  fuzz::allowOnly("readGenerationLog", [&] { readGenerationLog(dir); });
  std::vector<WalkRow> whole;
  const bool wholeRead = fuzz::allowOnly("readWalkLog", [&] { whole = readWalkLog(dir); });
  if (!whole.empty())
    fuzz::allowOnly("findWalk", [&] { findWalk(dir, whole.back().generation, whole.back().index); });

  // The same log read while it grows: half of it, then the rest.
  if (walkLog.empty()) return 0;
  const std::string path = dir + "/" + run_files::kIndividuals;
  fuzz::writeFile(path, std::string_view(walkLog).substr(0, walkLog.size() / 2));
  WalkLogReader reader(dir);
  std::vector<WalkRow> inSteps;
  const bool stepsRead = fuzz::allowOnly("WalkLogReader::readNew", [&] {
    inSteps = reader.readNew();
    fuzz::appendFile(path, std::string_view(walkLog).substr(walkLog.size() / 2));
    const std::vector<WalkRow> more = reader.readNew();
    inSteps.insert(inSteps.end(), more.begin(), more.end());
  });
  if (wholeRead && !stepsRead) fuzz::fail("a walk log that reads whole fails when read as it grows");
  if (wholeRead && textOf(inSteps) != textOf(whole))
    fuzz::fail("a walk log read as it grows gives other rows than read whole");
  if (wholeRead && reader.rowsRead() != whole.size()) fuzz::fail("WalkLogReader::rowsRead() miscounts");
  return 0;
}

// Champion files (docs/run-folder.md): a genome with everything needed to replay it by itself —
// the robot, the parameters, the method and pattern — and the figures its walk gave.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "leggen/run/evaluator.h"
#include "leggen/run/reference_check.h"

namespace leggen {

struct ChampionFile {
  WalkSetup setup;
  std::vector<double> genes;  ///< in genome-layout order
  WalkResult figures;         ///< what the recorded walk gave
  int generation = 0;
  std::size_t index = 0;
  std::uint64_t seed = 0;
  /// The champion walked again at the reference steps, once the run has finished (or by
  /// `leggen-cli verify`); absent before.
  std::optional<ReferenceCheck> reference;
};

/// The robot the champion walks: the one its design genes describe when the run's robot has
/// design ranges (co-design; no ranges of its own), else the run's robot.
/// @throws InputError on a genome that does not fit the robot.
RobotSpec championRobot(const ChampionFile& champion);

std::string championToJsonText(const ChampionFile& champion, const GenomeLayout& layout);
/// @throws InputError naming the file and the field.
ChampionFile readChampionFile(const std::string& path);
/// The same from JSON text; `source` names it in messages.
ChampionFile parseChampionFile(const std::string& text, const std::string& source);
/// Whether the JSON file at `path` says it is a champion file (its schema). @throws InputError
/// when it cannot be read or is not JSON, so that such a file is named as what it is.
bool isChampionFile(const std::string& path);
/// Writes `champion` to `path` atomically (a temporary file, then a rename).
void writeChampionFile(const ChampionFile& champion, const std::string& path);

}  // namespace leggen

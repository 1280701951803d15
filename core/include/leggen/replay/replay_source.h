// Where replays come from: a champion file (champion.json of a run, docs/run-folder.md), or one
// individual of a run folder by generation and index (its genes and figures from individuals.csv,
// the robot and parameters from the folder's champion.json, which a run writes after its first
// generation). Files only: the run may be in progress. No Qt.
#pragma once

#include <string>

#include "leggen/replay/replay_recording.h"

namespace leggen {

/// The champion in `path` (a champion.json). @throws InputError naming the file and field.
ReplayRequest championReplay(const std::string& path);

/// Individual `index` of generation `generation` of the run in `runDir`.
/// @throws InputError when the folder has no such walk (unchanged copies of a parent are not
/// walked again and have no row: the message says so) or its files are damaged.
ReplayRequest individualReplay(const std::string& runDir, int generation, int index);

}  // namespace leggen

// A genome file (docs/genome-file.md) made into a replay: the file holds genes, method and
// pattern only, so the robot and the parameters are the ones the workbench has now. Nothing was
// recorded for it: the readout ends on what the walk gives.
#pragma once

#include <string>

#include "leggen/replay/replay_recording.h"

namespace leggen::ui {

/// `params` are the Evolution panel's (the messages say so). @throws InputError naming the file:
/// unreadable, or its genes do not fit `robot` with `params` (then the engine's reasons follow:
/// genes missing, unknown, out of bounds).
ReplayRequest genomeReplay(const std::string& path, const RobotSpec& robot, const std::string& robotSource,
                           const Params& params);

}  // namespace leggen::ui

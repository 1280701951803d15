// A gait written out for use elsewhere: its genome file (leggen.genome/1, docs/genome-file.md)
// its trajectory (CSV, leggen/io/trajectory.h) and its joint schedule for a real robot (JSON,
// leggen/export/joint_trajectory.h), from one re-walk. `leggen-cli replay
// --save-genome/--csv` and the workbench's File → Export best gait both use it.
#pragma once

#include <cstddef>
#include <string>

#include "leggen/replay/replay_recording.h"

namespace leggen {

struct GaitExportPaths {
  std::string genome;      ///< genome file to write; empty: none
  std::string trajectory;  ///< trajectory CSV to write; empty: none
  double rateHz = 0.0;  ///< trajectory rows (and joint-trajectory points) per second; 0: every control period
  std::string
      jointTrajectory;  ///< joint schedule JSON to write (leggen/export/joint_trajectory.h); empty: none
};

struct GaitExport {
  ReplayRecording replay;          ///< the re-walk (figures, frames for a video)
  std::size_t trajectoryRows = 0;  ///< rows written to the CSV
};

/// Re-walks `request` once and writes the files `paths` names, each through a temporary file
/// and a rename, only after the walk succeeded. @throws InputError on a bad request or a file
/// that cannot be written.
GaitExport exportGait(const ReplayRequest& request, const GaitExportPaths& paths);

}  // namespace leggen

// A walk re-simulated for the viewport: one SceneFrame per control period (and the rest pose at
// t = 0), each with D, G, B and F of the walk so far. Walks are deterministic, so re-walking a
// genome gives exactly the figures its run recorded. No Qt.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "leggen/replay/scene_frame.h"
#include "leggen/run/evaluator.h"

namespace leggen {

/// What to replay: everything a walk needs, and (if known) the figures it was recorded with.
struct ReplayRequest {
  WalkSetup setup;
  std::vector<double> genes;           ///< in genome-layout order
  std::optional<WalkResult> recorded;  ///< figures from the run (champion.json, individuals.csv)
  std::string label;                   ///< e.g. "champion (generation 60, individual 42)"
  int generation = -1;                 ///< where it came from, if from a run (−1: unknown)
  int index = -1;
};

struct ReplayRecording {
  std::vector<RobotPart> parts;
  std::vector<SceneFrame> frames;  ///< frames[0] is the rest pose at t = 0; then every sample
  WalkResult result;               ///< what the re-walk gave
  /// On a world whose perturbation set is drawn K times per genome (K >= 1): the genome's score over
  /// those worlds (what a run records), while the frames and `result` are its walk on the
  /// nominal world. Unset otherwise.
  std::optional<WalkResult> score;
  /// Whether `result` (or `score`, when set) equals the recorded figures bit for bit (false when
  /// none were recorded).
  bool matchesRecorded = false;
  bool hasRecorded = false;
  double duration() const { return frames.empty() ? 0.0 : frames.back().time; }
  /// The last frame at or before time t (s); clamps to the first and last frames.
  std::size_t frameAt(double t) const;
  /// Per leg, the endpoint positions of the `seconds` before frame `frame`, oldest first (m).
  std::vector<std::vector<std::array<double, 3>>> trailsBefore(std::size_t frame, double seconds) const;
};

/// Re-walks `request` (about 0.2–0.4 s of CPU per 60 s walk) and records every frame. `onSample`,
/// if set, also sees every sample (e.g. a TrajectoryRecorder). One replay walk at a time runs
/// per process (a lock), since QuickStep walks share ODE's process-wide random generator.
/// @throws InputError on an invalid robot, parameters or genome.
ReplayRecording recordReplay(const ReplayRequest& request,
                             const std::function<void(const WalkSample&)>& onSample = {});

/// True when the two walks' D, G, B, F and outcome are equal bit for bit.
bool sameFigures(const WalkResult& a, const WalkResult& b);

}  // namespace leggen

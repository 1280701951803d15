// The Qt part of the command line. Report figures (Qt Charts) and replay videos (OpenGL) are
// drawn by leggen-render, a program next to leggen-cli that links Qt, so that every other command
// and every walk worker runs with the engine alone (and a build without Qt has them all).
// leggen-render runs the same commands with these hooks set; in leggen-cli they are empty and
// the commands hand their Qt work to leggen-render.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "leggen/replay/replay_recording.h"
#include "leggen/run/batch_report.h"
#include "leggen/sim/world_spec.h"

namespace leggen::cli {

/// A video of a replayed walk, as the replay command's flags give it.
struct VideoRequest {
  std::string output;  ///< OUT.mp4, OUT.webm, or a folder for PNG frames
  std::string size = "1280x720";
  double fps = 30.0;
  double start = 0.0;
  double end = -1.0;            ///< < 0: the walk's end
  double cameraHeight = 0.3;    ///< m: where the camera looks, above the body's start
  double cameraDistance = 1.0;  ///< m
  WorldSpec world;              ///< the ground the walk was on, drawn under it (flat: the plane)
};

struct VideoOutcome {
  int frames = 0;
  int width = 0, height = 0;
  std::string written;   ///< the file, or the folder of PNG frames
  bool encoded = false;  ///< a video file (false: PNG frames)
  std::string note;      ///< e.g. why frames were written instead of a video
};

struct QtPart {
  /// Draws the report's figures into `dir` (PNG and SVG); returns their names.
  std::function<std::vector<std::string>(const BatchReport& report, const std::string& dir)>
      drawReportFigures;
  /// Draws the figures of the robustness folder `dir` (its walks.csv) into `figuresDir`; returns
  /// their names.
  std::function<std::vector<std::string>(const std::string& dir, const std::string& figuresDir)>
      drawRobustnessFigures;
  /// The request's problems for a walk of `duration` s (empty when fine), before anything is walked.
  std::function<std::string(const VideoRequest& request, double duration)> checkVideo;
  /// Finds a display for OpenGL; may run the command `replayArgs` again under xvfb-run.
  std::function<void(const Args& replayArgs)> prepareVideo;
  std::function<VideoOutcome(const ReplayRecording& recording, const std::string& label,
                             const VideoRequest& request)>
      renderVideo;
};

/// The hooks of this process (set by leggen-render's main; empty in leggen-cli).
QtPart& qtPart();

/// leggen-render next to this program, or empty when this build has none.
std::string renderProgram();
/// Replaces this process by `leggen-render command args…`.
/// @throws InputError naming `what` when there is no leggen-render.
[[noreturn]] void execRenderProgram(const std::string& command, const Args& args, const std::string& what);
/// Figures into `figuresDir`: drawn here by `draw` when this process is leggen-render (`draw` is
/// set), else by running `leggen-render command args…`; without leggen-render, a note says why
/// there are none. Prints how many were drawn. @throws std::runtime_error when leggen-render fails.
void drawFigures(const std::function<std::vector<std::string>()>& draw, const std::string& figuresDir,
                 const std::string& command, const Args& args);
/// Runs `leggen-render command args…` and waits; returns its exit status, or −1 when there is
/// no leggen-render.
int runRenderProgram(const std::string& command, const Args& args);

}  // namespace leggen::cli

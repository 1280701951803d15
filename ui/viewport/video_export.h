// Video of a replay: frames rendered offscreen (OffscreenRenderer) at a chosen size and frame
// rate, encoded by ffmpeg (MP4 with H.264, or WebM with VP8) when it is installed, or written as a
// PNG sequence when it is not. ffmpeg runs with an argument list (no shell) and reads raw frames
// on its standard input; it writes to a temporary file that is renamed into place at the end, so
// a failed export never leaves a broken file where the user asked for one.
#pragma once

#include <QSize>
#include <QString>

#include <functional>

#include "leggen/replay/replay_recording.h"
#include "leggen/sim/terrain.h"
#include "viewport/camera.h"

namespace leggen::ui {

struct VideoSettings {
  QString output;         ///< OUT.mp4, OUT.webm, or a folder for PNG frames
  QSize size{1280, 720};  ///< pixels; even (video codecs need it), 16 to 4096
  double fps = 30.0;      ///< frames per second of walk time, 1 to 120
  double start = 0.0;     ///< s of walk time
  double end = -1.0;      ///< s; < 0: the walk's end
  OrbitCamera camera;     ///< the view (its target follows the body when `follow`)
  bool follow = true;
  bool trails = true;
  bool contacts = true;
  const Terrain* terrain = nullptr;  ///< the ground to draw (a world's); null: the flat plane
  QString ffmpeg;                    ///< program; empty: findFfmpeg()
};

struct VideoResult {
  int frames = 0;
  QString written;       ///< the file, or the folder of PNG frames
  bool encoded = false;  ///< a video file (false: PNG frames)
  QString note;          ///< e.g. why frames were written instead of a video
};

/// The ffmpeg program: $LEGGEN_FFMPEG if set (an empty or missing path means "none"), else
/// `ffmpeg` on the PATH. Empty when there is none.
QString findFfmpeg();

/// "WxH" → size; empty string on success, else the problem ("--size: ...").
QString parseVideoSize(const QString& text, QSize* size);
/// Every problem of `settings` (size, rate, times, output folder writable, existing non-empty
/// frame folder) as one message; empty when fine. Checks before anything is rendered.
QString checkVideoSettings(const VideoSettings& settings, double duration);
/// Frames a video of [start, end] at fps has: floor((end − start)·fps) + 1.
int videoFrameCount(const VideoSettings& settings, double duration);

/// Renders and writes the video. `progress(done, total)` may return false to cancel.
/// @throws InputError for bad settings, std::runtime_error when rendering or encoding fails.
VideoResult exportVideo(const ReplayRecording& recording, const QString& label, const VideoSettings& settings,
                        const std::function<bool(int, int)>& progress = {});

}  // namespace leggen::ui

#include <QGuiApplication>
#include <QStandardPaths>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "render/render_hooks.h"
#include "viewport/video_export.h"

namespace leggen::render {
namespace {

ui::VideoSettings settingsOf(const cli::VideoRequest& request, std::string* problem) {
  ui::VideoSettings s;
  s.output = QString::fromStdString(request.output);
  if (const QString p = ui::parseVideoSize(QString::fromStdString(request.size), &s.size); !p.isEmpty())
    *problem = p.toStdString();
  s.fps = request.fps;
  s.start = request.start;
  s.end = request.end;
  s.camera.setPreset(ui::OrbitCamera::Preset::ThreeQuarter,
                     QVector3D(0.0f, static_cast<float>(request.cameraHeight), 0.0f),
                     static_cast<float>(request.cameraDistance));
  return s;
}

}  // namespace

std::string checkVideo(const cli::VideoRequest& request, double duration) {
  std::string problem;
  const ui::VideoSettings settings = settingsOf(request, &problem);
  if (!problem.empty()) return problem;
  return ui::checkVideoSettings(settings, duration).toStdString();
}

// OpenGL needs a display. Without one, the command runs itself again under a private virtual X
// server (xvfb-run -a picks a free display number), which exits with the command's status.
void prepareVideo(const cli::Args& replayArgs) {
  const bool display =
      !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
  const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
  if (!display && (platform.isEmpty() || platform == "xcb")) {
    if (qEnvironmentVariableIsSet("LEGGEN_UNDER_XVFB"))
      throw std::runtime_error("--video: the virtual X server started no display");
    const QString xvfbRun = QStandardPaths::findExecutable("xvfb-run");
    if (xvfbRun.isEmpty())
      throw std::runtime_error(
          "--video needs OpenGL, and there is no display (DISPLAY is not set) and no "
          "xvfb-run to start a virtual one (apt-get install xvfb xauth)");
    std::error_code ec;
    const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    if (ec)
      throw std::runtime_error("--video: cannot find this program's path to run it under xvfb-run: " +
                               ec.message());
    std::vector<std::string> argv{xvfbRun.toStdString(), "-a", "-s", "-screen 0 640x480x24", self, "replay"};
    argv.insert(argv.end(), replayArgs.begin(), replayArgs.end());
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    std::fflush(stdout);
    setenv("LEGGEN_UNDER_XVFB", "1", 1);
    execv(cargv[0], cargv.data());
    throw std::runtime_error("--video: cannot run " + argv[0]);
  }
  startApplication(false);
}

cli::VideoOutcome renderVideo(const ReplayRecording& recording, const std::string& label,
                              const cli::VideoRequest& request) {
  std::string problem;
  ui::VideoSettings settings = settingsOf(request, &problem);
  // The walk's world under it, as File → Export video in the window draws it.
  const std::optional<Terrain> terrain =
      isFlat(request.world) ? std::nullopt : std::optional<Terrain>(std::in_place, request.world);
  if (terrain) settings.terrain = &*terrain;
  const ui::VideoResult r = ui::exportVideo(recording, QString::fromStdString(label), settings);
  return {r.frames,  settings.size.width(), settings.size.height(), r.written.toStdString(),
          r.encoded, r.note.toStdString()};
}

}  // namespace leggen::render

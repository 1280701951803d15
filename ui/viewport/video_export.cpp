#include "viewport/video_export.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "leggen/common/error.h"
#include "viewport/offscreen_renderer.h"
#include "viewport/readout.h"

namespace leggen::ui {
namespace {

enum class Kind { Mp4, WebM, Frames };

Kind kindOf(const QString& output) {
  if (output.endsWith(".mp4", Qt::CaseInsensitive)) return Kind::Mp4;
  if (output.endsWith(".webm", Qt::CaseInsensitive)) return Kind::WebM;
  return Kind::Frames;
}

// Where PNG frames go when a video was asked for but cannot be encoded: OUT.mp4 → OUT_frames/.
QString framesFolderFor(const QString& output) {
  if (kindOf(output) == Kind::Frames) return output;
  const QFileInfo info(output);
  return info.dir().filePath(info.completeBaseName() + "_frames");
}

QString checkFolder(const QString& folder) {
  const QFileInfo info(folder);
  if (info.exists() && !info.isDir()) return QStringLiteral("%1: exists and is not a folder").arg(folder);
  if (info.exists() && !QDir(folder).isEmpty())
    return QStringLiteral("%1: the folder exists and is not empty (frames go into a new or empty folder)")
        .arg(folder);
  const QFileInfo parent(info.absolutePath());
  if (!parent.isDir()) return QStringLiteral("%1: the folder %2 does not exist").arg(folder, info.path());
  if (!parent.isWritable())
    return QStringLiteral("%1: the folder %2 is not writable").arg(folder, info.path());
  return {};
}

}  // namespace

QString findFfmpeg() {
  if (qEnvironmentVariableIsSet("LEGGEN_FFMPEG")) {
    const QString path = qEnvironmentVariable("LEGGEN_FFMPEG");
    return !path.isEmpty() && QFileInfo(path).isExecutable() ? path : QString();
  }
  return QStandardPaths::findExecutable("ffmpeg");
}

QString parseVideoSize(const QString& text, QSize* size) {
  static const QRegularExpression pattern("^(\\d{1,5})[xX](\\d{1,5})$");
  const auto m = pattern.match(text.trimmed());
  if (!m.hasMatch())
    return QStringLiteral("--size: must be WIDTHxHEIGHT in pixels, e.g. 1280x720, got '%1'").arg(text);
  *size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
  return {};
}

int videoFrameCount(const VideoSettings& s, double duration) {
  const double end = s.end < 0 ? duration : std::min(s.end, duration);
  return static_cast<int>(std::floor((end - s.start) * s.fps + 1e-9)) + 1;
}

QString checkVideoSettings(const VideoSettings& s, double duration) {
  QStringList problems;
  const int w = s.size.width(), h = s.size.height();
  if (w < 16 || h < 16 || w > 4096 || h > 4096)
    problems << QStringLiteral("--size: width and height must be 16 to 4096 pixels, got %1x%2").arg(w).arg(h);
  else if (w % 2 || h % 2)
    problems << QStringLiteral("--size: width and height must be even (video codecs need it), got %1x%2")
                    .arg(w)
                    .arg(h);
  if (!(s.fps >= 1.0 && s.fps <= 120.0))
    problems << QStringLiteral("--fps: must be 1 to 120, got %1").arg(s.fps);
  const double end = s.end < 0 ? duration : s.end;
  if (!(s.start >= 0.0) || !(end > s.start) || s.start >= duration)
    problems << QStringLiteral("the time range %1 to %2 s is not inside the walk (0 to %3 s)")
                    .arg(s.start)
                    .arg(end)
                    .arg(duration);
  if (s.output.isEmpty()) {
    problems << QStringLiteral("no output given");
  } else if (kindOf(s.output) == Kind::Frames) {
    if (const QString p = checkFolder(s.output); !p.isEmpty()) problems << p;
  } else {
    const QFileInfo info(s.output);
    const QFileInfo parent(info.absolutePath());
    if (info.isDir())
      problems << QStringLiteral("%1: is a folder").arg(s.output);
    else if (!parent.isDir())
      problems << QStringLiteral("%1: the folder %2 does not exist").arg(s.output, info.path());
    else if (!parent.isWritable())
      problems << QStringLiteral("%1: the folder %2 is not writable").arg(s.output, info.path());
    else if (info.exists() && !info.isWritable())
      problems << QStringLiteral("%1: is not writable").arg(s.output);
  }
  return problems.join("\n");
}

VideoResult exportVideo(const ReplayRecording& recording, const QString& label, const VideoSettings& settings,
                        const std::function<bool(int, int)>& progress) {
  if (const QString p = checkVideoSettings(settings, recording.duration()); !p.isEmpty())
    throw InputError(p.toStdString());
  VideoResult result;
  const Kind asked = kindOf(settings.output);
  const QString ffmpeg =
      asked == Kind::Frames ? QString() : (settings.ffmpeg.isEmpty() ? findFfmpeg() : settings.ffmpeg);
  const bool encode = asked != Kind::Frames && !ffmpeg.isEmpty();
  const QString framesDir = framesFolderFor(settings.output);
  if (asked != Kind::Frames && !encode) {
    result.note =
        QStringLiteral("ffmpeg is not installed (apt-get install ffmpeg): wrote PNG frames instead");
    if (const QString p = checkFolder(framesDir); !p.isEmpty()) throw InputError(p.toStdString());
  }

  OffscreenRenderer renderer;
  QString error;
  if (!renderer.create(settings.size, &error)) throw std::runtime_error(error.toStdString());

  // Output goes to a temporary place first: ffmpeg to OUT.part, frames to a temporary folder.
  const QString partial = settings.output + ".part";
  QProcess process;
  std::unique_ptr<QTemporaryDir> tempFrames;
  if (encode) {
    QStringList args{
        "-hide_banner", "-loglevel",
        "error",        "-y",
        "-f",           "rawvideo",
        "-pix_fmt",     "bgra",
        "-s",           QStringLiteral("%1x%2").arg(settings.size.width()).arg(settings.size.height()),
        "-r",           QString::number(settings.fps),
        "-i",           "-"};
    if (asked == Kind::Mp4)
      args << "-c:v"
           << "libx264"
           << "-preset"
           << "veryfast"
           << "-crf"
           << "23"
           << "-pix_fmt"
           << "yuv420p"
           << "-movflags"
           << "+faststart"
           << "-f"
           << "mp4";
    else
      args << "-c:v"
           << "libvpx"
           << "-deadline"
           << "realtime"
           << "-cpu-used"
           << "8"
           << "-b:v"
           << "2M"
           << "-pix_fmt"
           << "yuv420p"
           << "-f"
           << "webm";
    args << partial;
    process.setProcessChannelMode(QProcess::SeparateChannels);
    process.start(ffmpeg, args);
    if (!process.waitForStarted(10000)) throw std::runtime_error("cannot start " + ffmpeg.toStdString());
  } else {
    tempFrames =
        std::make_unique<QTemporaryDir>(QFileInfo(framesDir).absolutePath() + "/.leggen-frames-XXXXXX");
    if (!tempFrames->isValid())
      throw InputError((framesDir + ": cannot create a folder beside it").toStdString());
  }

  // Render every frame at t = start + k / fps, with trails, contacts and the readout.
  const int total = videoFrameCount(settings, recording.duration());
  OrbitCamera camera = settings.camera;
  const float height = camera.target().y();
  SceneView view;
  view.parts = &recording.parts;
  view.showTrails = settings.trails;
  view.showContacts = settings.contacts;
  view.terrain = settings.terrain;
  const auto abortEncoding = [&] {
    if (!encode) return;
    process.kill();
    process.waitForFinished();
    QFile::remove(partial);
  };
  for (int k = 0; k < total; ++k) {
    const std::size_t index = recording.frameAt(settings.start + k / settings.fps);
    const SceneFrame& frame = recording.frames[index];
    const auto trails = recording.trailsBefore(index, 3.0);
    view.frame = &frame;
    view.trails = &trails;
    view.hud = readoutLines(recording, index);
    if (!label.isEmpty()) view.hud.prepend(label);
    if (settings.follow && !frame.parts.empty())
      camera.setTarget(QVector3D(static_cast<float>(frame.parts[0].p_W[0]), height,
                                 static_cast<float>(frame.parts[0].p_W[2])));
    const QImage image = renderer.render(view, camera);
    bool ok = true;
    if (encode) {
      const QImage bgra = image.convertToFormat(QImage::Format_ARGB32);  // bytes B, G, R, A
      process.write(reinterpret_cast<const char*>(bgra.constBits()), bgra.sizeInBytes());
      while (ok && process.bytesToWrite() > (8 << 20)) ok = process.waitForBytesWritten(30000);
      ok = ok && process.state() == QProcess::Running;
    } else {
      ok = image.save(
          QDir(tempFrames->path()).filePath(QStringLiteral("frame_%1.png").arg(k, 5, 10, QChar('0'))));
    }
    if (!ok) {
      const std::string why = encode ? process.readAllStandardError().toStdString() : std::string();
      abortEncoding();
      throw std::runtime_error(encode ? "ffmpeg stopped: " + why
                                      : "cannot write a PNG frame in " + tempFrames->path().toStdString());
    }
    if (progress && !progress(k + 1, total)) {
      abortEncoding();
      throw std::runtime_error("cancelled");
    }
  }
  result.frames = total;

  // Finish: wait for ffmpeg and rename its file into place, or move the frames folder there.
  if (encode) {
    process.closeWriteChannel();
    process.waitForFinished(-1);
    if (process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0) {
      QFile::remove(partial);
      throw std::runtime_error("ffmpeg failed: " + process.readAllStandardError().trimmed().toStdString());
    }
    std::error_code ec;
    std::filesystem::rename(partial.toStdString(), settings.output.toStdString(), ec);
    if (ec) {
      QFile::remove(partial);
      throw InputError((settings.output + ": cannot be written: ").toStdString() + ec.message());
    }
    result.written = settings.output;
    result.encoded = true;
  } else {
    QDir().rmdir(framesDir);  // an empty folder the user chose
    if (!QDir().rename(tempFrames->path(), framesDir))
      throw InputError((framesDir + ": cannot be written").toStdString());
    tempFrames->setAutoRemove(false);
    result.written = framesDir;
  }
  return result;
}

}  // namespace leggen::ui

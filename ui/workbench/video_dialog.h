// Asking where and how to write a video of the replay: the file (or a folder for PNG frames
// when ffmpeg is missing), then its size and frame rate.
#pragma once

#include <QDialog>

#include <optional>

#include "viewport/video_export.h"

class QComboBox;
class QSpinBox;

namespace leggen::ui {

/// The size and frame-rate part.
class VideoDialog : public QDialog {
  Q_OBJECT

 public:
  /// `haveFfmpeg` false adds a note that frames are written as PNG files.
  VideoDialog(bool haveFfmpeg, QWidget* parent = nullptr);

  /// The size typed or picked ("1280x720"), and the frame rate.
  QString sizeText() const;
  int fps() const;

 private:
  QComboBox* m_size;
  QSpinBox* m_fps;
};

/// Asks for the output file under `folder`, then for the size and frame rate. Nothing when the
/// user cancels; a size that cannot be read sets `error` and gives nothing.
std::optional<VideoSettings> askForVideo(QWidget* parent, const QString& folder, QString* error);

}  // namespace leggen::ui

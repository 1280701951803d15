// Asking where and how to write a video of the replay: the file (or a folder for PNG frames
// when ffmpeg is missing), then its size, frame rate and the part of the walk to render. The
// dialog names the walk it renders, so a video of the wrong walk is not made by mistake.
#pragma once

#include <QDialog>

#include <optional>

#include "viewport/video_export.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace leggen::ui {

/// The size, frame-rate and time-range part.
class VideoDialog : public QDialog {
  Q_OBJECT

 public:
  /// `haveFfmpeg` false adds a note that frames are written as PNG files. `walk` names the walk
  /// being replayed; `duration` is its length (s).
  VideoDialog(bool haveFfmpeg, const QString& walk, double duration, QWidget* parent = nullptr);

  /// The size typed or picked ("1280x720"), and the frame rate.
  QString sizeText() const;
  int fps() const;
  /// The part of the walk to render, s.
  double start() const;
  double end() const;
  /// What will be rendered ("91 frames of 3.00 s of champion …").
  QString summary() const;
  QDoubleSpinBox* startBox() { return m_start; }
  QDoubleSpinBox* endBox() { return m_end; }

 private:
  void update();

  QComboBox* m_size;
  QSpinBox* m_fps;
  QDoubleSpinBox* m_start;
  QDoubleSpinBox* m_end;
  QLabel* m_summary;
  QString m_walk;
};

/// Asks for the output file under `folder`, then for the size, frame rate and range of the walk
/// `walk` (`duration` s long). Nothing when the user cancels; a size that cannot be read sets
/// `error` and gives nothing.
std::optional<VideoSettings> askForVideo(QWidget* parent, const QString& folder, const QString& walk,
                                         double duration, QString* error);

}  // namespace leggen::ui

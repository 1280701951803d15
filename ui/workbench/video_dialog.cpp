#include "workbench/video_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

namespace leggen::ui {

VideoDialog::VideoDialog(bool haveFfmpeg, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Video settings"));
  auto* form = new QFormLayout(this);
  m_size = new QComboBox(this);
  m_size->setObjectName("videoSize");
  for (const char* s : {"640x360", "1280x720", "1920x1080", "800x800"}) m_size->addItem(s);
  m_size->setCurrentIndex(1);
  m_size->setEditable(true);
  m_fps = new QSpinBox(this);
  m_fps->setObjectName("videoFps");
  m_fps->setRange(1, 120);
  m_fps->setValue(30);
  m_fps->setSuffix(tr(" frames/s"));
  form->addRow(tr("Size (pixels)"), m_size);
  form->addRow(tr("Frame rate"), m_fps);
  if (!haveFfmpeg) form->addRow(new QLabel(tr("ffmpeg is not installed: frames are written as PNG files.")));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString VideoDialog::sizeText() const { return m_size->currentText(); }
int VideoDialog::fps() const { return m_fps->value(); }

std::optional<VideoSettings> askForVideo(QWidget* parent, const QString& folder, QString* error) {
  const bool haveFfmpeg = !findFfmpeg().isEmpty();
  const QString filter =
      haveFfmpeg ? QObject::tr("MP4 video (*.mp4);;WebM video (*.webm);;PNG frames (a new folder) (*)")
                 : QObject::tr("PNG frames (a new folder) (*)");
  const QString path = QFileDialog::getSaveFileName(parent, QObject::tr("Export video"),
                                                    folder + (haveFfmpeg ? "/replay.mp4" : "/replay_frames"),
                                                    filter, nullptr, QFileDialog::DontConfirmOverwrite);
  if (path.isEmpty()) return std::nullopt;
  VideoDialog dialog(haveFfmpeg, parent);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  VideoSettings video;
  video.output = path;
  video.fps = dialog.fps();
  if (const QString problem = parseVideoSize(dialog.sizeText(), &video.size); !problem.isEmpty()) {
    *error = problem;
    return std::nullopt;
  }
  return video;
}

}  // namespace leggen::ui

#include "workbench/video_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

#include <cmath>

namespace leggen::ui {

VideoDialog::VideoDialog(bool haveFfmpeg, const QString& walk, double duration, QWidget* parent)
    : QDialog(parent), m_walk(walk) {
  setWindowTitle(tr("Video settings"));
  setObjectName("videoDialog");
  auto* form = new QFormLayout(this);
  auto* what = new QLabel(tr("Renders: %1").arg(walk.isEmpty() ? tr("the walk being replayed") : walk), this);
  what->setObjectName("videoWalk");
  what->setWordWrap(true);
  form->addRow(what);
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
  auto seconds = [this, duration](const char* name, double value) {
    auto* box = new QDoubleSpinBox(this);
    box->setObjectName(name);
    box->setRange(0.0, duration);
    box->setDecimals(2);
    box->setSingleStep(0.5);
    box->setSuffix(tr(" s"));
    box->setValue(value);
    return box;
  };
  m_start = seconds("videoStart", 0.0);
  m_end = seconds("videoEnd", duration);
  m_summary = new QLabel(this);
  m_summary->setObjectName("videoSummary");
  form->addRow(tr("Size (pixels)"), m_size);
  form->addRow(tr("Frame rate"), m_fps);
  form->addRow(tr("From"), m_start);
  form->addRow(tr("To"), m_end);
  form->addRow(m_summary);
  if (!haveFfmpeg) form->addRow(new QLabel(tr("ffmpeg is not installed: frames are written as PNG files.")));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(m_start, &QDoubleSpinBox::valueChanged, this, &VideoDialog::update);
  connect(m_end, &QDoubleSpinBox::valueChanged, this, &VideoDialog::update);
  connect(m_fps, &QSpinBox::valueChanged, this, &VideoDialog::update);
  update();
}

QString VideoDialog::sizeText() const { return m_size->currentText(); }
int VideoDialog::fps() const { return m_fps->value(); }
double VideoDialog::start() const { return m_start->value(); }
double VideoDialog::end() const { return m_end->value(); }
QString VideoDialog::summary() const { return m_summary->text(); }

void VideoDialog::update() {
  QPushButton* ok = findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
  if (end() <= start()) {
    m_summary->setText(tr("The end must come after the start."));
    ok->setEnabled(false);
    return;
  }
  VideoSettings range;
  range.start = start();
  range.end = end();
  range.fps = fps();
  m_summary->setText(tr("%1 frames: %2 s to %3 s of the walk")
                         .arg(videoFrameCount(range, end()))
                         .arg(start(), 0, 'f', 2)
                         .arg(end(), 0, 'f', 2));
  ok->setEnabled(true);
}

std::optional<VideoSettings> askForVideo(QWidget* parent, const QString& folder, const QString& walk,
                                         double duration, QString* error) {
  const bool haveFfmpeg = !findFfmpeg().isEmpty();
  const QString filter =
      haveFfmpeg ? QObject::tr("MP4 video (*.mp4);;WebM video (*.webm);;PNG frames (a new folder) (*)")
                 : QObject::tr("PNG frames (a new folder) (*)");
  const QString path = QFileDialog::getSaveFileName(parent, QObject::tr("Export video"),
                                                    folder + (haveFfmpeg ? "/replay.mp4" : "/replay_frames"),
                                                    filter, nullptr, QFileDialog::DontConfirmOverwrite);
  if (path.isEmpty()) return std::nullopt;
  VideoDialog dialog(haveFfmpeg, walk, duration, parent);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  VideoSettings video;
  video.output = path;
  video.fps = dialog.fps();
  video.start = dialog.start();
  // The whole walk stays "to the end", exactly as the command line's default.
  video.end = dialog.end() >= duration ? -1.0 : dialog.end();
  if (const QString problem = parseVideoSize(dialog.sizeText(), &video.size); !problem.isEmpty()) {
    *error = problem;
    return std::nullopt;
  }
  return video;
}

}  // namespace leggen::ui

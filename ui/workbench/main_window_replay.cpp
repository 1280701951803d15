// The main window's replays and exports: the champion or any walk replayed in the viewport, the
// best gait, a video of the replay, the viewport as an image, and the charts as figures.
#include "workbench/main_window.h"

#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QProgressDialog>
#include <QSaveFile>
#include <QSettings>
#include <QStatusBar>

#include <algorithm>
#include <cmath>

#include "charts/chart_export.h"
#include "leggen/common/error.h"
#include "leggen/common/version.h"
#include "leggen/export/robot_export.h"
#include "leggen/replay/gait_export.h"
#include "leggen/replay/replay_source.h"
#include "leggen/run/batch_report.h"
#include "leggen/run/champion_file.h"
#include "viewport/replay_bar.h"
#include "viewport/video_export.h"
#include "viewport/viewport_panel.h"
#include "viewport/viewport_widget.h"
#include "workbench/batch_dialog.h"
#include "workbench/charts_panel.h"
#include "workbench/dock_layout.h"
#include "workbench/documentation.h"
#include "workbench/evolution_panel.h"
#include "workbench/file_kind.h"
#include "workbench/genome_replay.h"
#include "workbench/published_batch.h"
#include "workbench/recent_files.h"
#include "workbench/robot_panel.h"
#include "workbench/robot_presets.h"
#include "workbench/robustness_panel.h"
#include "workbench/run_status_bar.h"
#include "workbench/runs_panel.h"
#include "workbench/shortcuts_dialog.h"
#include "workbench/video_dialog.h"
#include "workbench/walk_cost_probe.h"

namespace leggen::ui {

QString MainWindow::nothingToReplay() const {
  if (m_shownBatch.isEmpty()) return tr("No run yet: start one (F5) or open a run folder.");
  if (m_batchChampionDir.isEmpty())
    return tr("The batch %1 has no run folders here (a published summary): there is nothing to replay.")
        .arg(QFileInfo(m_shownBatch).fileName());
  return tr("The charts show the batch %1: pick one of its runs in the Runs panel to replay its walks.")
      .arg(QFileInfo(m_shownBatch).fileName());
}

bool MainWindow::replayChampion() {
  // A batch shown: its best champion.
  const QString dir = m_chartsDir.isEmpty() ? m_batchChampionDir : m_chartsDir;
  if (dir.isEmpty()) {
    showError(tr("Cannot replay"), nothingToReplay());
    return false;
  }
  try {
    ReplayRequest request = championReplay(QDir(dir).filePath(run_files::kChampion).toStdString());
    m_followedGeneration = request.generation;
    m_followedIndex = request.index;
    m_viewportPanel->startReplay(std::move(request));
    m_robustnessPick.reset();  // the champion, as for Robustness…
    return true;
  } catch (const InputError& e) {
    showError(tr("Cannot replay the champion"), QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::replayIndividual(int generation, int index) {
  if (m_chartsDir.isEmpty()) {
    showError(tr("Cannot replay"), nothingToReplay());
    return false;
  }
  try {
    m_viewportPanel->startReplay(individualReplay(m_chartsDir.toStdString(), generation, index));
    m_robustnessPick = RobustnessPick{m_chartsDir, generation, index, std::nullopt};
    return true;
  } catch (const InputError& e) {
    showError(tr("Cannot replay"), QString::fromUtf8(e.what()));
    return false;
  }
}

RobustnessSubject MainWindow::shownSubject() const {
  // Named as `leggen-cli robustness PATH` names a champion given by its path; labelled as it
  // labels a lone champion.
  const auto labelled = [](RobustnessSubject s) {
    s.label = s.setup.robot.name + " " + toString(s.setup.method);
    return s;
  };
  if (m_robustnessPick && m_robustnessPick->genome) {
    const ReplayRequest& r = *m_robustnessPick->genome;
    return labelled({m_robustnessPick->path.toStdString(), "", r.setup, r.genes});
  }
  if (m_robustnessPick && m_robustnessPick->generation >= 0) {
    ReplayRequest r = individualReplay(m_robustnessPick->path.toStdString(), m_robustnessPick->generation,
                                       m_robustnessPick->index);
    return labelled({tr("%1 generation %2 individual %3")
                         .arg(m_robustnessPick->path)
                         .arg(m_robustnessPick->generation)
                         .arg(m_robustnessPick->index)
                         .toStdString(),
                     "", std::move(r.setup), std::move(r.genes)});
  }
  if (m_robustnessPick) return robustnessSubjects(m_robustnessPick->path.toStdString()).at(0);
  // A batch shown: its best champion.
  const QString dir = m_chartsDir.isEmpty() ? m_batchChampionDir : m_chartsDir;
  if (dir.isEmpty()) throw InputError(nothingToReplay().toStdString());
  if (!QFileInfo::exists(QDir(dir).filePath(run_files::kChampion)))
    throw InputError(tr("%1 has no champion yet (it is written when the first generation is recorded)")
                         .arg(dir)
                         .toStdString());
  return robustnessSubjects(dir.toStdString()).at(0);
}

bool MainWindow::measureRobustness() {
  auto* dock = findChild<QDockWidget*>("robustnessDock");
  dock->show();
  dock->raise();
  if (m_robustnessPanel->busy()) {
    statusBar()->showMessage(
        tr("A robustness measurement is going: stop it first to measure another champion"), 8000);
    return false;
  }
  try {
    m_robustnessPanel->setSubject(shownSubject());
    return true;
  } catch (const std::exception& e) {
    m_robustnessPanel->setSubjectProblem(QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::exportBestGait(const QString& genomePath) {
  const QFileInfo genome(genomePath);
  const QString csvPath = genome.dir().filePath(genome.completeBaseName() + ".csv");
  const QString schedulePath = genome.dir().filePath(genome.completeBaseName() + ".joint_trajectory.json");
  try {
    if (m_chartsDir.isEmpty()) throw InputError("no run yet: start one (F5) or open a run folder");
    const ReplayRequest best = championReplay(QDir(m_chartsDir).filePath(run_files::kChampion).toStdString());
    const GaitExport written =
        exportGait(best, {genomePath.toStdString(), csvPath.toStdString(), 0.0, schedulePath.toStdString()});
    m_lastMessage = tr("Exported the best gait: %1, %2 and %3 (%4 rows)")
                        .arg(genomePath, csvPath, schedulePath)
                        .arg(written.trajectoryRows);
    statusBar()->showMessage(m_lastMessage, 8000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot export the best gait"), QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::exportVideo(const VideoSettings& settings) {
  const auto recording = m_viewportPanel->recording();
  if (!recording) {
    showError(tr("Cannot export video"),
              tr("Nothing is being replayed: replay the champion or pick a walk in the scatter first."));
    return false;
  }
  const QString label = m_viewportPanel->replayRequest()
                            ? QString::fromStdString(m_viewportPanel->replayRequest()->label)
                            : QString();
  QProgressDialog progress(tr("Rendering video frames…"), tr("Cancel"), 0, 1, this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(300);
  try {
    const VideoResult r = leggen::ui::exportVideo(*recording, label, settings, [&](int done, int total) {
      progress.setMaximum(total);
      progress.setValue(done);
      return !progress.wasCanceled();
    });
    const double end = settings.end < 0 ? recording->duration() : settings.end;
    m_lastMessage = tr("Exported %1 frames of %2 (%3 to %4 s) to %5%6")
                        .arg(r.frames)
                        .arg(label.isEmpty() ? tr("the replay") : label)
                        .arg(settings.start, 0, 'f', 2)
                        .arg(end, 0, 'f', 2)
                        .arg(r.written, r.note.isEmpty() ? QString() : " (" + r.note + ")");
    statusBar()->showMessage(m_lastMessage, 10000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot export video"), QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::exportVideoInteractively() {
  if (!m_viewportPanel->recording()) {
    showError(tr("Cannot export video"),
              tr("Nothing is being replayed: replay the champion or pick a walk in the scatter first."));
    return;
  }
  QSettings settings;
  const QString base =
      settings.value("paths/videos", m_chartsDir.isEmpty() ? QDir::homePath() : m_chartsDir).toString();
  QString problem;
  const auto request = m_viewportPanel->replayRequest();
  std::optional<VideoSettings> video =
      askForVideo(this, base, request ? QString::fromStdString(request->label) : QString(),
                  m_viewportPanel->recording()->duration(), &problem);
  if (!problem.isEmpty()) showError(tr("Cannot export video"), problem);
  if (!video) return;
  settings.setValue("paths/videos", QFileInfo(video->output).absolutePath());
  if (ViewportWidget* v = m_viewportPanel->viewport()) {
    video->camera = v->camera();
    video->follow = v->follow();
    video->trails = v->showTrails();
    video->contacts = v->showContacts();
    video->terrain = v->terrain();
  }
  exportVideo(*video);
}

bool MainWindow::saveViewportImage(const QString& path) {
  ViewportWidget* view = m_viewportPanel->viewport();
  const QImage image = view ? view->grabFramebuffer() : QImage();
  if (image.isNull()) {
    showError(tr("Cannot save the image"), tr("The 3D view is not available (no OpenGL)."));
    return false;
  }
  QSaveFile file(path);  // written beside, renamed into place: a failure leaves no broken file
  if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit()) {
    showError(tr("Cannot save the image"), tr("%1: %2").arg(path, file.errorString()));
    return false;
  }
  m_lastMessage = tr("Saved the viewport (%1×%2) to %3").arg(image.width()).arg(image.height()).arg(path);
  statusBar()->showMessage(m_lastMessage, 10000);
  return true;
}

void MainWindow::exportChart(bool fitness) {
  QSettings settings;
  const QString base =
      settings.value("paths/charts", m_runDir.isEmpty() ? QDir::homePath() : m_runDir).toString();
  const QString suggested = base + (fitness ? "/fitness.png" : "/scatter.png");
  const QString path = QFileDialog::getSaveFileName(this, tr("Export chart"), suggested,
                                                    tr("PNG image (*.png);;SVG drawing (*.svg)"));
  if (path.isEmpty()) return;
  settings.setValue("paths/charts", QFileInfo(path).absolutePath());
  const bool svg = path.endsWith(".svg", Qt::CaseInsensitive);
  try {
    leggen::ui::exportChart(
        fitness ? m_chartsPanel->createFitnessFigure() : m_chartsPanel->createScatterFigure(),
        defaultFigureSize(), svg ? QString() : path, svg ? path : QString());
    statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
  } catch (const std::exception& e) {
    showError(tr("Cannot export chart"), QString::fromUtf8(e.what()));
  }
}

bool MainWindow::exportRobot(const QString& path, RobotFormat format) {
  try {
    const RobotModel model = buildRobotModel(m_document.spec(), robotSource().toStdString());
    RobotExportOptions options;
    options.gravity = m_evolutionPanel->params().physics.gravity;
    leggen::exportRobot(model, format, options, path.toStdString());
    m_lastMessage = tr("Exported %1 as %2: %3")
                        .arg(QString::fromStdString(model.name()),
                             QString::fromStdString(toString(format)).toUpper(), path);
    statusBar()->showMessage(m_lastMessage, 8000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot export the robot"), QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::exportRobotInteractively() {
  // The filter picks the format; a name typed with another format's ending wins over it.
  const QList<std::pair<RobotFormat, QString>> formats{{RobotFormat::Urdf, tr("URDF for ROS (*.urdf)")},
                                                       {RobotFormat::Sdf, tr("SDF for Gazebo (*.sdf)")},
                                                       {RobotFormat::Mjcf, tr("MJCF for MuJoCo (*.xml)")}};
  QStringList filters;
  for (const auto& f : formats) filters << f.second;
  QSettings settings;
  const QString base = settings.value("paths/robot_exports", QDir::homePath()).toString();
  const QString name = QString::fromStdString(m_document.spec().name).toLower().replace(' ', '_');
  QString chosen = filters.first();
  const QString path = QFileDialog::getSaveFileName(this, tr("Export robot"), base + "/" + name + ".urdf",
                                                    filters.join(";;"), &chosen);
  if (path.isEmpty()) return;
  settings.setValue("paths/robot_exports", QFileInfo(path).absolutePath());
  RobotFormat format = formats[std::max<qsizetype>(0, filters.indexOf(chosen))].first;
  for (const auto& f : formats)
    if (path.endsWith(QString::fromStdString(fileExtension(f.first)), Qt::CaseInsensitive)) format = f.first;
  exportRobot(path, format);
}

}  // namespace leggen::ui

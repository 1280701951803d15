#include "workbench/main_window.h"

#include <QCloseEvent>
#include <QDesktopServices>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QUrl>

#include <algorithm>
#include <cmath>

#include "charts/chart_export.h"
#include "leggen/common/error.h"
#include "leggen/common/version.h"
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
namespace {

// The side columns' widths at first (px; the charts' grows with a wider window, to 30 % of it); the
// viewport takes the rest (about 540 of 1280, 1000 of 1920).
constexpr int kFormsWidth = 330;
constexpr int kChartsWidth = 400;
constexpr double kChartsShare = 0.3;
// Saved window states of an older layout are not restored (a new default layout comes with a new
// number).
constexpr int kWindowStateVersion = 3;

QDockWidget* dock(const QString& title, const QString& name, QWidget* widget) {
  auto* d = new QDockWidget(title);
  d->setObjectName(name);
  d->setWidget(widget);
  d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                 QDockWidget::DockWidgetClosable);
  return d;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_openUrl([](const QUrl& url) { return QDesktopServices::openUrl(url); }) {
  setObjectName("mainWindow");
  setWindowIcon(QIcon(":/icons/leggen.svg"));
  setDockOptions(AnimatedDocks | AllowTabbedDocks | AllowNestedDocks);
  setAcceptDrops(true);  // a robot, run, batch or gait dropped on the window opens (openPath)

  // The robot the window starts with: the default preset (compiled in, so it is always there).
  m_presetName = defaultRobotPreset();
  m_document.reset(robotPreset(m_presetName), {});

  // Centre: the 3D viewport with its replay bar. Without OpenGL (the offscreen platform, no
  // context) it shows a message in the viewport's place, and replays still walk and read out.
  m_viewportPanel = new ViewportPanel;
  setCentralWidget(m_viewportPanel);
  m_viewportPanel->showDesign(m_document.spec());

  m_layout = new DockLayout(this, kWindowStateVersion);
  createDocks();
  createActions();
  createMenus();
  m_layout->keepDefault();  // (before a saved layout is restored)
  connectController();

  m_runStatus = new RunStatusBar(statusBar());

  // Where runs go: the repository's runs/ folder next to robots/, else the user's data folder.
  const QString robots = robotsDirectory();
  m_runsDir = !robots.isEmpty() ? QDir(robots).absoluteFilePath("../runs")
                                : QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/runs";
  m_runsDir = QDir::cleanPath(m_runsDir);

  connect(&m_document, &RobotDocument::changed, this, [this] {
    updateTitle();
    updateActions();
    m_viewportPanel->showDesign(m_document.spec());  // the robot at rest, as it is typed
  });
  connect(m_viewportPanel, &ViewportPanel::championRequested, this, [this] { replayChampion(); });
  connect(m_viewportPanel, &ViewportPanel::individualRequested, this,
          [this](int generation, int index) { replayIndividual(generation, index); });
  connect(m_viewportPanel, &ViewportPanel::replayFailed, this,
          [this](const QString& message) { showError(tr("Cannot replay"), message); });
  connect(&m_document, &RobotDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(&m_document, &RobotDocument::filePathChanged, this, &MainWindow::updateTitle);
  connect(m_evolutionPanel, &EvolutionPanel::settingsChanged, this, &MainWindow::updateActions);
  // The design stands on the world a run would walk on.
  connect(m_evolutionPanel, &EvolutionPanel::worldChanged, this,
          [this] { m_viewportPanel->setDesignWorld(m_evolutionPanel->world()); });
  // The estimate before Start: what a walk of this robot with these settings costs.
  m_walkCost = new WalkCostProbe(
      [this]() -> std::optional<WalkSetup> {
        if (!m_document.problems().empty() || !m_evolutionPanel->problems().isEmpty()) return std::nullopt;
        return WalkSetup{m_document.spec(),          robotSource().toStdString(), m_evolutionPanel->params(),
                         m_evolutionPanel->method(), m_evolutionPanel->pattern(), m_evolutionPanel->world()};
      },
      [this] { return !m_controller.busy(); }, this);
  connect(m_walkCost, &WalkCostProbe::measured, m_evolutionPanel, &EvolutionPanel::setWalkCost);
  connect(&m_document, &RobotDocument::changed, m_walkCost, [this] { m_walkCost->request(); });
  connect(m_evolutionPanel, &EvolutionPanel::settingsChanged, m_walkCost, [this] { m_walkCost->request(); });
  connect(&m_controller, &EvolutionController::stateChanged, m_walkCost, [this] {
    if (!m_controller.busy()) m_walkCost->request();  // what could not be measured during the run
  });

  resize(1280, 800);
  readSettings();
  QSettings settings;
  const bool restoring = settings.contains("evolution/params");
  QString worldProblem;
  const QString problem = m_evolutionPanel->restoreSettings(settings, &worldProblem);
  m_walkCost->request();
  updateTitle();
  updateActions();
  statusBar()->showMessage(
      !problem.isEmpty()
          ? tr("The last session's evolution settings were not restored (%1): the paper's are used.")
                .arg(problem)
      : !worldProblem.isEmpty()
          ? tr("The last session's world was not loaded (%1): the flat ground is used.").arg(worldProblem)
      : restoring
          ? tr("TetraL3J with the last session's evolution settings: press Start (F5) to evolve a gait.")
          : tr("TetraL3J with the paper's parameters: press Start (F5) to evolve a gait."));
}

MainWindow::~MainWindow() { m_controller.stopAndWait(); }

void MainWindow::createDocks() {
  m_robotPanel = new RobotPanel(&m_document);
  m_evolutionPanel = new EvolutionPanel;
  m_chartsPanel = new ChartsPanel;
  m_runsPanel = new RunsPanel;
  m_robustnessPanel = new RobustnessPanel;
  auto* robotDock = dock(tr("Robot"), "robotDock", m_robotPanel);
  auto* evolutionDock = dock(tr("Evolution"), "evolutionDock", m_evolutionPanel);
  auto* chartsDock = dock(tr("Charts"), "chartsDock", m_chartsPanel);
  auto* runsDock = dock(tr("Runs"), "runsDock", m_runsPanel);
  auto* robustnessDock = dock(tr("Robustness"), "robustnessDock", m_robustnessPanel);
  // The viewport in the middle gets the room (it is what one watches); the forms and the runs
  // share the left column as tabs, the charts have the right one.
  addDockWidget(Qt::LeftDockWidgetArea, evolutionDock);
  addDockWidget(Qt::LeftDockWidgetArea, robotDock);
  addDockWidget(Qt::LeftDockWidgetArea, runsDock);
  tabifyDockWidget(evolutionDock, robotDock);
  tabifyDockWidget(robotDock, runsDock);
  evolutionDock->raise();
  addDockWidget(Qt::RightDockWidgetArea, chartsDock);
  // Robustness shares the right column with the charts (a table and a figure, as they are).
  addDockWidget(Qt::RightDockWidgetArea, robustnessDock);
  tabifyDockWidget(chartsDock, robustnessDock);
  chartsDock->raise();
  m_robustnessPanel->setWorkersSource([this] { return m_evolutionPanel->workers(); });
  connect(m_robustnessPanel, &RobustnessPanel::subjectRequested, this, [this] {
    try {
      m_robustnessPanel->setSubject(shownSubject());
    } catch (const std::exception& e) {
      m_robustnessPanel->setSubjectProblem(QString::fromUtf8(e.what()));
    }
  });
  resizeDocks({evolutionDock, chartsDock}, {kFormsWidth, kChartsWidth}, Qt::Horizontal);

  connect(m_robotPanel, &RobotPanel::presetRequested, this, &MainWindow::loadPreset);
  connect(m_robotPanel, &RobotPanel::validityChanged, this, &MainWindow::updateActions);
  connect(m_runsPanel, &RunsPanel::openRequested, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open run folder"), m_runsDir);
    if (!dir.isEmpty()) openRunFolder(dir);
  });
  connect(m_runsPanel, &RunsPanel::runSelected, this, [this](const QString& dir) {
    if (!m_controller.busy()) showRunCharts(dir);
  });
  connect(m_runsPanel, &RunsPanel::batchSelected, this, [this](const QString& dir) {
    if (!m_controller.busy()) showBatch(dir);
  });
  connect(m_runsPanel, &RunsPanel::resumeRequested, this, [this](const QString& dir) {
    if (m_controller.busy()) return;
    m_runDir = dir;
    showRunCharts(dir);
    m_controller.resumeRun(dir, m_evolutionPanel->workers());
  });
  // Two runs compared in the charts; an entry removed (the charts and the recent runs forget it);
  // never the run or the batch going.
  connect(m_runsPanel, &RunsPanel::compareRequested, this,
          [this](const QStringList& dirs, const QStringList& names) {
            QString error;
            if (!m_controller.busy() && !m_chartsPanel->showComparison(dirs, names, &error))
              showError(tr("Cannot compare the runs"), error);
          });
  connect(m_runsPanel, &RunsPanel::removed, this, [this](const QString& dir) {
    const auto under = [&](const QString& path) { return path == dir || path.startsWith(dir + '/'); };
    QSettings settings;
    QStringList recent = settings.value("recent/runs").toStringList();
    recent.removeIf(under);
    settings.setValue("recent/runs", recent);
    if (!m_controller.busy() && (under(m_chartsDir) || under(m_shownBatch))) {
      m_chartsDir.clear();
      m_shownBatch.clear();
      m_batchChampionDir.clear();
      m_robustnessPick.reset();  // Robustness… measures the charts' champion again
      m_chartsPanel->clear(1, {});
    }
  });
  m_runsPanel->setRemovalGuard([this](const QString& dir) -> QString {
    const auto related = [&](const QString& going) {
      return !going.isEmpty() && (going == dir || going.startsWith(dir + '/') || dir.startsWith(going + '/'));
    };
    if (m_controller.busy() && related(m_batchDir))
      return (dir == m_batchDir ? tr("%1 is the batch being run: stop the batch first")
                                : tr("%1 is part of the batch being run: stop the batch first"))
          .arg(dir);
    const QString run = m_runDir.isEmpty() ? QString() : QDir(m_runDir).absolutePath();
    if (m_controller.busy() && related(run))
      return (run == dir ? tr("%1 is the run in progress: stop it first")
                         : tr("%1 and the run in progress are one inside the other: stop the run first"))
          .arg(dir);
    return {};
  });
  connect(m_chartsPanel, &ChartsPanel::walkSelected, this, [this](int generation, int index) {
    // A walk of the generation being walked has no row in the run folder yet: it replays as
    // soon as its generation is recorded.
    if (m_chartsPanel->isProvisional(generation, index)) {
      m_pendingReplay = {generation, index};
      m_lastMessage =
          tr("Generation %1 is still being walked: its individual %2 replays when the generation is recorded")
              .arg(generation)
              .arg(index);
      statusBar()->showMessage(m_lastMessage);
      return;
    }
    m_pendingReplay.reset();
    if (replayIndividual(generation, index))
      statusBar()->showMessage(tr("Replaying generation %1, individual %2").arg(generation).arg(index), 8000);
  });
}

void MainWindow::updateTitle() {
  setWindowTitle(tr("%1[*] — LegGen Workbench").arg(m_document.displayName()));
  setWindowModified(m_document.isModified());
}

void MainWindow::updateActions() {
  const bool busy = m_controller.busy();
  const bool canStart = !busy && m_document.problems().empty() && m_evolutionPanel->problems().isEmpty();
  m_start->setEnabled(!busy);  // (pressing it with invalid settings says why)
  m_start->setToolTip(canStart
                          ? tr("Start evolving a gait (F5)")
                          : tr("Start (F5): fix the problems shown in the Robot and Evolution panels first"));
  m_pause->setEnabled(busy && m_controller.state() != EvolutionController::State::Stopping);
  m_stop->setEnabled(busy && m_controller.state() != EvolutionController::State::Stopping);
  m_openRobot->setEnabled(!busy);
  m_runBatch->setEnabled(!busy);
  m_robotPanel->setEnabled(!busy);
  m_evolutionPanel->setLocked(busy);
  m_runsPanel->setBusy(busy);
}

void MainWindow::showError(const QString& title, const QString& message) {
  m_lastMessage = message;
  // The whole message on one line: a first line such as "The run cannot start:" alone says nothing.
  statusBar()->showMessage(QString(message).replace('\n', ' '), 10000);
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setObjectName("errorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal, does not block the event loop
}

bool MainWindow::openRobot(const QString& path) {
  QString error;
  if (!m_document.load(path, &error)) {
    showError(tr("Cannot open robot"), error);
    return false;
  }
  m_presetName.clear();
  m_recent->addRobot(path);
  QSettings().setValue("paths/robots", QFileInfo(path).absolutePath());
  statusBar()->showMessage(tr("Opened %1").arg(path), 5000);
  return true;
}

bool MainWindow::openPath(const QString& path) {
  const FileKindResult what = fileKind(path);
  switch (what.kind) {
    case FileKind::Robot:
      if (m_controller.busy()) {
        showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()),
                  tr("%1: a robot cannot be opened while a run is going").arg(path));
        return false;
      }
      return maybeSaveRobot() && openRobot(path);
    case FileKind::RunFolder:
    case FileKind::BatchFolder: return openRunFolder(path);
    case FileKind::Champion:
    case FileKind::Genome: return openGait(path);
    case FileKind::Unknown: break;
  }
  showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()),
            tr("%1 is not a robot file, run folder, batch folder or gait file: %2").arg(path, what.problem));
  return false;
}

bool MainWindow::openGait(const QString& path) {
  const FileKindResult what = fileKind(path);
  try {
    ReplayRequest request;
    if (what.kind == FileKind::Champion) {
      request = championReplay(path.toStdString());
    } else if (what.kind == FileKind::Genome) {
      // The genes are checked against the robot and parameters they will walk with, now.
      if (!m_document.problems().empty())
        throw InputError(tr("the current robot %1 has problems: fix them in the Robot panel first")
                             .arg(m_document.displayName())
                             .toStdString());
      request = genomeReplay(path.toStdString(), m_document.spec(), robotSource().toStdString(),
                             m_evolutionPanel->params());
    } else {
      throw InputError(tr("%1 is not a gait file (a champion.json or a genome file): %2")
                           .arg(path, what.kind == FileKind::Unknown
                                          ? what.problem
                                          : tr("it is a robot file, run folder or batch folder"))
                           .toStdString());
    }
    m_followedGeneration = m_followedIndex = -1;
    m_robustnessPick =
        RobustnessPick{path, -1, -1, what.kind == FileKind::Genome ? std::optional(request) : std::nullopt};
    m_viewportPanel->startReplay(request);
    m_lastMessage = tr("Replaying %1 (%2)").arg(path, QString::fromStdString(request.label));
    statusBar()->showMessage(m_lastMessage, 8000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot replay %1").arg(QFileInfo(path).fileName()), QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (std::any_of(urls.begin(), urls.end(), [](const QUrl& url) { return url.isLocalFile(); }))
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) paths << url.toLocalFile();
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  // A robot first: a genome dropped with it then walks on that robot.
  std::stable_partition(paths.begin(), paths.end(),
                        [](const QString& p) { return fileKind(p).kind == FileKind::Robot; });
  for (const QString& path : paths) openPath(path);
}

void MainWindow::loadPreset(const QString& name) {
  // A preset is a new document, detached from any file: Save then asks where to write it, so a
  // preset can never overwrite the file that was open. Unsaved changes are asked about first.
  if (!maybeSaveRobot()) return;
  try {
    m_document.reset(robotPreset(name), QString());
    m_presetName = name;
  } catch (const std::exception& e) {
    showError(tr("Cannot load preset"), QString::fromUtf8(e.what()));
  }
}

bool MainWindow::maybeSaveRobot() {
  if (!m_document.isModified() || !m_askOnClose) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved robot"),
      tr("The robot %1 has unsaved changes. Save them?").arg(m_document.displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return saveRobot();
  return answer == QMessageBox::Discard;
}

bool MainWindow::saveRobot() {
  if (m_document.filePath().isEmpty()) return saveRobotAs();
  QString error;
  if (!m_document.save(m_document.filePath(), &error)) {
    showError(tr("Cannot save robot"), error);
    return false;
  }
  statusBar()->showMessage(tr("Saved %1").arg(m_document.filePath()), 5000);
  return true;
}

bool MainWindow::saveRobotAs() {
  QSettings settings;
  const QString start = settings.value("paths/robots", QDir::homePath()).toString() + "/" +
                        QString::fromStdString(m_document.spec().name).toLower() + ".json";
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save robot as"), start, tr("Robot files (*.json)"));
  if (path.isEmpty()) return false;
  QString error;
  if (!m_document.save(path, &error)) {
    showError(tr("Cannot save robot"), error);
    return false;
  }
  m_recent->addRobot(path);
  return true;
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // The first time, at the size the window got, unless a saved layout was restored.
  if (m_columnsSized) return;
  m_columnsSized = true;
  sizeColumns();
}

void MainWindow::resetLayout() {
  m_layout->reset();
  sizeColumns();
  statusBar()->showMessage(tr("The panels are back where they were at first"), 5000);
}

void MainWindow::sizeColumns() {
  auto* forms = findChild<QDockWidget*>("evolutionDock");
  auto* charts = findChild<QDockWidget*>("chartsDock");
  resizeDocks({forms, charts},
              {kFormsWidth, std::max(kChartsWidth, static_cast<int>(kChartsShare * width()))},
              Qt::Horizontal);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (m_controller.busy() && m_askOnClose) {
    const auto answer = QMessageBox::question(
        this, tr("A run is going"),
        tr("Stop the run and quit? Its folder keeps every finished generation and can be resumed."));
    if (answer != QMessageBox::Yes) return event->ignore();
  }
  if (!maybeSaveRobot()) return event->ignore();
  m_controller.stopAndWait();
  m_layout->setViewportMaximised(false);  // the panels are saved as they were before
  writeSettings();
  event->accept();
}

void MainWindow::readSettings() {
  QSettings settings;
  if (settings.contains("window/geometry")) restoreGeometry(settings.value("window/geometry").toByteArray());
  if (settings.contains("window/state"))
    m_columnsSized = restoreState(settings.value("window/state").toByteArray(), kWindowStateVersion);
  const QStringList runs = m_recent->runs();
  for (auto it = runs.rbegin(); it != runs.rend(); ++it) m_runsPanel->addRun(*it);
}

void MainWindow::writeSettings() const {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState(kWindowStateVersion));
  m_evolutionPanel->saveSettings(settings);
}

}  // namespace leggen::ui

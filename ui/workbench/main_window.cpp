#include "workbench/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDesktopServices>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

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
#include "workbench/robot_panel.h"
#include "workbench/robot_presets.h"
#include "workbench/run_status_bar.h"
#include "workbench/runs_panel.h"
#include "workbench/shortcuts_dialog.h"
#include "workbench/video_dialog.h"

namespace leggen::ui {
namespace {

constexpr int kMaxRecent = 8;
// The side columns' widths at first (px; the charts' grows with a wider window, to 30 % of it); the
// viewport takes the rest (about 540 of 1280, 1000 of 1920).
constexpr int kFormsWidth = 330;
constexpr int kChartsWidth = 400;
constexpr double kChartsShare = 0.3;
// Saved window states of an older layout are not restored (a new default layout comes with a new
// number).
constexpr int kWindowStateVersion = 2;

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

  resize(1280, 800);
  readSettings();
  updateTitle();
  updateActions();
  statusBar()->showMessage(tr("TetraL3J with the paper's parameters: press Start (F5) to evolve a gait."));
}

MainWindow::~MainWindow() { m_controller.stopAndWait(); }

void MainWindow::createDocks() {
  m_robotPanel = new RobotPanel(&m_document);
  m_evolutionPanel = new EvolutionPanel;
  m_chartsPanel = new ChartsPanel;
  m_runsPanel = new RunsPanel;
  auto* robotDock = dock(tr("Robot"), "robotDock", m_robotPanel);
  auto* evolutionDock = dock(tr("Evolution"), "evolutionDock", m_evolutionPanel);
  auto* chartsDock = dock(tr("Charts"), "chartsDock", m_chartsPanel);
  auto* runsDock = dock(tr("Runs"), "runsDock", m_runsPanel);
  // The viewport in the middle gets the room (it is what one watches); the forms and the runs
  // share the left column as tabs, the charts have the right one.
  addDockWidget(Qt::LeftDockWidgetArea, evolutionDock);
  addDockWidget(Qt::LeftDockWidgetArea, robotDock);
  addDockWidget(Qt::LeftDockWidgetArea, runsDock);
  tabifyDockWidget(evolutionDock, robotDock);
  tabifyDockWidget(robotDock, runsDock);
  evolutionDock->raise();
  addDockWidget(Qt::RightDockWidgetArea, chartsDock);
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

void MainWindow::createActions() {
  const QStyle* s = style();
  m_openRobot = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open robot…"), this);
  m_openRobot->setShortcut(QKeySequence::Open);
  connect(m_openRobot, &QAction::triggered, this, [this] {
    if (!maybeSaveRobot()) return;
    QSettings settings;
    const QString start = settings.value("paths/robots", robotsDirectory()).toString();
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open robot"), start, tr("Robot files (*.json)"));
    if (!path.isEmpty()) openRobot(path);
  });
  m_saveRobot = new QAction(s->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save robot"), this);
  m_saveRobot->setShortcut(QKeySequence::Save);
  connect(m_saveRobot, &QAction::triggered, this, &MainWindow::saveRobot);
  m_saveRobotAs = new QAction(tr("Save robot &as…"), this);
  // (Written out: QKeySequence::SaveAs is empty on some platforms and desktops.)
  m_saveRobotAs->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  connect(m_saveRobotAs, &QAction::triggered, this, &MainWindow::saveRobotAs);
  m_openRun = new QAction(s->standardIcon(QStyle::SP_DirOpenIcon), tr("Open &run folder…"), this);
  m_openRun->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  connect(m_openRun, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open run folder"), m_runsDir);
    if (!dir.isEmpty()) openRunFolder(dir);
  });
  m_openGait = new QAction(tr("Open &gait…"), this);
  m_openGait->setObjectName("openGaitAction");
  m_openGait->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_G));
  m_openGait->setToolTip(
      tr("Replay a champion.json or a genome file (on the current robot) in the viewport"));
  connect(m_openGait, &QAction::triggered, this, [this] {
    QSettings settings;
    const QString start = settings.value("paths/gaits", m_runsDir).toString();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open gait"), start,
                                                      tr("Champion or genome files (*.json);;All files (*)"));
    if (path.isEmpty()) return;
    settings.setValue("paths/gaits", QFileInfo(path).absolutePath());
    openGait(path);
  });
  m_quit = new QAction(tr("&Quit"), this);
  m_quit->setShortcut(QKeySequence::Quit);
  connect(m_quit, &QAction::triggered, this, &QWidget::close);

  m_start = new QAction(s->standardIcon(QStyle::SP_MediaPlay), tr("&Start"), this);
  m_start->setObjectName("startAction");
  m_start->setShortcut(Qt::Key_F5);
  m_start->setToolTip(tr("Start evolving a gait (F5)"));
  connect(m_start, &QAction::triggered, this, [this] { startRun(); });
  m_pause = new QAction(s->standardIcon(QStyle::SP_MediaPause), tr("&Pause"), this);
  m_pause->setObjectName("pauseAction");
  m_pause->setCheckable(true);
  m_pause->setShortcut(Qt::Key_F6);
  showPauseAs(false);
  connect(m_pause, &QAction::toggled, this, [this](bool on) {
    showPauseAs(on);
    if (on)
      m_controller.pause();
    else
      m_controller.resume();
  });
  m_stop = new QAction(s->standardIcon(QStyle::SP_MediaStop), tr("S&top"), this);
  m_stop->setObjectName("stopAction");
  // Not Esc: one Esc meant for a menu or a dialog must not end a run.
  m_stop->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
  m_stop->setToolTip(
      tr("Stop: the run folder keeps every finished generation and can be resumed (Shift+F5)"));
  connect(m_stop, &QAction::triggered, &m_controller, &EvolutionController::stop);
  m_runBatch = new QAction(tr("Run &batch…"), this);
  m_runBatch->setObjectName("runBatchAction");
  m_runBatch->setToolTip(
      tr("Run every experiment × seed of an experiment-set file (as leggen-cli batch); "
         "choosing a batch folder that already exists continues it"));
  connect(m_runBatch, &QAction::triggered, this, [this] {
    // A dialog of its own: the folder dialog refuses a folder that does not exist yet.
    BatchDialog dialog(QDir(m_runsDir).filePath("../experiments"), m_runsDir, this);
    if (dialog.exec() == QDialog::Accepted) startBatch(dialog.setFile(), dialog.folder());
  });
  m_evolutionPanel->setRunActions({m_start, m_pause, m_stop});

  // Space plays and pauses the replay wherever the focus is in the window (a focused button or
  // box does not take it), except in a field being typed into: text fields take Space first.
  m_playPause = new QAction(tr("Play / pause the replay"), this);
  m_playPause->setObjectName("playPauseAction");
  m_playPause->setShortcut(Qt::Key_Space);
  m_playPause->setShortcutContext(Qt::WindowShortcut);
  connect(m_playPause, &QAction::triggered, this, [this] {
    if (m_viewportPanel->recording()) m_viewportPanel->player()->togglePlaying();
  });
  addAction(m_playPause);
  // The replay's other keys work the same way: fields that take a key (arrows and Home/End in a
  // spin box, a combo box's arrows) keep it, everywhere else it steers the replay.
  auto replayKey = [this](const QString& text, const char* name, QKeySequence key, auto act) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WindowShortcut);
    connect(a, &QAction::triggered, this, [this, act] {
      if (m_viewportPanel->recording()) act(*m_viewportPanel);
    });
    addAction(a);
    m_replayKeys.push_back(a);
  };
  replayKey(tr("Step forward"), "stepForwardAction", QKeySequence(Qt::Key_Right),
            [](ViewportPanel& v) { v.player()->stepForward(); });
  replayKey(tr("Step back"), "stepBackAction", QKeySequence(Qt::Key_Left),
            [](ViewportPanel& v) { v.player()->stepBack(); });
  replayKey(tr("Go to the start"), "seekStartAction", QKeySequence(Qt::Key_Home),
            [](ViewportPanel& v) { v.player()->seek(0.0); });
  replayKey(tr("Go to the end"), "seekEndAction", QKeySequence(Qt::Key_End),
            [](ViewportPanel& v) { v.player()->seek(v.recording()->duration()); });
  // Through the speed box, so that it shows the speed: its next or previous step.
  auto stepSpeed = [](ViewportPanel& v, int by) {
    QComboBox* box = v.bar()->speedBox();
    box->setCurrentIndex(std::clamp(box->currentIndex() + by, 0, box->count() - 1));
  };
  replayKey(tr("Faster"), "fasterAction", QKeySequence(Qt::Key_BracketRight),
            [stepSpeed](ViewportPanel& v) { stepSpeed(v, +1); });
  replayKey(tr("Slower"), "slowerAction", QKeySequence(Qt::Key_BracketLeft),
            [stepSpeed](ViewportPanel& v) { stepSpeed(v, -1); });

  m_maximiseViewport = new QAction(tr("&Maximise viewport"), this);
  m_maximiseViewport->setObjectName("maximiseViewportAction");
  m_maximiseViewport->setCheckable(true);
  m_maximiseViewport->setShortcut(Qt::Key_F11);
  m_maximiseViewport->setToolTip(
      tr("Give the viewport the whole window: hide the panels and the tool bar (F11)"));
  // A window shortcut: it must bring the panels back wherever the focus is (they are hidden).
  m_maximiseViewport->setShortcutContext(Qt::WindowShortcut);
  addAction(m_maximiseViewport);
  connect(m_maximiseViewport, &QAction::toggled, m_layout, &DockLayout::setViewportMaximised);
  connect(m_layout, &DockLayout::viewportMaximisedChanged, this, [this](bool on) {
    const QSignalBlocker block(m_maximiseViewport);
    m_maximiseViewport->setChecked(on);
  });
  m_resetLayout = new QAction(tr("&Reset layout"), this);
  m_resetLayout->setObjectName("resetLayoutAction");
  m_resetLayout->setToolTip(tr("Every panel and the tool bar back where they were at first"));
  connect(m_resetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(m_openRobot);
  m_recentMenu = file->addMenu(tr("Open &recent robot"));
  file->addAction(m_saveRobot);
  file->addAction(m_saveRobotAs);
  file->addSeparator();
  file->addAction(m_openRun);
  file->addAction(m_openGait);
  QMenu* exportMenu = file->addMenu(tr("&Export chart"));
  exportMenu->addAction(tr("&Fitness per generation…"), this, [this] { exportChart(true); });
  exportMenu->addAction(tr("&Instability against distance…"), this, [this] { exportChart(false); });
  file->addAction(tr("Export &best gait…"), this,
                  [this] {
                    QSettings settings;
                    const QString base =
                        settings.value("paths/gaits", m_chartsDir.isEmpty() ? QDir::homePath() : m_chartsDir)
                            .toString();
                    const QString path = QFileDialog::getSaveFileName(
                        this, tr("Export best gait (genome JSON; the trajectory CSV goes beside it)"),
                        base + "/best_gait.json", tr("Genome files (*.json)"));
                    if (path.isEmpty()) return;
                    settings.setValue("paths/gaits", QFileInfo(path).absolutePath());
                    exportBestGait(path);
                  })
      ->setObjectName("exportBestGaitAction");
  file->addAction(tr("Export &video…"), this, &MainWindow::exportVideoInteractively)
      ->setObjectName("exportVideoAction");
  file->addSeparator();
  file->addAction(m_quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = m_document.undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setObjectName("undoAction");
  undo->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Z));
  QAction* redo = m_document.undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setObjectName("redoAction");
  // Each key once: a key bound twice is ambiguous and Qt then fires neither.
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QMenu* presets = edit->addMenu(tr("Robot &preset"));
  for (const QString& name : robotPresetNames())
    presets->addAction(name, this, [this, name] { loadPreset(name); });

  m_viewMenu = menuBar()->addMenu(tr("&View"));
  m_viewMenu->addAction(m_playPause);
  QMenu* replay = m_viewMenu->addMenu(tr("&Replay"));
  replay->addActions(m_replayKeys);
  m_viewMenu->addSeparator();
  m_viewMenu->addAction(m_maximiseViewport);
  m_viewMenu->addAction(m_resetLayout);
  m_viewMenu->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) m_viewMenu->addAction(d->toggleViewAction());

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(m_start);
  run->addAction(m_pause);
  run->addAction(m_stop);
  run->addSeparator();
  run->addAction(m_runBatch);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* docs = help->addAction(tr("&Documentation"), this, &MainWindow::showDocumentation);
  docs->setObjectName("documentationAction");
  docs->setShortcut(QKeySequence::HelpContents);
  help->addAction(tr("&Keyboard shortcuts"), this, &MainWindow::showShortcuts)
      ->setObjectName("shortcutsAction");
  help->addSeparator();
  help->addAction(tr("&About LegGen Workbench"), this, [this] {
    QMessageBox::about(this, tr("About LegGen Workbench"),
                       tr("<b>LegGen Workbench %1</b><p>Evolves stable gaits for simulated legged robots "
                          "with a genetic algorithm in the ODE physics engine, after “Evolving Gait "
                          "Control of Physically Based Simulated Robots”.</p><p>Run folders are "
                          "written to %2 and can be resumed here or with <tt>leggen-cli resume</tt>.</p>")
                           .arg(QString::fromUtf8(leggen::versionString()), m_runsDir));
  });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

  QToolBar* tools = addToolBar(tr("Main"));
  tools->setObjectName("mainToolBar");
  tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  tools->addAction(m_openRobot);
  tools->addAction(m_saveRobot);
  tools->addSeparator();
  tools->addAction(undo);
  tools->addAction(redo);
  tools->addSeparator();
  tools->addAction(m_start);
  tools->addAction(m_pause);
  tools->addAction(m_stop);
  tools->addSeparator();
  tools->addAction(m_openRun);
  m_viewMenu->addSeparator();
  m_viewMenu->addAction(tools->toggleViewAction());
}

void MainWindow::showPauseAs(bool paused) {
  const QStyle* s = style();
  m_pause->setIcon(s->standardIcon(paused ? QStyle::SP_MediaPlay : QStyle::SP_MediaPause));
  m_pause->setText(paused ? tr("&Resume") : tr("&Pause"));
  m_pause->setToolTip(paused ? tr("Resume the paused run (F6)")
                             : tr("Pause after the walks in progress; press again to resume (F6)"));
}

void MainWindow::connectController() {
  connect(&m_controller, &EvolutionController::stateChanged, this, [this](EvolutionController::State st) {
    m_runStatus->showState(st);
    if (st == EvolutionController::State::Idle) {
      const QSignalBlocker block(m_pause);
      m_pause->setChecked(false);
      showPauseAs(false);
    }
    m_viewportPanel->setWalksRunning(st != EvolutionController::State::Idle);
    updateActions();
  });
  connect(&m_controller, &EvolutionController::started, this, [this](const RunStatus& s) {
    m_runDir = s.dir;
    m_runGenerationSize = s.generationSize;
    m_referenceNote.clear();
    m_runStatus->runStarted(s);
    // The run in progress is listed from its start (a batch's, under its batch).
    if (m_batchDir.isEmpty()) m_runsPanel->addRun(s.dir);
    m_runsPanel->setRunInProgress(s.dir);
    statusBar()->showMessage(tr("Evolving in %1").arg(s.dir));
  });
  connect(&m_controller, &EvolutionController::walkDone, this,
          [this](int generation, int done, int total, qint64 used, const WalkRecord& walk) {
            m_runStatus->walkDone(used, generation, done, total);
            m_chartsPanel->addWalk(walk);  // provisional until the generation's rows arrive
          });
  connect(&m_controller, &EvolutionController::walksRecorded, m_chartsPanel, &ChartsPanel::addWalks);
  connect(&m_controller, &EvolutionController::referenceCheckStarted, this, [this] {
    statusBar()->showMessage(tr("Walking the champion again at the reference time steps…"));
  });
  connect(&m_controller, &EvolutionController::championChecked, this,
          [this](double timeStep, const WalkRecord& reference) { showReferenceCheck(timeStep, reference); });
  connect(&m_controller, &EvolutionController::generationFinished, this,
          [this](const GenerationStats& stats, const WalkRecord& champion) {
            m_runStatus->generationDone(static_cast<qint64>(stats.evaluations), stats.generation);
            m_chartsPanel->addGeneration(stats);
            if (m_batchDir.isEmpty())
              m_runsPanel->refreshEntry(m_runDir);
            else
              listBatchInRuns();  // (its run's folder may have been made after the run started)
            m_chartsPanel->setChampion(champion);
            m_viewportPanel->bar()->setGenerations(stats.generation, m_runGenerationSize);
            // Follow the champion: each new best replaces the replay.
            if (m_viewportPanel->followChampion() &&
                (champion.generation != m_followedGeneration || champion.index != m_followedIndex))
              replayChampion();
            // A walk clicked while its generation was walked: now it can replay (after the
            // champion's, so the choice made by hand is the one shown).
            if (m_pendingReplay && m_pendingReplay->first <= stats.generation) {
              const auto [generation, index] = *m_pendingReplay;
              m_pendingReplay.reset();
              replayIndividual(generation, index);
            }
            statusBar()->showMessage(tr("Generation %1: best F %2, mean F %3")
                                         .arg(stats.generation)
                                         .arg(stats.best, 0, 'f', 4)
                                         .arg(stats.mean, 0, 'f', 4));
          });
  connect(&m_controller, &EvolutionController::ended, this, [this](const RunStatus& s) {
    m_chartsPanel->discardProvisionalWalks();  // a stopped generation was not recorded
    m_pendingReplay.reset();
    m_runsPanel->setRunInProgress({});
    m_runsPanel->addRun(s.dir);
    m_runStatus->runEnded(s);  // the walks the folder holds
    const QString walked = m_runStatus->summary();
    m_lastMessage = s.finished
                        ? (m_referenceNote.isEmpty()
                               ? tr("Run finished (%1): %2").arg(walked, s.dir)
                               : tr("Run finished (%1): %2; %3").arg(walked, s.dir, m_referenceNote))
                        : tr("Run stopped before generation %1 (%2); resume it from the Runs panel: %3")
                              .arg(s.nextGeneration)
                              .arg(walked, s.dir);
    statusBar()->showMessage(m_lastMessage);
    addRecentRun(s.dir);
  });
  // Batches: each run gets fresh charts; at the end the batch's figures and its entry in Runs.
  connect(&m_controller, &EvolutionController::batchRunStarted, this,
          [this](int index, int runs, const QString& label, qint64 seed, const QString& dir, bool finished) {
            const QString what =
                tr("Batch run %1 of %2: %3 seed %4").arg(index + 1).arg(runs).arg(label).arg(seed);
            statusBar()->showMessage(finished ? what + tr(" (finished before, skipped)") : what);
            if (finished) return;
            listBatchInRuns();
            m_runDir = m_chartsDir = dir;
            m_shownBatch.clear();
            m_batchChampionDir.clear();
            m_followedGeneration = m_followedIndex = -1;
            m_pendingReplay.reset();
            m_chartsPanel->clear(1, QStringLiteral("%1 seed %2").arg(label).arg(seed));
          });
  connect(&m_controller, &EvolutionController::batchEnded, this, [this](const BatchStatus& s) {
    m_chartsPanel->discardProvisionalWalks();
    m_runStatus->batchEnded();
    m_batchDir.clear();
    m_runsPanel->setRunInProgress({});
    m_runsPanel->addRun(s.dir);
    showBatch(s.dir);
    m_lastMessage = s.stopped
                        ? tr("Batch stopped; start it again on the same folder to continue: %1").arg(s.dir)
                        : tr("Batch finished: %1 (%2 runs, %3 failed)").arg(s.dir).arg(s.runs).arg(s.failed);
    statusBar()->showMessage(m_lastMessage);
    addRecentRun(s.dir);
  });
  connect(&m_controller, &EvolutionController::failed, this, [this](const QString& message) {
    m_batchDir.clear();
    m_runsPanel->setRunInProgress({});
    showError(tr("The run failed"), message);
  });
}

void MainWindow::listBatchInRuns() {
  if (m_runsPanel->runs().contains(m_batchDir))
    m_runsPanel->refreshEntry(m_batchDir);
  else if (RunsPanel::isBatchFolder(m_batchDir))
    m_runsPanel->addRun(m_batchDir);
}

QString MainWindow::robotSource() const {
  if (!m_document.filePath().isEmpty()) return m_document.filePath();
  return "robots/" + robotPresetFile(m_presetName.isEmpty() ? defaultRobotPreset() : m_presetName);
}

QStringList MainWindow::startProblems() const {
  QStringList out;
  if (m_controller.busy()) out << tr("a run is already going");
  for (const SpecProblem& p : m_document.problems())
    out << tr("robot: %1").arg(p.path.isEmpty() ? p.message : p.path + ": " + p.message);
  out << m_evolutionPanel->problems();
  return out;
}

bool MainWindow::startRun() {
  const QStringList problems = startProblems();
  if (!problems.isEmpty()) {
    showError(tr("Cannot start"), tr("The run cannot start:\n• %1").arg(problems.join("\n• ")));
    return false;
  }
  RunConfig config;
  config.setup.robot = m_document.spec();
  config.setup.robotSource = robotSource().toStdString();
  config.setup.params = m_evolutionPanel->params();
  config.setup.method = m_evolutionPanel->method();
  config.setup.pattern = m_evolutionPanel->pattern();
  config.seed = m_evolutionPanel->seed();
  const QString name = QStringLiteral("%1-%2-seed%3")
                           .arg(QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss"),
                                QString::fromStdString(m_document.spec().name))
                           .arg(config.seed);
  QString dir = QDir(m_runsDir).absoluteFilePath(name);
  for (int n = 2; QFileInfo::exists(dir); ++n)
    dir = QDir(m_runsDir).absoluteFilePath(name + "-" + QString::number(n));
  const auto& opt = config.setup.params.optimizer;
  const int population = generationSize(config.setup);
  const int generations = static_cast<int>(std::max<std::int64_t>(1, evaluationBudget(opt) / population));
  m_chartsPanel->clear(opt.kind == OptimizerKind::Ga ? opt.ga.generations + 1 : generations,
                       QString::fromStdString(m_document.spec().name));
  m_runDir = dir;
  m_chartsDir = dir;
  m_shownBatch.clear();
  m_batchChampionDir.clear();
  m_followedGeneration = m_followedIndex = -1;
  m_pendingReplay.reset();
  m_viewportPanel->bar()->setGenerations(-1, 0);
  return m_controller.start(config, dir, m_evolutionPanel->workers());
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

void MainWindow::showShortcuts() {
  // Built each time from the actions: a key changed or added is listed as it is now.
  auto* dialog = new ShortcutsDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->show();
}

bool MainWindow::showDocumentation() {
  const QString dir = documentationDirectory();
  if (!dir.isEmpty() && m_openUrl(QUrl::fromLocalFile(dir))) {
    m_lastMessage = tr("Opened the documentation: %1").arg(dir);
    statusBar()->showMessage(m_lastMessage, 8000);
    return true;
  }
  const QString where =
      dir.isEmpty()
          ? tr("The documentation was not found next to the program (%1) or in the source tree it was "
               "built in. It is the docs folder of the LegGen sources: workbench.md describes this "
               "window.")
                .arg(QCoreApplication::applicationDirPath())
          : tr("The documentation could not be opened here. It is in %1: workbench.md describes this "
               "window.")
                .arg(dir);
  m_lastMessage = where;
  statusBar()->showMessage(where, 10000);
  auto* box = new QMessageBox(QMessageBox::Information, tr("Documentation"), where, QMessageBox::Ok, this);
  box->setObjectName("documentationBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setTextInteractionFlags(Qt::TextSelectableByMouse);  // (the path can be copied)
  box->open();
  return false;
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
  addRecentRobot(path);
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
  addRecentRobot(path);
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

void MainWindow::addRecentRobot(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  m_recentRobots.removeAll(abs);
  m_recentRobots.prepend(abs);
  m_recentRobots = m_recentRobots.mid(0, kMaxRecent);
  QSettings().setValue("recent/robots", m_recentRobots);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  m_recentMenu->clear();
  for (const QString& path : m_recentRobots)
    m_recentMenu
        ->addAction(QDir::toNativeSeparators(path), this,
                    [this, path] {
                      if (maybeSaveRobot()) openRobot(path);
                    })
        ->setToolTip(path);
  m_recentMenu->setEnabled(!m_recentRobots.isEmpty());
}

bool MainWindow::openRunFolder(const QString& dir) {
  QString error;
  if (!m_runsPanel->addRun(dir, &error)) {
    showError(tr("Cannot open run folder"), error);
    return false;
  }
  QSettings().setValue("paths/runs", dir);
  // (The Runs panel shares its column with the forms: it comes to the front with what was opened.)
  if (auto* runs = findChild<QDockWidget*>("runsDock")) runs->raise();
  if (RunsPanel::isBatchFolder(dir))
    showBatch(QDir(dir).absolutePath());
  else
    showRunCharts(QDir(dir).absolutePath());
  addRecentRun(QDir(dir).absolutePath());
  return true;
}

bool MainWindow::showBatch(const QString& dir) {
  try {
    const BatchReport report = readBatchReport(dir.toStdString());
    // No single run: the charts replay nothing; Champion replays the batch's best champion.
    m_chartsDir.clear();
    m_shownBatch = dir;
    m_batchChampionDir.clear();
    double best = -std::numeric_limits<double>::infinity();
    for (const ExperimentRecord& e : report.experiments)
      for (const RunRecord& r : e.runs)
        if (r.fitness > best)
          std::tie(best, m_batchChampionDir) = std::pair{r.fitness, QString::fromStdString(r.dir)};
    const std::optional<PublishedBatch> published =
        m_batchChampionDir.isEmpty() ? readPublishedBatch(dir) : std::nullopt;
    if (published)
      m_chartsPanel->showBatchFigures(*published);
    else
      m_chartsPanel->showBatch(report);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot show the batch"), QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::startBatch(const QString& setFile, const QString& dir) {
  if (m_controller.busy()) {
    showError(tr("Cannot start"), tr("The batch cannot start: a run is already going"));
    return false;
  }
  m_chartsPanel->clear(1, QString());
  if (!m_controller.startBatch(setFile, dir, m_evolutionPanel->workers())) return false;
  m_batchDir = QDir(dir).absolutePath();
  return true;
}

void MainWindow::addRecentRun(const QString& dir) {
  QSettings settings;
  QStringList runs = settings.value("recent/runs").toStringList();
  runs.removeAll(dir);
  runs.prepend(dir);
  settings.setValue("recent/runs", runs.mid(0, kMaxRecent));
}

void MainWindow::showRunCharts(const QString& dir) {
  QString error;
  if (!m_chartsPanel->showRunFolder(dir, &error)) {
    statusBar()->showMessage(tr("Cannot show the run: %1").arg(error));
    return;
  }
  m_chartsDir = dir;
  m_shownBatch.clear();
  m_batchChampionDir.clear();
  m_pendingReplay.reset();  // it was the live run's
  int lastGeneration = -1, population = 0;
  for (const WalkRecord& w : m_chartsPanel->walks()) {
    lastGeneration = std::max(lastGeneration, w.generation);
    population = std::max(population, w.index + 1);
  }
  m_viewportPanel->bar()->setGenerations(lastGeneration, population);
}

void MainWindow::showReferenceCheck(double timeStep, const WalkRecord& reference) {
  m_chartsPanel->setReferenceCheck(timeStep, reference);
  const WalkRecord evolved = m_chartsPanel->champion().value_or(WalkRecord{});
  m_referenceNote = tr("the champion at the reference time step %1 s: D %2 m, F %3 (evolved: D %4 m, F %5)")
                        .arg(timeStep)
                        .arg(reference.distance, 0, 'f', 3)
                        .arg(reference.fitness, 0, 'f', 3)
                        .arg(evolved.distance, 0, 'f', 3)
                        .arg(evolved.fitness, 0, 'f', 3);
  statusBar()->showMessage(m_referenceNote);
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
  m_recentRobots = settings.value("recent/robots").toStringList();
  rebuildRecentMenu();
  const QStringList runs = settings.value("recent/runs").toStringList();
  for (auto it = runs.rbegin(); it != runs.rend(); ++it) m_runsPanel->addRun(*it);
}

void MainWindow::writeSettings() const {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState(kWindowStateVersion));
}

}  // namespace leggen::ui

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
    return true;
  } catch (const InputError& e) {
    showError(tr("Cannot replay"), QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::exportBestGait(const QString& genomePath) {
  const QString csvPath =
      QFileInfo(genomePath).dir().filePath(QFileInfo(genomePath).completeBaseName() + ".csv");
  try {
    if (m_chartsDir.isEmpty()) throw InputError("no run yet: start one (F5) or open a run folder");
    const ReplayRequest best = championReplay(QDir(m_chartsDir).filePath(run_files::kChampion).toStdString());
    const GaitExport written = exportGait(best, {genomePath.toStdString(), csvPath.toStdString()});
    m_lastMessage = tr("Exported the best gait: %1 and %2 (%3 rows)")
                        .arg(genomePath, csvPath)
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
    m_lastMessage = tr("Exported %1 frames to %2%3")
                        .arg(r.frames)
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
  std::optional<VideoSettings> video = askForVideo(this, base, &problem);
  if (!problem.isEmpty()) showError(tr("Cannot export video"), problem);
  if (!video) return;
  settings.setValue("paths/videos", QFileInfo(video->output).absolutePath());
  if (ViewportWidget* v = m_viewportPanel->viewport()) {
    video->camera = v->camera();
    video->follow = v->follow();
    video->trails = v->showTrails();
    video->contacts = v->showContacts();
  }
  exportVideo(*video);
}

}  // namespace leggen::ui

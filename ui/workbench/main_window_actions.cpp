// The main window's actions, their keys and the menus: File, Edit, View (the replay's keys, the
// layout), Run and Help.
#include "workbench/main_window.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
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
#include "workbench/run_status_bar.h"
#include "workbench/runs_panel.h"
#include "workbench/shortcuts_dialog.h"
#include "workbench/video_dialog.h"
#include "workbench/walk_cost_probe.h"

namespace leggen::ui {

void MainWindow::createActions() {
  const QStyle* s = style();
  m_openRobot = new QAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open robot…"), this);
  m_openRobot->setShortcut(QKeySequence::Open);
  // A co-design run's evolved robot, from the Runs panel: opened as File → Open robot opens one.
  connect(m_runsPanel, &RunsPanel::championRobotRequested, this, [this](const QString& path) {
    if (maybeSaveRobot()) openRobot(path);
  });
  // The run going (or a batch's run in the charts): its log gives the charts' front.
  connect(&m_controller, &EvolutionController::started, m_chartsPanel,
          [this](const RunStatus& s) { m_chartsPanel->followRunFolder(s.dir); });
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
    BatchDialog dialog(QDir(m_runsDir).filePath("../experiments"), m_runsDir, m_evolutionPanel->workers(),
                       this);
    if (dialog.exec() == QDialog::Accepted)
      startBatch(dialog.setFile(), dialog.folder(), dialog.seeds(), dialog.overrides(), dialog.workers());
  });
  m_robustness = new QAction(tr("&Robustness…"), this);
  m_robustness->setObjectName("robustnessAction");
  m_robustness->setToolTip(
      tr("Walk the champion shown (or the walk picked in the scatter) on drawn worlds of a perturbation set, "
         "as leggen-cli robustness: the Robustness panel"));
  connect(m_robustness, &QAction::triggered, this, [this] { measureRobustness(); });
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
  m_saveViewportImage = new QAction(tr("Save viewport &image…"), this);
  m_saveViewportImage->setObjectName("saveViewportImageAction");
  m_saveViewportImage->setShortcut(Qt::Key_F12);
  m_saveViewportImage->setShortcutContext(Qt::WindowShortcut);
  m_saveViewportImage->setToolTip(tr("The 3D view as it is now, as a PNG file (F12)"));
  addAction(m_saveViewportImage);
  connect(m_saveViewportImage, &QAction::triggered, this, [this] {
    QSettings settings;
    const QString base =
        settings.value("paths/images", m_chartsDir.isEmpty() ? QDir::homePath() : m_chartsDir).toString();
    const QString path = QFileDialog::getSaveFileName(this, tr("Save viewport image"), base + "/viewport.png",
                                                      tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    settings.setValue("paths/images", QFileInfo(path).absolutePath());
    saveViewportImage(path);
  });
  m_resetLayout = new QAction(tr("&Reset layout"), this);
  m_resetLayout->setObjectName("resetLayoutAction");
  m_resetLayout->setToolTip(tr("Every panel and the tool bar back where they were at first"));
  connect(m_resetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(m_openRobot);
  m_recent = new RecentFiles(file->addMenu(tr("Open &recent robot")), this);
  connect(m_recent, &RecentFiles::robotChosen, this, [this](const QString& path) {
    if (maybeSaveRobot()) openRobot(path);
  });
  file->addAction(m_saveRobot);
  file->addAction(m_saveRobotAs);
  file->addSeparator();
  file->addAction(m_openRun);
  file->addAction(m_openGait);
  file->addSeparator();
  auto paramsFolder = [this] {
    return QSettings().value("paths/params", QDir(m_runsDir).filePath("../resources/params")).toString();
  };
  file->addAction(tr("&Load parameters…"), this,
                  [this, paramsFolder] { m_evolutionPanel->chooseAndLoadParameters(paramsFolder()); })
      ->setObjectName("loadParametersAction");
  file->addAction(tr("Save &parameters as…"), this,
                  [this, paramsFolder] { m_evolutionPanel->chooseAndSaveParameters(paramsFolder()); })
      ->setObjectName("saveParametersAction");
  QMenu* exportMenu = file->addMenu(tr("&Export chart"));
  exportMenu->addAction(tr("&Fitness per generation…"), this, [this] { exportChart(true); });
  exportMenu->addAction(tr("&Instability against distance…"), this, [this] { exportChart(false); });
  file->addAction(
          tr("Export &best gait…"), this,
          [this] {
            QSettings settings;
            const QString base =
                settings.value("paths/gaits", m_chartsDir.isEmpty() ? QDir::homePath() : m_chartsDir)
                    .toString();
            const QString path = QFileDialog::getSaveFileName(
                this,
                tr("Export best gait (genome JSON; the trajectory CSV and joint schedule JSON go beside it)"),
                base + "/best_gait.json", tr("Genome files (*.json)"));
            if (path.isEmpty()) return;
            settings.setValue("paths/gaits", QFileInfo(path).absolutePath());
            exportBestGait(path);
          })
      ->setObjectName("exportBestGaitAction");
  file->addAction(tr("Export &robot (URDF, SDF, MJCF)…"), this, &MainWindow::exportRobotInteractively)
      ->setObjectName("exportRobotAction");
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
  m_viewMenu->addAction(m_saveViewportImage);
  m_viewMenu->addAction(m_resetLayout);
  m_viewMenu->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) m_viewMenu->addAction(d->toggleViewAction());

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(m_start);
  run->addAction(m_pause);
  run->addAction(m_stop);
  run->addSeparator();
  run->addAction(m_runBatch);
  run->addAction(m_robustness);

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

}  // namespace leggen::ui

// The workbench's main window: dockable Robot, Evolution, Charts and Runs panels around the
// central 3D viewport (design preview and replay, ui/viewport), menus, tool bar and a status bar
// with the run's state, progress, walks per second and ETA. It starts with TetraL3J and the
// paper's parameters, ready to press Start.
#pragma once

#include <QMainWindow>

#include <functional>
#include <optional>
#include <utility>

#include "leggen/export/robot_export.h"
#include "leggen/replay/replay_recording.h"
#include "leggen/run/robustness.h"
#include "workbench/evolution_controller.h"
#include "workbench/robot_document.h"

class QAction;
class QUrl;
class QMenu;

namespace leggen::ui {

class ChartsPanel;
class DockLayout;
class ViewportPanel;
struct VideoSettings;
class EvolutionPanel;
class RobotPanel;
class RobustnessPanel;
class RunsPanel;
class FolderFollower;
class RecentFiles;
class RunStatusBar;
class WalkCostProbe;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  RobotDocument* document() { return &m_document; }
  EvolutionController* controller() { return &m_controller; }
  RobotPanel* robotPanel() { return m_robotPanel; }
  EvolutionPanel* evolutionPanel() { return m_evolutionPanel; }
  ChartsPanel* chartsPanel() { return m_chartsPanel; }
  RunsPanel* runsPanel() { return m_runsPanel; }
  RobustnessPanel* robustnessPanel() { return m_robustnessPanel; }
  FolderFollower* folderFollower() { return m_follower; }
  ViewportPanel* viewportPanel() { return m_viewportPanel; }
  QAction* startAction() { return m_start; }
  QAction* pauseAction() { return m_pause; }
  QAction* stopAction() { return m_stop; }
  /// Run → Robustness…: measureRobustness().
  QAction* robustnessAction() { return m_robustness; }
  /// View → Maximise viewport (checkable): the docks and the tool bar hidden, and back.
  QAction* maximiseViewportAction() { return m_maximiseViewport; }
  /// Help → Keyboard shortcuts: a dialog listing every action with a shortcut (non-modal).
  void showShortcuts();
  /// Help → Documentation: opens the docs folder (documentationDirectory()) with the desktop's
  /// file manager or browser; when there is none, or it cannot be opened, says where the docs are.
  bool showDocumentation();
  /// How URLs are opened (default QDesktopServices::openUrl; tests open nothing).
  void setUrlOpener(std::function<bool(const QUrl&)> opener) { m_openUrl = std::move(opener); }
  /// View → Reset layout: the docks and the tool bar shown, where and as wide as at first.
  void resetLayout();

  /// Where new run folders go (default: the repository's runs/ folder, else the user's data
  /// folder).
  void setRunsDirectory(const QString& dir) { m_runsDir = dir; }
  QString runsDirectory() const { return m_runsDir; }
  /// Folder of the current (or last) run.
  QString currentRunDir() const { return m_runDir; }
  /// Whether questions on close are asked (off in tests).
  void setAskOnClose(bool ask) { m_askOnClose = ask; }
  /// The last error or refusal shown to the user (also in a message box and the status bar).
  QString lastMessage() const { return m_lastMessage; }

  /// Why a run cannot start now (empty: it can).
  QStringList startProblems() const;
  /// Starts a run of the current robot and settings; false (with the reason shown) if refused.
  bool startRun();
  bool openRobot(const QString& path);
  /// Opens whatever `path` is, told by its content: a robot file, a run folder, a batch folder or
  /// a gait file (as openGait). The command line and files dropped on the window come here; false
  /// (with the reason shown, naming the file) when it is none of these or does not open.
  bool openPath(const QString& path);
  /// Replays a gait file in the viewport (File → Open gait…): a champion file with its robot,
  /// parameters and recorded figures, or a genome file on the current robot with the Evolution
  /// panel's parameters (refused, with the loader's reason, when its genes do not fit them).
  bool openGait(const QString& path);
  /// Opens a run folder, or a batch folder (its F box plots and champions in the charts).
  bool openRunFolder(const QString& dir);
  /// Runs (or continues) the experiment set `setFile` into the batch folder `dir`, with `seeds`
  /// instead of the file's (unless empty), `overrides` for every experiment, and `workers` worker
  /// processes (0: the Evolution panel's); false (with the reason shown) if refused.
  bool startBatch(const QString& setFile, const QString& dir, const std::vector<std::uint64_t>& seeds = {},
                  const std::vector<std::string>& overrides = {}, int workers = 0);
  void loadPreset(const QString& name);
  /// Where the robot of a run started now comes from: its file, or the preset's file.
  QString robotSource() const;

  /// The run whose charts are shown (the current run, or one picked in the Runs panel).
  QString chartsRunDir() const { return m_chartsDir; }
  /// Replays that run's champion, or its individual `index` of `generation`, in the viewport
  /// (false with the reason shown if the run folder has no such walk).
  bool replayChampion();
  bool replayIndividual(int generation, int index);
  /// The walk shown, as a champion to measure: the walk last picked in the scatter (or by
  /// generation and index) or the gait last opened, else the champion of the run (or batch) in the
  /// charts. @throws InputError saying why there is none (no run, no champion recorded yet).
  RobustnessSubject shownSubject() const;
  /// Run → Robustness…: shownSubject() into the Robustness panel, which is brought up (false with
  /// the reason shown in the panel).
  bool measureRobustness();
  /// Writes the best gait of that run: its genome to `genomePath` (leggen.genome/1, as
  /// `leggen-cli genome`/`simulate --save-genome` write) and its joint trajectory next to it
  /// (same name, .csv; as `leggen-cli replay --csv`) and joint schedule (.joint_trajectory.json;
  /// as `replay --joint-trajectory`). Each through a temporary file + rename.
  bool exportBestGait(const QString& genomePath);
  /// Writes the robot of the Robot panel as URDF, SDF or MJCF (as `leggen-cli export`), with the
  /// Evolution panel's gravity for MJCF.
  bool exportRobot(const QString& path, RobotFormat format);
  /// Renders the replay on screen to a video (or PNG frames) with `settings`.
  bool exportVideo(const VideoSettings& settings);
  /// Writes the 3D view as it is now to a PNG file (through a temporary file + rename).
  bool saveViewportImage(const QString& path);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void showReferenceCheck(double timeStep, const WalkRecord& reference);
  void createActions();
  void createMenus();
  void createDocks();
  void connectController();
  void updateTitle();
  void updateActions();
  // The pause action reads Pause while a run goes on and Resume while it is paused.
  void showPauseAs(bool paused);
  void showError(const QString& title, const QString& message);
  /// The side columns at their first widths (the charts' grows with a wider window).
  void sizeColumns();
  bool maybeSaveRobot();
  bool saveRobot();
  bool saveRobotAs();
  void exportChart(bool fitness);
  void showRunCharts(const QString& dir);
  /// Lists the batch going in the Runs panel, or brings its entry up to date.
  void listBatchInRuns();
  /// Why Champion or Walk has nothing to replay now.
  QString nothingToReplay() const;
  bool showBatch(const QString& dir);
  void readSettings();
  void writeSettings() const;
  void exportVideoInteractively();
  void exportRobotInteractively();

  RobotDocument m_document;
  EvolutionController m_controller;
  RobotPanel* m_robotPanel = nullptr;
  EvolutionPanel* m_evolutionPanel = nullptr;
  ChartsPanel* m_chartsPanel = nullptr;
  RunsPanel* m_runsPanel = nullptr;
  RobustnessPanel* m_robustnessPanel = nullptr;
  ViewportPanel* m_viewportPanel = nullptr;

  QAction* m_openRobot = nullptr;
  QAction* m_saveRobot = nullptr;
  QAction* m_saveRobotAs = nullptr;
  QAction* m_openRun = nullptr;
  QAction* m_openGait = nullptr;
  QAction* m_start = nullptr;
  QAction* m_pause = nullptr;
  QAction* m_stop = nullptr;
  QAction* m_runBatch = nullptr;
  QAction* m_robustness = nullptr;
  QAction* m_playPause = nullptr;
  QList<QAction*> m_replayKeys;  // step, seek to either end, speed
  QAction* m_quit = nullptr;
  QAction* m_maximiseViewport = nullptr;
  QAction* m_resetLayout = nullptr;
  QAction* m_saveViewportImage = nullptr;
  DockLayout* m_layout = nullptr;
  std::function<bool(const QUrl&)> m_openUrl;
  RecentFiles* m_recent = nullptr;
  FolderFollower* m_follower = nullptr;
  QMenu* m_viewMenu = nullptr;

  RunStatusBar* m_runStatus = nullptr;
  WalkCostProbe* m_walkCost = nullptr;

  QString m_presetName;  // preset the document came from (while it has no file)
  QString m_runsDir;
  QString m_runDir;
  QString m_chartsDir;
  QString m_batchDir;             // the batch going, if any
  QString m_shownBatch;           // the batch in the charts, if any
  QString m_batchChampionDir;     // the run of its best champion (empty: none on disk)
  int m_followedGeneration = -1;  // the champion the replay follows (generation, index)
  int m_followedIndex = -1;
  // What Robustness… measures, when not the charts' champion: a walk of the charts' run (its folder,
  // generation and index) or a gait opened (a champion file's path, or a genome's replay).
  struct RobustnessPick {
    QString path;
    int generation = -1, index = -1;
    std::optional<ReplayRequest> genome;
  };
  std::optional<RobustnessPick> m_robustnessPick;
  std::optional<std::pair<int, int>> m_pendingReplay;  // (generation, index) clicked before it was recorded
  QString m_lastMessage;
  QString m_referenceNote;      // the finished run's reference check, for the status bar
  int m_runGenerationSize = 0;  // individuals per generation of the run going
  bool m_askOnClose = true;
  bool m_columnsSized = false;  // the side columns have their first widths (or the saved ones)
};

}  // namespace leggen::ui

// The centre of the workbench: the 3D viewport with its replay bar. Two modes:
//  - design: the robot being edited, at its rest pose, redrawn on every edit (showDesign), standing
//    on the world runs walk on (setDesignWorld) where a walk on it starts;
//  - replay: a genome re-walked (on a worker thread, so the window never waits) and played.
// Without OpenGL (the offscreen platform, or no context) a message takes the viewport's place and
// everything else still works: replays are walked and the readout runs.
#pragma once

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QThreadPool>
#include <QWidget>

#include <memory>
#include <optional>

#include "leggen/replay/replay_recording.h"
#include "leggen/robot/robot_spec.h"
#include "leggen/sim/terrain.h"
#include "viewport/design_ghosts.h"
#include "viewport/replay_player.h"

class QLabel;

namespace leggen::ui {

class ReplayBar;
class ViewportWidget;

class ViewportPanel : public QWidget {
  Q_OBJECT

 public:
  /// `allowOpenGl` false forces the message (tests); otherwise OpenGL is used when it works.
  explicit ViewportPanel(QWidget* parent = nullptr, bool allowOpenGl = true);
  ~ViewportPanel() override;

  /// The GL viewport, or nullptr when OpenGL is not available (see message()).
  ViewportWidget* viewport() { return m_viewport; }
  QString message() const;
  ReplayPlayer* player() { return &m_player; }
  /// While a replay plays, the bar's readout changes at most this often (ms).
  static constexpr int kReadoutIntervalMs = 250;
  /// The replay's frame interval (ms): about 66 frames/s when the cores are free; while walks run,
  /// 15 frames/s (10 on a software renderer, where each frame costs the processor: measured
  /// with leggen-workbench-bench) so the walk workers keep the cores.
  static constexpr int kIdleFrameIntervalMs = 15;
  static constexpr int kBusyFrameIntervalMs = 66;
  static constexpr int kBusySoftwareFrameIntervalMs = 100;
  /// Tells the replay whether walks are running beside it; it sets its frame rate by that
  /// (without a viewport only the readout follows the replay, every kReadoutIntervalMs).
  void setWalksRunning(bool running);
  ReplayBar* bar() { return m_bar; }

  /// Shows `spec` at rest (design mode). An invalid spec keeps the last valid shape on screen.
  void showDesign(const RobotSpec& spec);
  bool designMode() const { return !m_replaying; }
  /// The world the design stands on (checked; flat: the plane): its terrain is drawn under the
  /// robot, which stands where a walk on it starts (leggen/sim/start_height.h). Goes back to the
  /// design, as an edit does.
  void setDesignWorld(const WorldSpec& world);
  /// The design robot at rest as shown, and the terrain under it (null: the flat plane).
  const SceneFrame& designFrame() const { return m_designFrame; }
  const Terrain* designTerrain() const { return m_designTerrain.get(); }
  /// The smallest and largest designs ghosted around a co-designed robot (none for a fixed one).
  const std::vector<GhostRobot>& designGhosts() const { return m_designGhosts; }

  /// Re-walks `request` and plays it from the start (replay mode). A request made while one is
  /// being walked replaces any waiting one; the newest wins.
  void startReplay(ReplayRequest request);
  /// Blocks until every replay asked for is walked and the newest is shown (tests).
  void waitForReplay();
  /// A replay is being walked on the replay thread now.
  bool replayWalking() const { return m_watcher.isRunning(); }
  /// The replay on screen, if any, and what it is.
  const std::shared_ptr<const ReplayRecording>& recording() const { return m_player.recording(); }
  const std::optional<ReplayRequest>& replayRequest() const { return m_shown; }
  bool followChampion() const;

 signals:
  void replayStarted(const QString& label);
  void replayFailed(const QString& message);
  void championRequested();
  void individualRequested(int generation, int index);

 private:
  void launchNext();
  void replayWalked();
  void showFrame();
  void setDesignHud();
  /// The design robot at rest, the player stopped (edits and the Design button).
  void showDesignScene();

  ReplayPlayer m_player;
  QElapsedTimer m_readoutClock;  // since the bar's readout last changed
  ViewportWidget* m_viewport = nullptr;
  QLabel* m_message = nullptr;
  ReplayBar* m_bar = nullptr;
  bool m_replaying = false;
  std::vector<RobotPart> m_designParts;
  SceneFrame m_designFrame;                // the design robot at rest
  std::vector<GhostRobot> m_designGhosts;  // its smallest and largest designs, if it has ranges
  std::optional<RobotSpec> m_designSpec;   // the last valid design
  WorldSpec m_designWorld;
  std::shared_ptr<const Terrain> m_designTerrain;  // null for a flat world
  QString m_designSummary;
  QString m_designSpan;        // what the ghosts are, when there are some
  QThreadPool m_replayThread;  // one thread, at a lower priority: see launchNext
  QFutureWatcher<std::shared_ptr<ReplayRecording>> m_watcher;
  std::optional<ReplayRequest> m_running;  // being walked
  std::optional<ReplayRequest> m_next;     // waiting
  std::optional<ReplayRequest> m_shown;    // on screen
  QString m_lastError;
};

}  // namespace leggen::ui

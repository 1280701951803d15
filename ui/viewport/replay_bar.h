// The replay's controls under the viewport: play/pause, step back/forward, speed (0.1× to 8×), a
// timeline to scrub, loop; camera presets, follow the robot, trails and contacts; "follow the
// champion" (during a live run the replay swaps to each new best); a generation + index chooser;
// and the readout (time, D, G, B, F so far). It drives a ReplayPlayer and reflects its state;
// what the view and chooser controls do is up to the owner (signals).
#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QToolButton;

namespace leggen::ui {

class ElidedLabel;
class ReplayPlayer;

class ReplayBar : public QWidget {
  Q_OBJECT

 public:
  explicit ReplayBar(ReplayPlayer* player, QWidget* parent = nullptr);

  /// Enables the transport controls (off in the design preview, where nothing plays).
  void setReplayEnabled(bool on);
  void setTitle(const QString& text);
  void setReadout(const QString& text);
  /// The range of the generation chooser (the run's generations; −1: no run).
  void setGenerations(int last, int populationSize);
  /// Shows the walk being replayed in the generation + index chooser (−1: not from a run).
  void showChosen(int generation, int index);

  QToolButton* playButton() { return m_play; }
  QSlider* timeline() { return m_timeline; }
  QComboBox* speedBox() { return m_speed; }
  QCheckBox* loopBox() { return m_loop; }
  QCheckBox* followRobotBox() { return m_followRobot; }
  QCheckBox* followChampionBox() { return m_followChampion; }
  QCheckBox* trailsBox() { return m_trails; }
  QCheckBox* contactsBox() { return m_contacts; }
  QLabel* readout() { return m_readout; }
  ElidedLabel* title() { return m_title; }
  QSpinBox* generationBox() { return m_generation; }
  QSpinBox* indexBox() { return m_index; }

 signals:
  void presetRequested(int preset);  ///< OrbitCamera::Preset; −1 for reset
  void championRequested();
  void individualRequested(int generation, int index);
  void designRequested();

 private:
  void syncToPlayer();
  void syncTimeline();

  ReplayPlayer* m_player;
  ElidedLabel* m_title = nullptr;
  QToolButton* m_play = nullptr;
  QToolButton* m_back = nullptr;
  QToolButton* m_forward = nullptr;
  QComboBox* m_speed = nullptr;
  QSlider* m_timeline = nullptr;
  QCheckBox* m_loop = nullptr;
  QCheckBox* m_followRobot = nullptr;
  QCheckBox* m_followChampion = nullptr;
  QCheckBox* m_trails = nullptr;
  QCheckBox* m_contacts = nullptr;
  QSpinBox* m_generation = nullptr;
  QSpinBox* m_index = nullptr;
  QToolButton* m_walk = nullptr;
  QLabel* m_readout = nullptr;
};

}  // namespace leggen::ui

// Plays a ReplayRecording in time: play, pause, step a frame, speed 0.1× to 8×, seek (scrub), loop.
// Driven by a QTimer on the GUI thread; the clock is wall time × speed, so the walk plays at its
// real pace whatever the frame rate. advance() is public so tests drive it without waiting.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>

#include "leggen/replay/replay_recording.h"

namespace leggen::ui {

class ReplayPlayer : public QObject {
  Q_OBJECT

 public:
  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 8.0;

  explicit ReplayPlayer(QObject* parent = nullptr);

  /// Starts showing `recording` from t = 0, paused (nullptr: nothing to play).
  void setRecording(std::shared_ptr<const ReplayRecording> recording);
  const std::shared_ptr<const ReplayRecording>& recording() const { return m_recording; }

  double time() const { return m_time; }  ///< s of walk time shown
  std::size_t frameIndex() const { return m_frame; }
  const SceneFrame* frame() const;
  bool playing() const { return m_playing; }
  double speed() const { return m_speed; }
  bool loop() const { return m_loop; }

  void play();
  void pause();
  void togglePlaying();
  /// One frame (one control period) forward or back; pauses.
  void stepForward();
  void stepBack();
  /// Shows the frame at walk time `t` (s, clamped to the walk).
  void seek(double t);
  void setSpeed(double speed);  ///< clamped to [kMinSpeed, kMaxSpeed]
  void setLoop(bool loop);
  /// Wall time between frames while playing, ms (default 15, about 66 frames/s at most; the
  /// window asks for 33 while an evolution runs, so drawing leaves the cores to the walks).
  void setFrameInterval(int ms) { m_timer.setInterval(ms); }
  int frameInterval() const { return m_timer.interval(); }
  /// Moves the clock by `wallSeconds` × speed: at the end it stops, or with loop starts again.
  void advance(double wallSeconds);

 signals:
  void frameChanged(std::size_t frame);
  void playingChanged(bool playing);

 private:
  void showTime(double t);
  void tick();

  std::shared_ptr<const ReplayRecording> m_recording;
  QTimer m_timer;
  QElapsedTimer m_clock;
  double m_time = 0.0;
  std::size_t m_frame = 0;
  double m_speed = 1.0;
  bool m_playing = false;
  bool m_loop = false;
};

}  // namespace leggen::ui

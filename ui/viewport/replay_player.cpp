#include "viewport/replay_player.h"

#include <algorithm>
#include <cmath>

namespace leggen::ui {

ReplayPlayer::ReplayPlayer(QObject* parent) : QObject(parent) {
  m_timer.setInterval(15);  // ms; the viewport repaints at most once per screen refresh anyway
  m_timer.setTimerType(Qt::PreciseTimer);
  connect(&m_timer, &QTimer::timeout, this, &ReplayPlayer::tick);
}

void ReplayPlayer::setRecording(std::shared_ptr<const ReplayRecording> recording) {
  pause();
  m_recording = std::move(recording);
  m_time = 0.0;
  m_frame = 0;
  emit frameChanged(m_frame);
}

const SceneFrame* ReplayPlayer::frame() const {
  if (!m_recording || m_recording->frames.empty()) return nullptr;
  return &m_recording->frames[m_frame];
}

void ReplayPlayer::play() {
  if (!m_recording || m_playing) return;
  // Playing from the end starts again.
  if (m_time >= m_recording->duration()) showTime(0.0);
  m_playing = true;
  m_clock.start();
  m_timer.start();
  emit playingChanged(true);
}

void ReplayPlayer::pause() {
  if (!m_playing) return;
  m_playing = false;
  m_timer.stop();
  emit playingChanged(false);
}

void ReplayPlayer::togglePlaying() { m_playing ? pause() : play(); }

void ReplayPlayer::stepForward() {
  pause();
  if (m_recording && m_frame + 1 < m_recording->frames.size())
    showTime(m_recording->frames[m_frame + 1].time);
}

void ReplayPlayer::stepBack() {
  pause();
  if (m_recording && m_frame > 0) showTime(m_recording->frames[m_frame - 1].time);
}

void ReplayPlayer::seek(double t) { showTime(t); }

void ReplayPlayer::setSpeed(double speed) { m_speed = std::clamp(speed, kMinSpeed, kMaxSpeed); }

void ReplayPlayer::setLoop(bool loop) { m_loop = loop; }

void ReplayPlayer::advance(double wallSeconds) {
  if (!m_recording) return;
  const double end = m_recording->duration();
  double t = m_time + wallSeconds * m_speed;
  if (t >= end) {
    if (m_loop && end > 0.0) {
      t = std::fmod(t, end);
    } else {
      showTime(end);
      pause();
      return;
    }
  }
  showTime(t);
}

void ReplayPlayer::showTime(double t) {
  if (!m_recording) return;
  m_time = std::clamp(t, 0.0, m_recording->duration());
  const std::size_t frame = m_recording->frameAt(m_time);
  m_frame = frame;
  emit frameChanged(m_frame);
}

void ReplayPlayer::tick() {
  const double seconds = m_clock.nsecsElapsed() * 1e-9;
  m_clock.restart();
  advance(seconds);
}

}  // namespace leggen::ui

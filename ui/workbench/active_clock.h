// The time a run has spent running: wall time with its pauses left out, so that walks per second
// and the time left describe the walking, not the waiting. Its time source can be replaced
// (tests drive it by hand).
#pragma once

#include <QElapsedTimer>

#include <functional>

namespace leggen::ui {

class ActiveClock {
 public:
  /// Milliseconds on a monotonic clock.
  using Source = std::function<qint64()>;

  ActiveClock();
  void setSource(Source source) { m_source = std::move(source); }

  /// From zero, running.
  void start();
  void pause();
  void resume();
  bool isValid() const { return m_valid; }
  /// Running time since start(), s.
  double seconds() const;

 private:
  Source m_source;
  bool m_valid = false;
  bool m_running = false;
  qint64 m_runningSince = 0;  // source time of the last start or resume
  qint64 m_banked = 0;        // ms run before the last pause
};

}  // namespace leggen::ui

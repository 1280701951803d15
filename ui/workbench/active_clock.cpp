#include "workbench/active_clock.h"

#include <memory>

namespace leggen::ui {

ActiveClock::ActiveClock() {
  auto timer = std::make_shared<QElapsedTimer>();
  timer->start();
  m_source = [timer] { return timer->elapsed(); };
}

void ActiveClock::start() {
  m_valid = m_running = true;
  m_banked = 0;
  m_runningSince = m_source();
}

void ActiveClock::pause() {
  if (!m_running) return;
  m_banked += m_source() - m_runningSince;
  m_running = false;
}

void ActiveClock::resume() {
  if (!m_valid || m_running) return;
  m_running = true;
  m_runningSince = m_source();
}

double ActiveClock::seconds() const {
  if (!m_valid) return 0.0;
  return static_cast<double>(m_banked + (m_running ? m_source() - m_runningSince : 0)) / 1000.0;
}

}  // namespace leggen::ui

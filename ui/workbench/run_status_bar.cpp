#include "workbench/run_status_bar.h"

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace leggen::ui {

RunStatusBar::RunStatusBar(QStatusBar* bar) : QObject(bar) {
  m_state = new QLabel(tr("Ready"));
  m_state->setObjectName("runState");
  m_state->setMinimumWidth(150);
  m_progress = new QProgressBar;
  m_progress->setObjectName("runProgress");
  m_progress->setMaximumWidth(260);
  m_progress->setFormat(tr("%v / %m walks"));
  m_rate = new QLabel;
  m_rate->setObjectName("walkRate");
  m_eta = new QLabel;
  m_eta->setObjectName("runEta");
  // Room for the longest usual texts, so the status bar does not jump as the figures change.
  m_rate->setMinimumWidth(m_rate->fontMetrics().horizontalAdvance(tr("%1 walks/s").arg(888.8, 0, 'f', 1)));
  m_eta->setMinimumWidth(m_eta->fontMetrics().horizontalAdvance(tr("ETA ≤ %1").arg("88 h 88 min")));
  m_timer = new QTimer(this);
  m_timer->setSingleShot(true);
  m_timer->setInterval(kIntervalMs);
  connect(m_timer, &QTimer::timeout, this, [this] { update(); });
  for (QWidget* w : {static_cast<QWidget*>(m_state), static_cast<QWidget*>(m_progress),
                     static_cast<QWidget*>(m_rate), static_cast<QWidget*>(m_eta)})
    bar->addPermanentWidget(w);
  m_progress->hide();  // no walks to count before a run
}

void RunStatusBar::showState(EvolutionController::State state) {
  switch (state) {
    case EvolutionController::State::Idle: m_state->setText(tr("Ready")); break;
    case EvolutionController::State::Running:
      m_state->setText(tr("Running"));
      m_clock.resume();
      break;
    case EvolutionController::State::Paused:
      m_state->setText(tr("Paused"));
      m_clock.pause();
      break;
    case EvolutionController::State::Stopping: m_state->setText(tr("Stopping…")); break;
  }
}

qint64 RunStatusBar::walksFrom(int generation) const {
  return std::max<qint64>(0, m_budget - static_cast<qint64>(generation) * m_generationSize);
}

void RunStatusBar::runStarted(const RunStatus& status) {
  m_budget = status.evaluationBudget;
  m_generationSize = status.generationSize;
  m_walksAtStart = m_used = status.evaluationsUsed;
  m_expected = m_used + walksFrom(status.nextGeneration);
  m_clock.start();
  m_rate->clear();
  m_eta->clear();
  m_progress->show();
  update();
}

void RunStatusBar::walkDone(qint64 used, int generation, int done, int total) {
  m_used = used;
  // This generation walks `total` (its unchanged copies are not walked); the later ones at most
  // their size each.
  m_expected = used - done + total + walksFrom(generation + 1);
  if (!m_timer->isActive()) m_timer->start();
}

void RunStatusBar::generationDone(qint64 used, int generation) {
  m_timer->stop();
  m_used = used;
  m_expected = used + walksFrom(generation + 1);
  update();
}

void RunStatusBar::runEnded(const RunStatus& status) {
  m_timer->stop();
  m_used = status.evaluationsUsed;
  m_expected = m_used + (status.finished ? 0 : walksFrom(status.nextGeneration));
  m_clock.pause();
  update();
  m_rate->clear();
  m_eta->clear();
}

void RunStatusBar::batchEnded() {
  m_rate->clear();
  m_eta->clear();
}

QString RunStatusBar::summary() const {
  const double seconds = m_clock.seconds();
  const qint64 walked = m_used - m_walksAtStart;
  if (walked <= 0 || seconds <= 0) return tr("%1 walks").arg(walked);
  return tr("%1 walks in %2, %3 walks/s")
      .arg(walked)
      .arg(formatDuration(seconds))
      .arg(static_cast<double>(walked) / seconds, 0, 'f', 1);
}

void RunStatusBar::update() {
  m_progress->setRange(0, static_cast<int>(std::max<qint64>(1, m_expected)));
  m_progress->setValue(static_cast<int>(std::min(m_used, m_expected)));
  const double seconds = m_clock.seconds();
  const double walked = static_cast<double>(m_used - m_walksAtStart);
  // (Not in the first moments of a run: the rate would be noise.)
  if (seconds > 0.2 && walked > 0) {
    const double rate = walked / seconds;
    m_rate->setText(tr("%1 walks/s").arg(rate, 0, 'f', 1));
    // (The later generations' unchanged copies are not walked: the time left is an upper bound.)
    m_eta->setText(tr("ETA ≤ %1").arg(formatDuration(static_cast<double>(m_expected - m_used) / rate)));
  }
}

QString RunStatusBar::formatEstimate(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return QStringLiteral("–");
  if (seconds < 59.5) return tr("%1 s").arg(std::max(1.0, std::round(seconds)));
  if (seconds < 90 * 60) return tr("%1 min").arg(std::round(seconds / 60));
  if (seconds < 48 * 3600) return tr("%1 h").arg(seconds / 3600, 0, 'f', 1);
  return tr("%1 days").arg(seconds / 86400, 0, 'f', 1);
}

QString RunStatusBar::formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return QStringLiteral("–");
  const qint64 s = static_cast<qint64>(seconds + 0.5);
  if (s >= 3600) return tr("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
  if (s >= 60) return tr("%1 min %2 s").arg(s / 60).arg(s % 60);
  return tr("%1 s").arg(s);
}

}  // namespace leggen::ui

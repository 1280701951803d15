#include "workbench/run_status_bar.h"

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QTimer>

#include <cmath>

namespace leggen::ui {

RunStatusBar::RunStatusBar(QStatusBar* bar) : QObject(bar) {
  m_state = new QLabel(tr("Ready"));
  m_state->setObjectName("runState");
  m_state->setMinimumWidth(150);
  m_progress = new QProgressBar;
  m_progress->setObjectName("runProgress");
  m_progress->setMaximumWidth(260);
  m_progress->setRange(0, 1);
  m_progress->setValue(0);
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
}

void RunStatusBar::showState(EvolutionController::State state) {
  switch (state) {
    case EvolutionController::State::Idle: m_state->setText(tr("Ready")); break;
    case EvolutionController::State::Running: m_state->setText(tr("Running")); break;
    case EvolutionController::State::Paused: m_state->setText(tr("Paused")); break;
    case EvolutionController::State::Stopping: m_state->setText(tr("Stopping…")); break;
  }
}

void RunStatusBar::runStarted(qint64 used, qint64 budget) {
  m_budget = budget;
  m_walksAtStart = m_used = used;
  m_clock.start();
  update();
}

void RunStatusBar::walkDone(qint64 used) {
  m_used = used;
  if (!m_timer->isActive()) m_timer->start();
}

void RunStatusBar::generationDone(qint64 used) {
  m_timer->stop();
  m_used = used;
  update();
}

void RunStatusBar::runEnded(qint64 used, qint64 budget) {
  m_timer->stop();
  m_used = used;
  m_budget = budget;
  update(true);
  m_eta->clear();
}

void RunStatusBar::batchEnded() { m_eta->clear(); }

void RunStatusBar::update(bool ended) {
  m_progress->setRange(0, static_cast<int>(std::max<qint64>(1, m_budget)));
  m_progress->setValue(static_cast<int>(std::min(m_used, m_budget)));
  const double seconds = m_clock.isValid() ? m_clock.elapsed() / 1000.0 : 0.0;
  const double walked = static_cast<double>(m_used - m_walksAtStart);
  // (Not in the first moments of a run: the rate would be noise. At its end: the run's own.)
  if ((seconds > 0.2 || (ended && seconds > 0)) && walked > 0) {
    const double rate = walked / seconds;
    m_rate->setText(tr("%1 walks/s").arg(rate, 0, 'f', 1));
    // (The GA does not walk unchanged copies, so the budget is an upper bound: ETA is too.)
    m_eta->setText(tr("ETA ≤ %1").arg(formatDuration(static_cast<double>(m_budget - m_used) / rate)));
  }
}

QString RunStatusBar::formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return QStringLiteral("–");
  const qint64 s = static_cast<qint64>(seconds + 0.5);
  if (s >= 3600) return tr("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
  if (s >= 60) return tr("%1 min %2 s").arg(s / 60).arg(s % 60);
  return tr("%1 s").arg(s);
}

}  // namespace leggen::ui

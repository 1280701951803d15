// The run's figures in the window's status bar: its state, walks done of the budget, walks per
// second and the time left. Walks end many times a second, so the figures follow at most every
// kIntervalMs (each change re-lays out and repaints the bar: processor time the walk workers
// would miss).
#pragma once

#include <QElapsedTimer>
#include <QObject>

#include "workbench/evolution_controller.h"

class QLabel;
class QProgressBar;
class QStatusBar;
class QTimer;

namespace leggen::ui {

class RunStatusBar : public QObject {
  Q_OBJECT

 public:
  /// Adds its widgets to `bar` (as permanent widgets, right-aligned).
  explicit RunStatusBar(QStatusBar* bar);

  static constexpr int kIntervalMs = 250;

  void showState(EvolutionController::State state);
  /// A run started (or resumed) with `used` of its `budget` walks done.
  void runStarted(qint64 used, qint64 budget);
  /// A walk ended; the bar follows within kIntervalMs.
  void walkDone(qint64 used);
  /// A generation was recorded: the bar follows at once.
  void generationDone(qint64 used);
  /// The run ended with `used` walks in its folder: its own rate stays, the time left goes.
  void runEnded(qint64 used, qint64 budget);
  /// A batch ended: no time left to show.
  void batchEnded();

  /// "1 h 5 min", "3 min 20 s", "42 s"; "–" for an unknown time.
  static QString formatDuration(double seconds);

 private:
  void update(bool ended = false);

  QLabel* m_state;
  QProgressBar* m_progress;
  QLabel* m_rate;
  QLabel* m_eta;
  QTimer* m_timer;
  QElapsedTimer m_clock;
  qint64 m_walksAtStart = 0;
  qint64 m_used = 0;  // the newest figure, shown when m_timer fires
  qint64 m_budget = 0;
};

}  // namespace leggen::ui

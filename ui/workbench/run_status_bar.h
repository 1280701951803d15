// The run's figures in the window's status bar: its state, walks done of the walks it will make,
// walks per second and the time left (both over the time it ran, its pauses left out). Walks end
// many times a second, so the figures follow at most every kIntervalMs (each change re-lays out
// and repaints the bar: processor time the walk workers would miss). Before the first run the
// figures are hidden; after a run only its summary is left (summary()).
#pragma once

#include <QObject>

#include "workbench/active_clock.h"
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

  /// The run's state; a pause stops the clock of the walks-per-second figure.
  void showState(EvolutionController::State state);
  /// A run started (or resumed) where `status` says.
  void runStarted(const RunStatus& status);
  /// Walk `done` of the `total` that `generation` walks ended, `used` walks made in all; the bar
  /// follows within kIntervalMs.
  void walkDone(qint64 used, int generation, int done, int total);
  /// `generation` was recorded with `used` walks made: the bar follows at once.
  void generationDone(qint64 used, int generation);
  /// The run ended where `status` says: the walks its folder holds; the rate and time left go.
  void runEnded(const RunStatus& status);
  /// A batch ended: no rate or time left to show.
  void batchEnded();
  /// The last run's walks, running time and walks per second ("48 walks in 12 s, 4.0 walks/s").
  QString summary() const;

  /// Replaces the clock's time source (ms; tests).
  void setTimeSource(ActiveClock::Source source) { m_clock.setSource(std::move(source)); }

  /// "1 h 5 min", "3 min 20 s", "42 s"; "–" for an unknown time.
  static QString formatDuration(double seconds);
  /// A duration as an estimate says it, to two figures: "45 s", "22 min", "2.5 h", "4.2 days".
  static QString formatEstimate(double seconds);

 private:
  void update();
  /// Walks the generations from `generation` on will make at most (the GA does not walk the
  /// copies it keeps unchanged, so fewer when they come).
  qint64 walksFrom(int generation) const;

  QLabel* m_state;
  QProgressBar* m_progress;
  QLabel* m_rate;
  QLabel* m_eta;
  QTimer* m_timer;
  ActiveClock m_clock;
  qint64 m_walksAtStart = 0;
  qint64 m_used = 0;      // the newest figure, shown when m_timer fires
  qint64 m_expected = 0;  // walks the run will have made at its end (at most)
  qint64 m_budget = 0;    // individuals of all its generations
  int m_generationSize = 0;
};

}  // namespace leggen::ui

// The object that runs an evolution, living on the controller's worker thread (a controller
// and a worker). It owns the EvolutionRun and the walk processes; the GUI sees only the copies it sends.
#pragma once

#include <QObject>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>

#include "leggen/run/evaluator.h"
#include "workbench/evolution_types.h"

namespace leggen::ui {

class EvolutionWorker : public QObject {
  Q_OBJECT

 public:
  EvolutionWorker() = default;
  Q_DISABLE_COPY_MOVE(EvolutionWorker)

  /// Thread-safe controls, called from the GUI thread while run() is busy.
  /// Stop: the walks in progress are abandoned at once, and the run folder stays at its last
  /// checkpoint (generations are recorded whole or not at all), so it resumes.
  void requestStop();
  /// Pause: no new walk is started after the walks in progress finish; resume goes on.
  void setPaused(bool paused);
  /// Pause after generation `generation` is recorded, before any walk of the next: set in the
  /// worker's own thread as the generation is recorded, so it holds however fast the run goes
  /// (a pause asked for from the GUI arrives when the GUI has handled the generation's signal).
  /// Once taken it is cleared; -1 clears it.
  void setPauseAfterGeneration(int generation);
  /// Clears the stop and pause requests of an earlier run (before a new run is queued); a pause
  /// after a generation asked for the run about to start stays.
  void prepareRun();

 public slots:
  /// Runs the request to its end, to a stop, or to a failure (never throws).
  void run(const leggen::ui::RunRequest& request);
  /// Runs (or continues) a batch on one queue of walks (leggen/run/batch_queue.h): several runs
  /// are in flight at once, and one of them, the earliest in flight, is reported like a single
  /// run (batchRunStarted, started, then its generations so far and walkDone, walksRecorded,
  /// generationFinished as they come), until it ends (batchRunEnded) and the next earliest is
  /// reported. Every other run says batchRunProgressed after each of its generations, and
  /// batchRunEnded; batchEnded at the end or after a stop (never throws; failed() if the set
  /// cannot be read).
  void runBatch(const leggen::ui::BatchRequest& request);

 signals:
  void started(const leggen::ui::RunStatus& status);
  /// After each walk: `done` of `total` walks of `generation`; evaluations used by the run; the
  /// walk's figures (as individuals.csv will record them).
  void walkDone(int generation, int done, int total, qint64 evaluationsUsed,
                const leggen::ui::WalkRecord& walk);
  /// After each generation, its walks as recorded in individuals.csv, then its statistics.
  void walksRecorded(const QVector<leggen::ui::WalkRecord>& walks);
  void generationFinished(const leggen::GenerationStats& stats, const leggen::ui::WalkRecord& champion);
  /// The finished run's champion is being walked at the reference steps; then its walk of median
  /// distance at `timeStep` (s).
  void referenceCheckStarted();
  void championChecked(double timeStep, const leggen::ui::WalkRecord& reference);
  void paused();
  void resumed();
  /// The run ended (finished or stopped); the folder is complete up to its last generation.
  void ended(const leggen::ui::RunStatus& status);
  void failed(const QString& message);
  void batchRunStarted(int index, int runs, const QString& label, qint64 seed, const QString& dir,
                       bool alreadyFinished);
  void batchRunEnded(int index, const QString& dir, const QString& error);
  /// A run of the batch that is not the one reported recorded a generation.
  void batchRunProgressed(const QString& dir);
  void batchEnded(const leggen::ui::BatchStatus& status);

 private:
  struct RunReporter;
  class StoppablePool;
  class StoppableWalkPool;
  class BatchFocus;
  // Blocks while paused; returns false if a stop was requested.
  bool waitWhilePaused();
  // Generation `generation` is recorded: pauses if that was asked for.
  void generationRecorded(int generation);

  std::atomic<bool> m_stopRequested{false};
  std::mutex m_mutex;
  std::condition_variable m_wake;
  bool m_paused = false;  // guarded by m_mutex
  int m_pauseAfter = -1;  // likewise: the generation to pause after, or -1
  std::mutex m_poolMutex;
  std::function<void()> m_interruptWalks;  // of the run or batch going, guarded by m_poolMutex
};

}  // namespace leggen::ui

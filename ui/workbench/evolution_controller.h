// The GUI-thread side of an evolution (a controller and a worker, as in the Qt docs). Owns a
// QThread and an EvolutionWorker moved onto it; commands go in as queued calls, results come out
// as queued signals carrying copies. Destroying the controller stops a run cleanly and waits.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QThread>

#include "workbench/evolution_types.h"

namespace leggen::ui {

class EvolutionWorker;

class EvolutionController : public QObject {
  Q_OBJECT

 public:
  enum class State { Idle, Running, Paused, Stopping };
  Q_ENUM(State)

  explicit EvolutionController(QObject* parent = nullptr);
  ~EvolutionController() override;
  Q_DISABLE_COPY_MOVE(EvolutionController)

  State state() const { return m_state; }
  bool busy() const { return m_state != State::Idle; }

  /// Starts a new run in `dir` (which must not hold a run) with `workers` walk processes.
  /// Returns false (and does nothing) if a run is already going.
  bool start(const RunConfig& config, const QString& dir, int workers);
  /// Continues the unfinished run in `dir`.
  bool resumeRun(const QString& dir, int workers);
  /// Runs (or continues) the experiment set `setFile` into the batch folder `dir`, as
  /// `leggen-cli batch` does; pause and stop work as for a run (a stopped batch continues when
  /// started again on the same folder).
  bool startBatch(const QString& setFile, const QString& dir, int workers,
                  const std::vector<std::uint64_t>& seeds = {},
                  const std::vector<std::string>& overrides = {});
  /// Pause takes effect after the walks in progress; resume continues.
  void pause();
  /// The run in progress, or the next one started, pauses itself once generation `generation`
  /// is recorded, before it walks on (-1: not). Unlike pause() from a generation's signal, it
  /// holds for a run faster than the window's handling of its signals (tests, scripted use).
  void pauseAfterGeneration(int generation);
  void resume();
  /// Stops at the next walk that finishes (a fraction of a walk's time); the folder stays at its
  /// last whole generation and can be resumed (here or with `leggen-cli resume`).
  void stop();
  /// Stops and blocks until the worker is idle (window closing).
  void stopAndWait();

  /// Path of leggen-cli, which runs the walks (default: next to this program).
  void setWorkerProgram(const QString& path) { m_workerProgram = path; }
  QString workerProgram() const { return m_workerProgram; }

 signals:
  void stateChanged(leggen::ui::EvolutionController::State state);
  void started(const leggen::ui::RunStatus& status);
  void walkDone(int generation, int done, int total, qint64 evaluationsUsed,
                const leggen::ui::WalkRecord& walk);
  void walksRecorded(const QVector<leggen::ui::WalkRecord>& walks);
  void generationFinished(const leggen::GenerationStats& stats, const leggen::ui::WalkRecord& champion);
  void referenceCheckStarted();
  void championChecked(double timeStep, const leggen::ui::WalkRecord& reference);
  void ended(const leggen::ui::RunStatus& status);
  void failed(const QString& message);
  void runRequested(const leggen::ui::RunRequest& request);      // to the worker (queued)
  void batchRequested(const leggen::ui::BatchRequest& request);  // to the worker (queued)
  /// A batch's run `index` of `runs` begins (or is skipped: already finished).
  void batchRunStarted(int index, int runs, const QString& label, qint64 seed, const QString& dir,
                       bool alreadyFinished);
  void batchRunEnded(int index, const QString& dir, const QString& error);
  /// A run of the batch other than the one reported recorded a generation.
  void batchRunProgressed(const QString& dir);
  void batchEnded(const leggen::ui::BatchStatus& status);

 private:
  bool launch(RunRequest request);
  void setState(State state);

  QThread m_thread;
  EvolutionWorker* m_worker = nullptr;  // lives on m_thread, deleted when it finishes
  State m_state = State::Idle;
  QString m_workerProgram;
};

}  // namespace leggen::ui

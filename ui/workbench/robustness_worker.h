// A robustness measurement (leggen/run/robustness.h) off the GUI thread: a controller on the GUI
// thread and a worker on its own QThread, as for evolutions (evolution_controller.h). The worker
// owns the `leggen-cli worker` processes for the measurement's lifetime only; Stop interrupts
// the walks in progress and ends the processes.
#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <QThread>

#include <atomic>
#include <functional>
#include <mutex>
#include <vector>

#include "leggen/run/robustness.h"

namespace leggen::ui {

/// What to measure: the subjects on the request's drawn worlds, with `workers` walk processes.
struct RobustnessJob {
  std::vector<RobustnessSubject> subjects;
  RobustnessRequest request;
  int workers = 1;
  QString workerProgram;  ///< path of leggen-cli, started as `leggen-cli worker`
};

class RobustnessWorker : public QObject {
  Q_OBJECT

 public:
  RobustnessWorker() = default;
  Q_DISABLE_COPY_MOVE(RobustnessWorker)

  /// Thread-safe: the walks in progress are abandoned at once.
  void requestStop();
  /// Clears an earlier stop request (before a new job is queued).
  void prepare() { m_stopRequested = false; }

 public slots:
  /// Runs the job to its end, to a stop or to a failure (never throws).
  void run(const leggen::ui::RobustnessJob& job);

 signals:
  /// The walk processes are up (their ids, for tests and for the status).
  void workersStarted(const QVector<qint64>& pids);
  void progressed(qint64 done, qint64 total);
  void finished(const std::vector<leggen::RobustnessWalk>& walks);
  /// Stopped by requestStop; the walk processes have ended.
  void stopped();
  void failed(const QString& message);

 private:
  std::atomic<bool> m_stopRequested{false};
  std::mutex m_poolMutex;
  std::function<void()> m_interrupt;  // of the pool going, guarded by m_poolMutex
};

/// The GUI-thread side. Destroying it stops a measurement and waits for it.
class RobustnessController : public QObject {
  Q_OBJECT

 public:
  explicit RobustnessController(QObject* parent = nullptr);
  ~RobustnessController() override;
  Q_DISABLE_COPY_MOVE(RobustnessController)

  bool busy() const { return m_busy; }
  /// Starts `job` (its workerProgram is this controller's); false if one is going.
  bool start(RobustnessJob job);
  /// Asks the measurement going to stop; `stopped` follows within tens of milliseconds.
  void stop();

  /// Path of leggen-cli (default: next to this program).
  void setWorkerProgram(const QString& path) { m_workerProgram = path; }
  QString workerProgram() const { return m_workerProgram; }

 signals:
  void busyChanged(bool busy);
  void workersStarted(const QVector<qint64>& pids);
  void progressed(qint64 done, qint64 total);
  void finished(const std::vector<leggen::RobustnessWalk>& walks);
  void stopped();
  void failed(const QString& message);
  void jobRequested(const leggen::ui::RobustnessJob& job);  // to the worker (queued)

 private:
  void setBusy(bool busy);

  QThread m_thread;
  RobustnessWorker* m_worker = nullptr;  // lives on m_thread, deleted when it finishes
  bool m_busy = false;
  QString m_workerProgram;
};

}  // namespace leggen::ui

Q_DECLARE_METATYPE(leggen::ui::RobustnessJob)
Q_DECLARE_METATYPE(std::vector<leggen::RobustnessWalk>)

#include "workbench/robustness_worker.h"

#include <QCoreApplication>

#include <algorithm>

#include "leggen/run/process_walk_pool.h"

namespace leggen::ui {
namespace {

// Thrown from the pool's interrupt handler to leave runRobustness at once.
struct StopRequested {};

}  // namespace

void RobustnessWorker::requestStop() {
  m_stopRequested = true;
  std::lock_guard lock(m_poolMutex);
  if (m_interrupt) m_interrupt();
}

void RobustnessWorker::run(const RobustnessJob& job) {
  try {
    std::vector<RobustnessWalk> walks;
    {
      // (nice 5, as the evolution's workers: the window is served first.)
      ProcessWalkPool pool({job.workerProgram.toStdString(), "worker", "--nice", "5"},
                           std::max(1, job.workers));
      pool.setInterruptHandler([this] {
        if (m_stopRequested) throw StopRequested{};
      });
      {
        std::lock_guard lock(m_poolMutex);
        m_interrupt = [&pool] { pool.interrupt(); };
      }
      // The pool stops being reachable before it is destroyed, whichever way this ends.
      struct Unhook {
        RobustnessWorker* worker;
        ~Unhook() {
          std::lock_guard lock(worker->m_poolMutex);
          worker->m_interrupt = nullptr;
        }
      } unhook{this};
      QVector<qint64> pids;
      for (const pid_t p : pool.workerPids()) pids.push_back(p);
      emit workersStarted(pids);
      if (m_stopRequested) throw StopRequested{};  // asked before the pool could be interrupted
      walks = runRobustness(job.subjects, job.request, pool, [this](std::size_t done, std::size_t total) {
        emit progressed(static_cast<qint64>(done), static_cast<qint64>(total));
      });
    }  // the walk processes end here, before the GUI hears of the end
    emit finished(walks);
  } catch (const StopRequested&) {
    emit stopped();
  } catch (const std::exception& e) {
    emit failed(QString::fromUtf8(e.what()));
  }
}

RobustnessController::RobustnessController(QObject* parent)
    : QObject(parent), m_workerProgram(QCoreApplication::applicationDirPath() + "/leggen-cli") {
  qRegisterMetaType<leggen::ui::RobustnessJob>();
  qRegisterMetaType<std::vector<leggen::RobustnessWalk>>();
  qRegisterMetaType<QVector<qint64>>();
  m_worker = new RobustnessWorker;
  m_worker->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
  connect(this, &RobustnessController::jobRequested, m_worker, &RobustnessWorker::run, Qt::QueuedConnection);
  connect(m_worker, &RobustnessWorker::workersStarted, this, &RobustnessController::workersStarted);
  connect(m_worker, &RobustnessWorker::progressed, this, &RobustnessController::progressed);
  connect(m_worker, &RobustnessWorker::finished, this, [this](const std::vector<RobustnessWalk>& walks) {
    setBusy(false);
    emit finished(walks);
  });
  connect(m_worker, &RobustnessWorker::stopped, this, [this] {
    setBusy(false);
    emit stopped();
  });
  connect(m_worker, &RobustnessWorker::failed, this, [this](const QString& message) {
    setBusy(false);
    emit failed(message);
  });
  m_thread.setObjectName("robustness");
  m_thread.start();
}

RobustnessController::~RobustnessController() {
  m_worker->requestStop();
  m_thread.quit();  // after the run slot returns
  m_thread.wait();
}

bool RobustnessController::start(RobustnessJob job) {
  if (m_busy) return false;
  job.workerProgram = m_workerProgram;
  m_worker->prepare();
  setBusy(true);
  emit jobRequested(job);
  return true;
}

void RobustnessController::stop() {
  if (m_busy) m_worker->requestStop();
}

void RobustnessController::setBusy(bool busy) {
  if (busy == m_busy) return;
  m_busy = busy;
  emit busyChanged(busy);
}

}  // namespace leggen::ui

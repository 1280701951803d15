#include "workbench/evolution_controller.h"

#include <QCoreApplication>
#include <QEventLoop>

#include "workbench/evolution_worker.h"

namespace leggen::ui {

void registerEvolutionTypes() {
  qRegisterMetaType<leggen::GenerationStats>();
  qRegisterMetaType<leggen::ui::WalkRecord>();
  qRegisterMetaType<QVector<leggen::ui::WalkRecord>>();
  qRegisterMetaType<leggen::ui::RunRequest>();
  qRegisterMetaType<leggen::ui::RunStatus>();
  qRegisterMetaType<leggen::ui::BatchRequest>();
  qRegisterMetaType<leggen::ui::BatchStatus>();
}

EvolutionController::EvolutionController(QObject* parent)
    : QObject(parent), m_workerProgram(QCoreApplication::applicationDirPath() + "/leggen-cli") {
  registerEvolutionTypes();
  m_worker = new EvolutionWorker;
  m_worker->moveToThread(&m_thread);
  connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
  connect(this, &EvolutionController::runRequested, m_worker, &EvolutionWorker::run, Qt::QueuedConnection);
  connect(this, &EvolutionController::batchRequested, m_worker, &EvolutionWorker::runBatch,
          Qt::QueuedConnection);
  connect(m_worker, &EvolutionWorker::batchRunStarted, this, &EvolutionController::batchRunStarted);
  connect(m_worker, &EvolutionWorker::batchRunEnded, this, &EvolutionController::batchRunEnded);
  connect(m_worker, &EvolutionWorker::batchRunProgressed, this, &EvolutionController::batchRunProgressed);
  connect(m_worker, &EvolutionWorker::batchEnded, this, [this](const BatchStatus& s) {
    setState(State::Idle);
    emit batchEnded(s);
  });
  // Results: queued into this (GUI) thread, then passed on.
  connect(m_worker, &EvolutionWorker::started, this, &EvolutionController::started);
  connect(m_worker, &EvolutionWorker::walkDone, this, &EvolutionController::walkDone);
  connect(m_worker, &EvolutionWorker::walksRecorded, this, &EvolutionController::walksRecorded);
  connect(m_worker, &EvolutionWorker::generationFinished, this, &EvolutionController::generationFinished);
  connect(m_worker, &EvolutionWorker::referenceCheckStarted, this,
          &EvolutionController::referenceCheckStarted);
  connect(m_worker, &EvolutionWorker::championChecked, this, &EvolutionController::championChecked);
  connect(m_worker, &EvolutionWorker::paused, this, [this] {
    if (m_state == State::Running) setState(State::Paused);
  });
  connect(m_worker, &EvolutionWorker::resumed, this, [this] {
    if (m_state == State::Paused) setState(State::Running);
  });
  connect(m_worker, &EvolutionWorker::ended, this, [this](const RunStatus& s) {
    setState(State::Idle);
    emit ended(s);
  });
  connect(m_worker, &EvolutionWorker::failed, this, [this](const QString& message) {
    setState(State::Idle);
    emit failed(message);
  });
  m_thread.setObjectName("evolution");
  m_thread.start();
}

EvolutionController::~EvolutionController() {
  m_worker->requestStop();
  m_worker->setPaused(false);
  m_thread.quit();  // after the run slot returns
  m_thread.wait();
}

bool EvolutionController::start(const RunConfig& config, const QString& dir, int workers) {
  RunRequest r;
  r.config = config;
  r.dir = dir;
  r.workers = workers;
  return launch(r);
}

bool EvolutionController::resumeRun(const QString& dir, int workers) {
  RunRequest r;
  r.resume = true;
  r.dir = dir;
  r.workers = workers;
  return launch(r);
}

bool EvolutionController::startBatch(const QString& setFile, const QString& dir, int workers,
                                     const std::vector<std::uint64_t>& seeds,
                                     const std::vector<std::string>& overrides) {
  if (busy()) return false;
  BatchRequest request{setFile, dir, workers, m_workerProgram, seeds, overrides};
  m_worker->prepareRun();
  setState(State::Running);
  emit batchRequested(request);
  return true;
}

bool EvolutionController::launch(RunRequest request) {
  if (busy()) return false;
  request.workerProgram = m_workerProgram;
  m_worker->prepareRun();
  setState(State::Running);
  emit runRequested(request);
  return true;
}

void EvolutionController::pause() {
  if (m_state != State::Running) return;
  m_worker->setPaused(true);
}

void EvolutionController::pauseAfterGeneration(int generation) {
  m_worker->setPauseAfterGeneration(generation);
}

void EvolutionController::resume() {
  if (m_state != State::Paused && m_state != State::Running) return;
  m_worker->setPaused(false);
}

void EvolutionController::stop() {
  if (m_state == State::Idle || m_state == State::Stopping) return;
  setState(State::Stopping);
  m_worker->requestStop();
}

void EvolutionController::stopAndWait() {
  if (m_state == State::Idle) return;
  stop();
  QEventLoop loop;
  connect(this, &EvolutionController::stateChanged, &loop, [&loop](State s) {
    if (s == State::Idle) loop.quit();
  });
  if (m_state != State::Idle) loop.exec(QEventLoop::ExcludeUserInputEvents);
}

void EvolutionController::setState(State state) {
  if (state == m_state) return;
  m_state = state;
  emit stateChanged(state);
}

}  // namespace leggen::ui

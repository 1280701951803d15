#include "app/evolution_worker.h"

#include "app/run_folder_reader.h"
#include "leggen/error.h"

namespace leggen::ui {
namespace {

// Thrown from the walk callback to leave EvolutionRun::step() before it records anything.
struct StopRequested {};

RunStatus statusOf(const EvolutionRun& run) {
  RunStatus s;
  s.dir = QString::fromStdString(run.dir());
  s.nextGeneration = run.generation();
  s.evaluationsUsed = static_cast<std::int64_t>(run.evaluationsUsed());
  s.evaluationBudget = run.evaluationBudget();
  s.finished = run.finished();
  return s;
}

}  // namespace

void EvolutionWorker::requestStop() {
  m_stopRequested = true;
  std::lock_guard lock(m_mutex);
  m_wake.notify_all();
}

void EvolutionWorker::setPaused(bool paused) {
  std::lock_guard lock(m_mutex);
  m_paused = paused;
  m_wake.notify_all();
}

void EvolutionWorker::prepareRun() {
  std::lock_guard lock(m_mutex);
  m_stopRequested = false;
  m_paused = false;
}

bool EvolutionWorker::waitWhilePaused() {
  std::unique_lock lock(m_mutex);
  if (m_paused && !m_stopRequested) {
    emit paused();
    m_wake.wait(lock, [this] { return !m_paused || m_stopRequested; });
    if (!m_stopRequested) emit resumed();
  }
  return !m_stopRequested;
}

void EvolutionWorker::run(const RunRequest& request) {
  std::unique_ptr<EvolutionRun> run;
  try {
    // Open or create the folder first: bad input fails here, before any walk starts.
    run = request.resume ? EvolutionRun::open(request.dir.toStdString())
                         : EvolutionRun::create(request.dir.toStdString(), request.config);
    std::int64_t csvOffset = 0;
    readWalkRecords(request.dir, &csvOffset);  // skip the rows of earlier sessions
    emit started(statusOf(*run));
    if (run->finished()) {
      emit ended(statusOf(*run));
      return;
    }
    auto evaluator = std::make_unique<ProcessPoolEvaluator>(
        run->config().setup,
        std::vector<std::string>{request.workerProgram.toStdString(), "worker"},
        std::max(1, request.workers));

    RunProgress progress;
    const std::int64_t usedBefore = static_cast<std::int64_t>(run->evaluationsUsed());
    std::int64_t walked = 0;  // walks of earlier generations of this session
    progress.onWalk = [&](const WalkDone& w) {
      emit walkDone(w.generation, static_cast<int>(w.done), static_cast<int>(w.total),
                    usedBefore + walked + static_cast<std::int64_t>(w.done),
                    WalkRecord{w.generation, static_cast<int>(w.index), w.walk.fitness,
                               w.walk.distance, w.walk.instability, w.walk.contacts});
      // Pause after the walks in progress (the pool starts no new one while we wait here);
      // stop at once: the generation is not recorded, the folder stays at its checkpoint.
      if (!waitWhilePaused()) throw StopRequested{};
    };
    progress.onGeneration = [&](const GenerationStats& stats, const Champion& c) {
      walked = static_cast<std::int64_t>(stats.evaluations) - usedBefore;
      const std::vector<WalkRecord> rows = readWalkRecords(request.dir, &csvOffset);
      emit walksRecorded(QVector<WalkRecord>(rows.begin(), rows.end()));
      emit generationFinished(stats, WalkRecord{c.generation, static_cast<int>(c.index),
                                                c.walk.fitness, c.walk.distance,
                                                c.walk.instability, c.walk.contacts});
    };
    try {
      while (!run->finished() && waitWhilePaused()) run->step(*evaluator, progress);
      evaluator.reset();
    } catch (const StopRequested&) {
      // The interrupted generation was not recorded: end the walks still running, and reopen
      // the folder (at its last checkpoint) for the true status.
      evaluator.reset();
      run = EvolutionRun::open(request.dir.toStdString());
    }
    emit ended(statusOf(*run));
  } catch (const std::exception& e) {
    emit failed(QString::fromUtf8(e.what()));
  }
}

}  // namespace leggen::ui

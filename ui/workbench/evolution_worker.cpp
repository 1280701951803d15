#include "workbench/evolution_worker.h"

#include <filesystem>
#include <optional>
#include <set>

#include "leggen/common/error.h"
#include "leggen/run/batch.h"
#include "leggen/run/batch_queue.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/experiment_set.h"
#include "leggen/run/process_walk_pool.h"

namespace leggen::ui {
namespace {

namespace fs = std::filesystem;

// Thrown from the walk callback to leave EvolutionRun::step() before it records anything.
struct StopRequested {};

// The walk workers: `leggen-cli worker`, a little below normal priority, so the window gets a
// core the moment it needs one (it needs little: bench/workbench measures it) and never waits
// behind the walks for its next frame. Among themselves the workers share the cores as before.
std::vector<std::string> workerCommand(const QString& program) {
  return {program.toStdString(), "worker", "--nice", "5"};
}

RunStatus statusOf(const EvolutionRun& run) {
  RunStatus s;
  s.dir = QString::fromStdString(run.dir());
  s.nextGeneration = run.generation();
  s.evaluationsUsed = static_cast<std::int64_t>(run.evaluationsUsed());
  s.evaluationBudget = run.evaluationBudget();
  s.generationSize = run.generationSize();
  s.finished = run.finished();
  return s;
}

}  // namespace

// Turns one run's progress into the worker's signals (for a single run and for each run of a
// batch): every walk as it finishes, every generation's recorded rows and statistics; pauses
// between walks and throws StopRequested when a stop is asked for.
struct EvolutionWorker::RunReporter {
  EvolutionWorker* worker;
  QString dir;
  std::int64_t usedBefore = 0;  // evaluations the run had made before this session
  std::int64_t walked = 0;      // walks of earlier generations of this session

  RunReporter(EvolutionWorker* w, const QString& runDir, std::int64_t evaluationsBefore)
      : worker(w), dir(runDir), usedBefore(evaluationsBefore) {}

  RunProgress progress() {
    RunProgress p;
    p.onWalk = [this](const WalkDone& w) {
      emit worker->walkDone(w.generation, static_cast<int>(w.done), static_cast<int>(w.total),
                            usedBefore + walked + static_cast<std::int64_t>(w.done),
                            walkRecordOf(w.generation, static_cast<int>(w.index), w.walk));
      // Pause after the walks in progress (the pool starts no new one while we wait here);
      // stop at once: the generation is not recorded, the folder stays at its checkpoint.
      if (!worker->waitWhilePaused()) throw StopRequested{};
    };
    p.onGeneration = [this](const GenerationDone& g) {
      walked = static_cast<std::int64_t>(g.stats.evaluations) - usedBefore;
      QVector<WalkRecord> rows;
      for (const WalkRow& row : g.walks) rows.push_back(walkRecordOf(row));
      emit worker->walksRecorded(rows);
      emit worker->generationFinished(
          g.stats, walkRecordOf(g.champion.generation, static_cast<int>(g.champion.index), g.champion.walk));
      worker->generationRecorded(g.stats.generation);
    };
    p.onReferenceCheckStart = [this](const std::vector<double>&) { emit worker->referenceCheckStarted(); };
    p.onReferenceCheck = [this](const ReferenceCheck& check) {
      const ReferenceWalk& r = check.reference();
      emit worker->championChecked(r.timeStep, walkRecordOf(-1, -1, r.result));
    };
    return p;
  }
};

// The walk workers of one run, which a stop reaches at once (through interrupt(), from the GUI
// thread) rather than when the next walk finishes: a 60 s hexapod walk takes about a second.
class EvolutionWorker::StoppablePool final : public Evaluator {
 public:
  StoppablePool(EvolutionWorker* worker, const WalkSetup& setup, const QString& program, int workers)
      : m_worker(worker), m_pool(setup, workerCommand(program), std::max(1, workers)) {
    m_pool.setInterruptHandler([worker] {
      if (worker->m_stopRequested) throw StopRequested{};
    });
    std::lock_guard lock(worker->m_poolMutex);
    worker->m_interruptWalks = [this] { m_pool.interrupt(); };
  }
  ~StoppablePool() override {
    std::lock_guard lock(m_worker->m_poolMutex);
    m_worker->m_interruptWalks = nullptr;
  }
  std::vector<WalkResult> evaluate(const std::vector<std::vector<double>>& genomes,
                                   const WalkProgress& progress) override {
    return m_pool.evaluate(genomes, progress);
  }
  int parallelism() const override { return m_pool.parallelism(); }

 private:
  EvolutionWorker* m_worker;
  ProcessPoolEvaluator m_pool;
};

// The walk workers of a batch's queue, which a stop reaches at once in the same way.
class EvolutionWorker::StoppableWalkPool {
 public:
  StoppableWalkPool(EvolutionWorker* worker, const QString& program, int workers)
      : m_worker(worker), m_pool(workerCommand(program), std::max(1, workers)) {
    m_pool.setInterruptHandler([worker] {
      if (worker->m_stopRequested) throw StopRequested{};
    });
    std::lock_guard lock(worker->m_poolMutex);
    worker->m_interruptWalks = [this] { m_pool.interrupt(); };
  }
  ~StoppableWalkPool() {
    std::lock_guard lock(m_worker->m_poolMutex);
    m_worker->m_interruptWalks = nullptr;
  }
  WalkPool& pool() { return m_pool; }

 private:
  EvolutionWorker* m_worker;
  ProcessWalkPool m_pool;
};

// Which run of a queued batch the window is shown: the earliest in flight. It is reported as a
// single run is (its generations so far read from its folder when it gets the focus, then each
// walk and generation as they come); the others only say when they record a generation.
class EvolutionWorker::BatchFocus {
 public:
  BatchFocus(EvolutionWorker* worker, const std::vector<BatchRun>& plan) : m_worker(worker), m_plan(plan) {}

  void runStarted(std::size_t i, bool alreadyFinished) {
    const BatchRun& run = m_plan[i];
    if (!run.error.empty() || alreadyFinished) {
      emit m_worker->batchRunStarted(static_cast<int>(i), static_cast<int>(m_plan.size()),
                                     QString::fromStdString(run.label), static_cast<qint64>(run.seed),
                                     QString::fromStdString(run.dir), alreadyFinished);
      return;
    }
    m_inFlight.insert(i);
    if (!m_focus) focusOn(i);
  }
  void walk(std::size_t i, const WalkDone& w) {
    if (m_focus == i)
      m_progress.onWalk(w);
    else if (!m_worker->waitWhilePaused())
      throw StopRequested{};
  }
  void generation(std::size_t i, const GenerationDone& g) {
    if (m_focus == i)
      m_progress.onGeneration(g);
    else
      emit m_worker->batchRunProgressed(QString::fromStdString(m_plan[i].dir));
  }
  void referenceCheckStarted(std::size_t i, const std::vector<double>& steps) {
    if (m_focus == i) m_progress.onReferenceCheckStart(steps);
  }
  void runEnded(std::size_t i, const std::string& error) {
    m_inFlight.erase(i);
    const QString dir = QString::fromStdString(m_plan[i].dir);
    if (m_focus == i && error.empty()) {
      // Its champion walked at the reference steps (the check went through the queue).
      const std::string champion = m_plan[i].dir + "/" + run_files::kChampion;
      if (fs::exists(champion))
        if (const auto check = readChampionFile(champion).reference)
          emit m_worker->championChecked(check->reference().timeStep,
                                         walkRecordOf(-1, -1, check->reference().result));
    }
    emit m_worker->batchRunEnded(static_cast<int>(i), dir, QString::fromStdString(error));
    if (m_focus != i) return;
    m_focus.reset();
    m_reporter.reset();
    if (!m_inFlight.empty()) focusOn(*m_inFlight.begin());
  }

 private:
  void focusOn(std::size_t i) {
    const BatchRun& run = m_plan[i];
    const QString dir = QString::fromStdString(run.dir);
    m_focus = i;
    emit m_worker->batchRunStarted(static_cast<int>(i), static_cast<int>(m_plan.size()),
                                   QString::fromStdString(run.label), static_cast<qint64>(run.seed), dir,
                                   false);
    // What the run has recorded so far, read in the thread that writes it (so nothing is missed or
    // sent twice), then sent as its generations would have been.
    const bool begun = fs::exists(fs::path(run.dir) / run_files::kGenerations);
    const std::vector<WalkRow> walks = begun ? readWalkLog(run.dir) : std::vector<WalkRow>{};
    const std::vector<GenerationRow> generations =
        begun ? readGenerationLog(run.dir) : std::vector<GenerationRow>{};
    RunStatus s;
    s.dir = dir;
    s.nextGeneration = static_cast<int>(generations.size());
    s.evaluationsUsed = static_cast<std::int64_t>(walks.size());
    s.evaluationBudget = evaluationBudget(run.config.setup.params.optimizer);
    s.generationSize = generationSize(run.config.setup);
    emit m_worker->started(s);
    std::size_t next = 0;
    std::vector<WalkRow> upTo;
    for (const GenerationRow& g : generations) {
      QVector<WalkRecord> rows;
      for (; next < walks.size() && walks[next].generation <= g.stats.generation; ++next) {
        rows.push_back(walkRecordOf(walks[next]));
        upTo.push_back(walks[next]);
      }
      emit m_worker->walksRecorded(rows);
      const std::optional<WalkRow> champion = championOf(upTo);
      emit m_worker->generationFinished(g.stats, champion ? walkRecordOf(*champion) : WalkRecord{});
    }
    m_reporter = std::make_unique<RunReporter>(m_worker, dir, s.evaluationsUsed);
    m_progress = m_reporter->progress();
  }

  EvolutionWorker* m_worker;
  const std::vector<BatchRun>& m_plan;
  std::set<std::size_t> m_inFlight;
  std::optional<std::size_t> m_focus;
  std::unique_ptr<RunReporter> m_reporter;
  RunProgress m_progress;
};

void EvolutionWorker::requestStop() {
  m_stopRequested = true;
  {
    std::lock_guard lock(m_poolMutex);
    if (m_interruptWalks) m_interruptWalks();
  }
  std::lock_guard lock(m_mutex);
  m_wake.notify_all();
}

void EvolutionWorker::setPaused(bool paused) {
  std::lock_guard lock(m_mutex);
  m_paused = paused;
  m_wake.notify_all();
}

void EvolutionWorker::setPauseAfterGeneration(int generation) {
  std::lock_guard lock(m_mutex);
  m_pauseAfter = generation;
}

void EvolutionWorker::generationRecorded(int generation) {
  std::lock_guard lock(m_mutex);
  if (m_pauseAfter < 0 || generation < m_pauseAfter) return;
  m_paused = true;
  m_pauseAfter = -1;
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
    emit started(statusOf(*run));
    if (run->finished()) {
      run->checkChampion();  // a run stopped during its check gets it now
      emit ended(statusOf(*run));
      return;
    }
    auto evaluator =
        std::make_unique<StoppablePool>(this, run->config().setup, request.workerProgram, request.workers);
    RunReporter reporter(this, request.dir, static_cast<std::int64_t>(run->evaluationsUsed()));
    const RunProgress progress = reporter.progress();
    try {
      while (!run->finished() && waitWhilePaused()) run->step(*evaluator, progress);
      evaluator.reset();
      if (run->finished()) run->checkChampion(progress);
    } catch (const StopRequested&) {
      // The interrupted generation was not recorded: end the walks still running, and reopen
      // the folder (at its last checkpoint) for the true status.
      evaluator.reset();
      run.reset();  // lets go of the folder before holding it again
      run = EvolutionRun::open(request.dir.toStdString());
    }
    emit ended(statusOf(*run));
  } catch (const std::exception& e) {
    emit failed(QString::fromUtf8(e.what()));
  }
}

void EvolutionWorker::runBatch(const BatchRequest& request) {
  BatchStatus status;
  status.dir = request.dir;
  try {
    ExperimentSet set = loadExperimentSet(request.setFile.toStdString());
    adjustExperimentSet(set, request.seeds, request.overrides);
    const std::string dir = request.dir.toStdString();
    const std::vector<BatchRun> plan = planBatch(set, dir, {});
    status.runs = static_cast<int>(plan.size());
    BatchFocus focus(this, plan);
    BatchQueueProgress progress;
    progress.onRunStart = [&](std::size_t i, const BatchRun&, bool finished) {
      focus.runStarted(i, finished);
    };
    progress.onWalk = [&](std::size_t i, const WalkDone& w) { focus.walk(i, w); };
    progress.onGeneration = [&](std::size_t i, const GenerationDone& g) { focus.generation(i, g); };
    progress.onReferenceCheckStart = [&](std::size_t i, const std::vector<double>& steps) {
      focus.referenceCheckStarted(i, steps);
    };
    progress.onRunEnd = [&](std::size_t i, const BatchRun&, const std::string& error) {
      focus.runEnded(i, error);
    };
    try {
      StoppableWalkPool pool(this, request.workerProgram, request.workers);
      status.failed = runBatchQueued(set, plan, dir, pool.pool(), progress);
    } catch (const StopRequested&) {
      status.stopped = true;
    }
    emit batchEnded(status);
  } catch (const std::exception& e) {
    emit failed(QString::fromUtf8(e.what()));
  }
}

}  // namespace leggen::ui

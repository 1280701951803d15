#include "workbench/evolution_worker.h"

#include <filesystem>

#include "leggen/common/error.h"
#include "leggen/run/batch.h"
#include "leggen/run/experiment_set.h"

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
    worker->m_pool = &m_pool;
  }
  ~StoppablePool() override {
    std::lock_guard lock(m_worker->m_poolMutex);
    m_worker->m_pool = nullptr;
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

void EvolutionWorker::requestStop() {
  m_stopRequested = true;
  {
    std::lock_guard lock(m_poolMutex);
    if (m_pool) m_pool->interrupt();
  }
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
    std::unique_ptr<RunReporter> reporter;
    BatchProgress progress;
    progress.onRunStart = [&](std::size_t i, const BatchRun& run, bool finished) {
      const QString runDir = QString::fromStdString(run.dir);
      emit batchRunStarted(static_cast<int>(i), status.runs, QString::fromStdString(run.label),
                           static_cast<qint64>(run.seed), runDir, finished);
      if (!run.error.empty() || finished) return;
      // individuals.csv has one row per walk: its rows are the run's evaluations so far.
      const auto before = static_cast<std::int64_t>(
          fs::exists(fs::path(run.dir) / run_files::kIndividuals) ? readWalkLog(run.dir).size() : 0);
      RunStatus s;
      s.dir = runDir;
      s.evaluationsUsed = before;
      s.evaluationBudget = evaluationBudget(run.config.setup.params.optimizer);
      s.generationSize = generationSize(run.config.setup);
      emit started(s);
      reporter = std::make_unique<RunReporter>(this, runDir, before);
      progress.run = reporter->progress();
    };
    progress.run = RunProgress{};
    progress.onRunEnd = [&](std::size_t i, const BatchRun& run, const std::string& error) {
      emit batchRunEnded(static_cast<int>(i), QString::fromStdString(run.dir), QString::fromStdString(error));
    };
    // onRunStart replaces progress.run before each run starts; runBatch reads it afterwards.
    try {
      status.failed = leggen::runBatch(
          set, plan, dir,
          [&](const WalkSetup& setup) {
            return std::unique_ptr<Evaluator>(
                new StoppablePool(this, setup, request.workerProgram, request.workers));
          },
          progress);
    } catch (const StopRequested&) {
      status.stopped = true;
    }
    emit batchEnded(status);
  } catch (const std::exception& e) {
    emit failed(QString::fromUtf8(e.what()));
  }
}

}  // namespace leggen::ui

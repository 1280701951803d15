#include "leggen/run/batch_queue.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include "leggen/run/reference_check.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;

// A ticket names a walk of the queue: the run's index in the plan and the walk's place in what
// the run has out (its pending walks, or the steps of its reference check).
std::uint64_t ticketOf(std::size_t run, std::size_t k) { return (std::uint64_t(run) << 32) | k; }
std::size_t runOf(std::uint64_t ticket) { return static_cast<std::size_t>(ticket >> 32); }
std::size_t walkOf(std::uint64_t ticket) { return static_cast<std::size_t>(ticket & 0xffffffffu); }

// What the scheduler keeps of a run in flight: the run itself (its optimizer, champion and
// configuration; its files are opened only to append and closed again) and the walks it has out.
struct RunInFlight {
  std::unique_ptr<EvolutionRun> run;
  std::size_t setup = 0;               // its setup's id in the pool
  std::vector<std::size_t> indices;    // population index of each walk out (a generation)
  std::vector<double> referenceSteps;  // or the steps of its reference check
  std::vector<WalkResult> results;     // as they come in
  std::size_t outstanding = 0;         // walks out, not yet in
};

class BatchScheduler {
 public:
  BatchScheduler(const std::vector<BatchRun>& plan, WalkPool& pool, const BatchQueueProgress& progress)
      : m_plan(plan), m_pool(pool), m_progress(progress) {}

  int run() {
    for (;;) {
      admitRuns();
      if (m_inFlight.empty()) break;
      walkReturned(m_pool.next());
    }
    return m_failed;
  }

 private:
  // Starts runs (in the plan's order) while the walkers would otherwise run short of walks.
  void admitRuns() {
    while (m_next < m_plan.size() &&
           (m_inFlight.empty() || m_pool.waiting() < static_cast<std::size_t>(m_pool.parallelism()))) {
      const std::size_t i = m_next++;
      const BatchRun& planned = m_plan[i];
      if (!planned.error.empty()) {
        if (m_progress.onRunStart) m_progress.onRunStart(i, planned, false);
        end(i, planned.error);
        continue;
      }
      try {
        // A folder with a run in it is continued (or skipped when finished); otherwise started.
        const bool exists = fs::exists(fs::path(planned.dir) / run_files::kConfig);
        RunInFlight flight;
        flight.run =
            exists ? EvolutionRun::open(planned.dir) : EvolutionRun::create(planned.dir, planned.config);
        flight.setup = m_pool.addSetup(flight.run->config().setup);
        const bool finished = flight.run->finished();
        if (m_progress.onRunStart) m_progress.onRunStart(i, planned, finished);
        RunInFlight& r = m_inFlight.emplace(i, std::move(flight)).first->second;
        if (finished)
          checkOrEnd(i, r);
        else
          submitGeneration(i, r);
      } catch (const std::exception& e) {
        m_inFlight.erase(i);
        end(i, e.what());
      }
    }
  }

  void walkReturned(FinishedWalk walk) {
    const std::size_t i = runOf(walk.ticket), k = walkOf(walk.ticket);
    RunInFlight& r = m_inFlight.at(i);
    WalkResult& result = r.results.at(k);
    result = std::move(walk.result);
    --r.outstanding;
    if (r.referenceSteps.empty() && (m_progress.onWalk || m_progress.onWalkCost)) {
      WalkResult scored = result;
      const double failure = r.run->config().setup.params.walk.failureFitness;
      if (!std::isfinite(scored.fitness)) scored.fitness = failure;
      const std::size_t total = r.indices.size();
      const WalkDone done{r.run->generation(), r.indices[k], scored, total - r.outstanding, total};
      if (m_progress.onWalk) m_progress.onWalk(i, done);
      if (m_progress.onWalkCost) m_progress.onWalkCost(i, done, walk.cpuSeconds);
    }
    if (r.outstanding > 0) return;
    try {
      if (!r.referenceSteps.empty()) {
        std::vector<ReferenceWalk> walks;
        for (std::size_t s = 0; s < r.referenceSteps.size(); ++s)
          walks.push_back({r.referenceSteps[s], std::move(r.results[s])});
        r.run->recordReferenceCheck(std::move(walks));
        finish(i);
        return;
      }
      RunProgress progress;
      if (m_progress.onGeneration)
        progress.onGeneration = [&](const GenerationDone& g) { m_progress.onGeneration(i, g); };
      r.run->recordGeneration(r.results, progress);
      if (r.run->finished())
        checkOrEnd(i, r);
      else
        submitGeneration(i, r);
    } catch (const std::exception& e) {
      m_inFlight.erase(i);
      end(i, e.what());
    }
  }

  // Puts the run's pending walks of its current generation into the queue. A generation with
  // nothing to walk is recorded at once.
  void submitGeneration(std::size_t i, RunInFlight& r) {
    for (;;) {
      auto pending = r.run->pendingWalks();
      r.referenceSteps.clear();
      r.indices.clear();
      r.results.assign(pending.size(), WalkResult{});
      r.outstanding = pending.size();
      if (!pending.empty()) {
        const std::string prefix =
            runName(i) + " generation " + std::to_string(r.run->generation()) + " genome ";
        for (std::size_t k = 0; k < pending.size(); ++k) {
          r.indices.push_back(pending[k].first);
          m_pool.submit({ticketOf(i, k), r.setup, std::move(pending[k].second),
                         prefix + std::to_string(pending[k].first)});
        }
        return;
      }
      r.run->recordGeneration({});
      if (r.run->finished()) return checkOrEnd(i, r);
    }
  }

  // A finished run walks its champion at the reference steps through the queue (each step's
  // parameters are a setup of their own), or ends if it has no check to make.
  void checkOrEnd(std::size_t i, RunInFlight& r) {
    r.referenceSteps = r.run->referenceStepsToWalk();
    if (r.referenceSteps.empty()) return finish(i);
    if (m_progress.onReferenceCheckStart) m_progress.onReferenceCheckStart(i, r.referenceSteps);
    const WalkSetup& setup = r.run->config().setup;
    r.results.assign(r.referenceSteps.size(), WalkResult{});
    r.outstanding = r.referenceSteps.size();
    // The finest steps cost the most: queue them first.
    for (std::size_t s = r.referenceSteps.size(); s-- > 0;) {
      WalkSetup atStep = setup;
      atStep.params = referenceParams(setup.params, r.referenceSteps[s]);
      m_pool.submit({ticketOf(i, s), m_pool.addSetup(atStep), r.run->champion()->genes,
                     runName(i) + " reference check at " + std::to_string(r.referenceSteps[s]) + " s"});
    }
  }

  void finish(std::size_t i) {
    m_inFlight.erase(i);  // lets go of the folder
    end(i, "");
  }

  void end(std::size_t i, const std::string& error) {
    if (!error.empty()) ++m_failed;
    if (m_progress.onRunEnd) m_progress.onRunEnd(i, m_plan[i], error);
  }

  std::string runName(std::size_t i) const {
    return m_plan[i].label + "/seed-" + std::to_string(m_plan[i].seed);
  }

  const std::vector<BatchRun>& m_plan;
  WalkPool& m_pool;
  const BatchQueueProgress& m_progress;
  std::map<std::size_t, RunInFlight> m_inFlight;  // by index in the plan
  std::size_t m_next = 0;                         // the next run of the plan to start
  int m_failed = 0;
};

}  // namespace

int runBatchQueued(const ExperimentSet& set, const std::vector<BatchRun>& plan, const std::string& dir,
                   WalkPool& pool, const BatchQueueProgress& progress) {
  const auto batchLock = holdBatchFolder(set, dir);
  return BatchScheduler(plan, pool, progress).run();
}

}  // namespace leggen

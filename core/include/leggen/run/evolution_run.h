// An evolution run on disk (docs/run-folder.md): a folder that holds everything needed to continue or
// reproduce it.
//
//   config.json       robot, parameters (with the optimizer settings), method, pattern, seed,
//                     program version: the run's inputs
//   generations.csv   one row per generation: best (so far), mean, min, max, std of F; D, G, B of
//                     the best; evaluations so far; elapsed seconds
//   individuals.csv   one row per walk: generation, index, F, D, G, B, fell, outcome, every gene
//   champion.json     the best genome with its figures and everything needed to replay it; once
//                     the run has finished, also its walks at the reference steps
//   checkpoint.json   the optimizer's full state (RNG included), the champion, and the sizes of
//                     the CSV files; written atomically after every generation
//
// A run killed at any moment (even mid-write) resumes from its last checkpoint: the CSV files
// are cut back to the sizes the checkpoint recorded, and the run goes on to exactly the result it
// would have had without the interruption (only the elapsed-seconds column differs).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "leggen/ga/optimizer.h"
#include "leggen/run/evaluator.h"
#include "leggen/run/folder_lock.h"
#include "leggen/run/reference_check.h"
#include "leggen/run/run_folder.h"

namespace leggen {

/// One finished walk of a generation, as it will be recorded in individuals.csv (fitness already
/// the failure fitness if the walk's was not finite).
struct WalkDone {
  int generation;
  std::size_t index;  ///< in the generation's population
  const WalkResult& walk;
  std::size_t done, total;  ///< walks of this generation finished so far, and to walk
};

/// A generation that has been recorded: its statistics, the champion so far, and its rows of
/// individuals.csv (in index order).
struct GenerationDone {
  const GenerationStats& stats;
  const Champion& champion;
  const std::vector<WalkRow>& walks;
};

/// Reports progress: after each walk (in the order walks finish) and after each generation.
struct RunProgress {
  std::function<void(const WalkDone& walk)> onWalk;
  std::function<void(const GenerationDone& generation)> onGeneration;
  /// Before and after the finished run's champion is walked at the reference steps (s).
  std::function<void(const std::vector<double>& timeSteps)> onReferenceCheckStart;
  std::function<void(const ReferenceCheck& check)> onReferenceCheck;
};

class EvolutionRun {
 public:
  /// Starts a new run in `dir` (created if needed; must not already hold a run). The run holds
  /// the folder (FolderLock) until it is destroyed.
  /// @throws InputError on a bad configuration, an occupied folder, or one another process holds.
  static std::unique_ptr<EvolutionRun> create(const std::string& dir, const RunConfig& config);
  /// Opens the run in `dir` to continue it (cuts the CSV files back to the last checkpoint),
  /// holding the folder until it is destroyed.
  /// @throws InputError if the folder holds no run, its files are damaged, or another process
  /// holds it.
  static std::unique_ptr<EvolutionRun> open(const std::string& dir);

  ~EvolutionRun();

  const RunConfig& config() const { return m_config; }
  const std::string& dir() const { return m_dir; }
  const GenomeLayout& layout() const { return m_layout; }
  const RobotModel& model() const { return *m_model; }
  /// Whether the optimizer has reached its limit (no generation left to walk).
  bool finished() const { return m_finished; }
  /// Generation that the next call to step() walks.
  int generation() const;
  const std::optional<Champion>& champion() const { return m_champion; }
  /// The final champion's reference check, once checkChampion() has made it (in this session or
  /// an earlier one).
  const std::optional<ReferenceCheck>& reference() const { return m_reference; }
  std::int64_t evaluationBudget() const;
  int generationSize() const { return populationSize(m_config.setup.params.optimizer, m_layout.size()); }
  std::size_t evaluationsUsed() const;

  /// Walks the current generation, records it, writes the checkpoint and breeds the next one.
  /// Returns the generation's statistics. Precondition: !finished(). The same as walking
  /// pendingWalks() anywhere and handing the results to recordGeneration().
  GenerationStats step(Evaluator& evaluator, const RunProgress& progress = {});

  /// The genomes of the current generation that need a walk, in index order (their index in the
  /// population, and their genes). Precondition: !finished().
  std::vector<std::pair<std::size_t, std::vector<double>>> pendingWalks() const;
  /// Records the current generation from the results of its pendingWalks() (result k belongs
  /// to walk k; non-finite fitness becomes the failure fitness), writes the checkpoint and
  /// breeds the next generation. Calls progress.onGeneration only (onWalk is the walker's).
  /// Precondition: !finished(), results.size() == pendingWalks().size().
  GenerationStats recordGeneration(const std::vector<WalkResult>& results, const RunProgress& progress = {});

  /// Steps until finished, or until `stop` becomes true (checked between generations); once
  /// finished, checks the champion (checkChampion).
  void run(Evaluator& evaluator, const RunProgress& progress = {}, const std::atomic<bool>* stop = nullptr);

  /// Walks the finished run's champion at the reference steps of its parameters (verify) and
  /// records the check in champion.json. Does nothing when the parameters ask for no check or
  /// the champion file already holds one. Returns whether it walked. Precondition: finished().
  bool checkChampion(const RunProgress& progress = {});
  /// The time steps checkChampion() would walk the champion at; empty when it would not walk.
  /// Precondition: finished().
  std::vector<double> referenceStepsToWalk() const;
  /// Records a reference check walked elsewhere: `walks` at referenceStepsToWalk(), in that
  /// order (what checkChampion() does after walking them). Precondition: finished().
  void recordReferenceCheck(std::vector<ReferenceWalk> walks, const RunProgress& progress = {});

 private:
  EvolutionRun() = default;
  void initialise();
  void writeCheckpoint();
  void writeChampion() const;
  void appendRows(const std::string& file, const std::string& rows);

  std::string m_dir;
  std::unique_ptr<FolderLock> m_lock;  // this process writes the folder
  RunConfig m_config;
  std::unique_ptr<RobotModel> m_model;
  GenomeLayout m_layout;
  std::unique_ptr<Optimizer> m_optimizer;
  std::optional<Champion> m_champion;
  std::optional<ReferenceCheck> m_reference;  // of the final champion, once finished
  bool m_finished = false;
  double m_elapsedBefore = 0.0;  // s spent in earlier sessions of this run
  double m_sessionStart = 0.0;   // steady clock at open/create, s
  std::string m_configSha256;    // of config.json, vouched for by every checkpoint
};

/// Individuals per generation of a run of `setup`: the GA's population, or CMA-ES's lambda for
/// the setup's genome (populationSize). @throws InputError on a bad robot or gait combination.
int generationSize(const WalkSetup& setup);

}  // namespace leggen

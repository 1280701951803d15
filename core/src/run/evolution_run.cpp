#include "leggen/run/evolution_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "common/sha256.h"
#include "io/json_archive.h"
#include "leggen/common/assert.h"
#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"
#include "leggen/robot/robot_design.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/tradeoff.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::vector<GeneBounds> boundsOf(const GenomeLayout& layout) {
  std::vector<GeneBounds> bounds;
  for (const GeneInfo& g : layout) bounds.push_back({g.lo, g.hi});
  return bounds;
}

std::string path(const std::string& dir, const char* file) { return (fs::path(dir) / file).string(); }

}  // namespace

EvolutionRun::~EvolutionRun() = default;

void EvolutionRun::initialise() {
  m_model = std::make_unique<RobotModel>(buildRobotModel(m_config.setup.robot, m_config.setup.robotSource));
  checkParams(m_config.setup.params, m_config.setup.robotSource);
  m_layout = genomeLayout(m_config.setup.method, m_config.setup.pattern, *m_model, m_config.setup.params);
  m_optimizer = makeOptimizer(m_config.setup.params.optimizer, boundsOf(m_layout), m_config.seed);
  m_sessionStart = nowSeconds();
}

std::unique_ptr<EvolutionRun> EvolutionRun::create(const std::string& dir, const RunConfig& config) {
  std::unique_ptr<EvolutionRun> run(new EvolutionRun());
  run->m_dir = dir;
  run->m_config = config;
  run->initialise();  // validates everything before touching the disk
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw InputError(dir + ": cannot create the run folder: " + error.message());
  run->m_lock = std::make_unique<FolderLock>(dir);  // then no other process can start one here
  if (fs::exists(path(dir, run_files::kConfig)))
    throw InputError(dir + ": already holds a run (continue it with `leggen-cli resume " + dir +
                     "`, or choose another --out)");
  // The CSV headers first, then the configuration: a folder with a config.json is a run. If
  // any of it cannot be written (a full disk), what was written goes again: no half a run.
  try {
    writeFileAtomically(path(dir, run_files::kIndividuals), walkLogHeader(run->m_layout));
    writeFileAtomically(path(dir, run_files::kGenerations), generationLogHeader());
    const std::string configText = runConfigJsonText(config);
    run->m_configSha256 = sha256Hex(configText);
    run->writeCheckpoint();
    writeFileAtomically(path(dir, run_files::kConfig), configText);
  } catch (...) {
    for (const char* file : {run_files::kIndividuals, run_files::kGenerations, run_files::kCheckpoint})
      fs::remove(path(dir, file), error);
    throw;
  }
  return run;
}

std::unique_ptr<EvolutionRun> EvolutionRun::open(const std::string& dir) {
  std::unique_ptr<EvolutionRun> run(new EvolutionRun());
  run->m_dir = dir;
  if (fs::exists(path(dir, run_files::kConfig))) run->m_lock = std::make_unique<FolderLock>(dir);
  run->m_config = readRunConfig(dir);
  run->initialise();

  const Checkpoint checkpoint = readCheckpoint(dir);
  try {
    run->m_optimizer->loadState(checkpoint.optimizer);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path(dir, run_files::kCheckpoint) + ": damaged checkpoint: " + io::describeJsonError(e));
  }
  // The checkpoint vouches for the folder: its config, the logs' bytes up to the sizes it saw,
  // and a generation that agrees with the log's rows. Anything else was changed after it.
  const auto damaged = [&](const std::string& what) {
    return InputError(dir + ": the run folder is damaged: " + what);
  };
  const std::string configFile = path(dir, run_files::kConfig);
  run->m_configSha256 = sha256OfFile(configFile, fs::file_size(configFile));
  if (!checkpoint.configSha256.empty() && checkpoint.configSha256 != run->m_configSha256)
    throw damaged(std::string(run_files::kConfig) + " is not the one its checkpoint vouches for (edited?)");
  const std::pair<const char*, std::pair<std::uintmax_t, std::string>> logs[] = {
      {run_files::kGenerations, {checkpoint.generationLogBytes, checkpoint.generationLogSha256}},
      {run_files::kIndividuals, {checkpoint.walkLogBytes, checkpoint.walkLogSha256}}};
  for (const auto& [file, recorded] : logs) {
    const std::string csv = path(dir, file);
    std::error_code error;
    const std::uintmax_t actual = fs::file_size(csv, error);
    if (error || actual < recorded.first)
      throw InputError(csv + ": shorter than its checkpoint recorded (" + std::to_string(recorded.first) +
                       " bytes): the run folder is damaged");
    if (!recorded.second.empty() && sha256OfFile(csv, recorded.first) != recorded.second)
      throw damaged(std::string(file) + ": its first " + std::to_string(recorded.first) +
                    " bytes are not the ones its checkpoint vouches for (edited?)");
  }
  // Cut the CSV files back to what the checkpoint saw: rows appended after it (by a run that
  // was killed before its next checkpoint) will be written again, identically.
  for (const auto& [file, recorded] : logs)
    if (fs::file_size(path(dir, file)) > recorded.first) fs::resize_file(path(dir, file), recorded.first);
  const std::vector<GenerationRow> log = readGenerationLog(dir);
  const int lastRow = log.empty() ? -1 : log.back().stats.generation;
  const int expected = checkpoint.finished ? checkpoint.generation : checkpoint.generation - 1;
  if (lastRow != expected || run->m_optimizer->generation() != checkpoint.generation)
    throw damaged("its checkpoint is at generation " + std::to_string(checkpoint.generation) +
                  (checkpoint.finished ? " (finished)" : "") + ", its optimizer at " +
                  std::to_string(run->m_optimizer->generation()) + ", and generations.csv ends at " +
                  (log.empty() ? std::string("no generation") : "generation " + std::to_string(lastRow)));
  if (checkpoint.champion.has_value() != (lastRow >= 0))
    throw damaged("its checkpoint's champion does not agree with its generations");

  run->m_champion = checkpoint.champion;
  run->m_finished = checkpoint.finished;
  run->m_elapsedBefore = checkpoint.elapsedSeconds;
  const std::string championFile = path(dir, run_files::kChampion);
  const bool robotMissing =
      hasDesign(run->m_config.setup.robot) && !fs::exists(path(dir, run_files::kChampionRobot));
  if (run->m_finished && fs::exists(championFile))
    run->m_reference = readChampionFile(championFile).reference;
  if (run->m_champion && (!fs::exists(championFile) || robotMissing))
    run->writeChampion();  // derived from the checkpoint and the config: nothing is lost
  return run;
}

int generationSize(const WalkSetup& setup) {
  const RobotModel model = buildRobotModel(setup.robot, setup.robotSource);
  return populationSize(setup.params.optimizer,
                        genomeLayout(setup.method, setup.pattern, model, setup.params).size());
}

int EvolutionRun::generation() const { return m_optimizer->generation(); }

std::int64_t EvolutionRun::evaluationBudget() const {
  return leggen::evaluationBudget(m_config.setup.params.optimizer);
}

std::size_t EvolutionRun::evaluationsUsed() const { return m_optimizer->evaluationsUsed(); }

void EvolutionRun::appendRows(const std::string& file, const std::string& rows) {
  appendFileDurably(path(m_dir, file.c_str()), rows);
}

std::vector<std::pair<std::size_t, std::vector<double>>> EvolutionRun::pendingWalks() const {
  LEG_DEMAND(!m_finished, "pendingWalks() on a finished run");
  std::vector<std::pair<std::size_t, std::vector<double>>> walks;
  for (std::size_t i : m_optimizer->pendingEvaluations())
    walks.emplace_back(i, m_optimizer->population()[i].genes);
  return walks;
}

GenerationStats EvolutionRun::step(Evaluator& evaluator, const RunProgress& progress) {
  LEG_DEMAND(!m_finished, "step() on a finished run");
  const int generation = m_optimizer->generation();
  const double failure = m_config.setup.params.walk.failureFitness;

  // Walk every genome of the generation that needs a score.
  const auto pending = pendingWalks();
  std::vector<std::vector<double>> genomes;
  for (const auto& walk : pending) genomes.push_back(walk.second);
  WalkProgress onWalk;
  if (progress.onWalk)
    onWalk = [&](std::size_t k, const WalkResult& r, std::size_t done, std::size_t total) {
      WalkResult scored = r;
      if (!std::isfinite(scored.fitness)) scored.fitness = failure;
      progress.onWalk(WalkDone{generation, pending[k].first, scored, done, total});
    };
  return recordGeneration(evaluator.evaluate(genomes, onWalk), progress);
}

GenerationStats EvolutionRun::recordGeneration(const std::vector<WalkResult>& results,
                                               const RunProgress& progress) {
  LEG_DEMAND(!m_finished, "recordGeneration() on a finished run");
  const int generation = m_optimizer->generation();
  const double failure = m_config.setup.params.walk.failureFitness;
  const std::vector<std::size_t> pending = m_optimizer->pendingEvaluations();
  LEG_DEMAND(results.size() == pending.size(), "recordGeneration() with a result per pending walk");

  // Score them in index order, record every walk, and keep the champion (first best found).
  const TradeoffRule rule = tradeoffRule(m_config.setup);
  std::vector<WalkRow> rows;
  std::string individuals;
  bool newChampion = false;
  for (std::size_t k = 0; k < pending.size(); ++k) {
    const std::vector<double>& genes = m_optimizer->population()[pending[k]].genes;
    WalkRow row{generation, pending[k], results[k], genes};
    if (!std::isfinite(row.walk.fitness)) row.walk.fitness = failure;
    m_optimizer->setScore(pending[k], tradeoffScore(row.walk, rule, m_optimizer->objectiveCount()));
    individuals += formatWalkRow(row);
    if (!m_champion || row.walk.fitness > m_champion->walk.fitness) {
      m_champion = Champion{generation, pending[k], row.genes, row.walk};
      newChampion = true;
    }
    rows.push_back(std::move(row));
  }
  const GenerationStats stats = m_optimizer->stats();
  const std::string generationRow =
      formatGenerationRow({stats, m_champion->walk, m_elapsedBefore + nowSeconds() - m_sessionStart});

  // Rows first, then the champion, then the checkpoint that makes them count.
  appendRows(run_files::kIndividuals, individuals);
  appendRows(run_files::kGenerations, generationRow);
  if (newChampion) writeChampion();
  if (m_optimizer->done())
    m_finished = true;
  else
    m_optimizer->advance();
  writeCheckpoint();
  if (progress.onGeneration) progress.onGeneration({stats, *m_champion, rows});
  return stats;
}

void EvolutionRun::run(Evaluator& evaluator, const RunProgress& progress, const std::atomic<bool>* stop) {
  while (!m_finished && !(stop && stop->load())) step(evaluator, progress);
  if (m_finished) checkChampion(progress);
}

std::vector<double> EvolutionRun::referenceStepsToWalk() const {
  LEG_DEMAND(m_finished, "referenceStepsToWalk() on a run that has not finished");
  const VerifyParams& verify = m_config.setup.params.verify;
  if (verify.timeStep <= 0.0 || !m_champion) return {};
  std::vector<double> steps = referenceTimeSteps(verify);
  if (m_reference && sameTimeSteps(*m_reference, steps)) return {};  // done before
  return steps;
}

bool EvolutionRun::checkChampion(const RunProgress& progress) {
  LEG_DEMAND(m_finished, "checkChampion() on a run that has not finished");
  const std::vector<double> steps = referenceStepsToWalk();
  if (steps.empty()) return false;
  if (progress.onReferenceCheckStart) progress.onReferenceCheckStart(steps);
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  m_reference = checkAtReference(m_config.setup, m_champion->genes, steps, threads);
  writeChampion();
  if (progress.onReferenceCheck) progress.onReferenceCheck(*m_reference);
  return true;
}

void EvolutionRun::recordReferenceCheck(std::vector<ReferenceWalk> walks, const RunProgress& progress) {
  LEG_DEMAND(m_finished && m_champion, "recordReferenceCheck() on a run without a final champion");
  m_reference = referenceCheckOf(std::move(walks));
  writeChampion();
  if (progress.onReferenceCheck) progress.onReferenceCheck(*m_reference);
}

void EvolutionRun::writeChampion() const {
  ChampionFile file;
  file.setup = m_config.setup;
  file.genes = m_champion->genes;
  file.figures = m_champion->walk;
  file.generation = m_champion->generation;
  file.index = m_champion->index;
  file.seed = m_config.seed;
  file.reference = m_reference;
  // The robot first: a champion.json on disk always has its robot beside it.
  if (hasDesign(m_config.setup.robot)) saveRobot(championRobot(file), path(m_dir, run_files::kChampionRobot));
  writeFileAtomically(path(m_dir, run_files::kChampion), championToJsonText(file, m_layout));
}

void EvolutionRun::writeCheckpoint() {
  Checkpoint c;
  c.generation = m_optimizer->generation();
  c.finished = m_finished;
  c.elapsedSeconds = m_elapsedBefore + nowSeconds() - m_sessionStart;
  c.generationLogBytes = fs::file_size(path(m_dir, run_files::kGenerations));
  c.walkLogBytes = fs::file_size(path(m_dir, run_files::kIndividuals));
  c.champion = m_champion;
  c.optimizer = m_optimizer->saveState();
  // The logs are hashed whole at every checkpoint: at about 180 MB/s here, a paper run's
  // growing walk log costs well under a second in all, against minutes of walks.
  c.configSha256 = m_configSha256;
  c.generationLogSha256 = sha256OfFile(path(m_dir, run_files::kGenerations), c.generationLogBytes);
  c.walkLogSha256 = sha256OfFile(path(m_dir, run_files::kIndividuals), c.walkLogBytes);
  writeFileAtomically(path(m_dir, run_files::kCheckpoint), checkpointJsonText(c));
}

}  // namespace leggen

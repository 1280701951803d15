#include "leggen/evolution_run.h"

#include <charconv>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>

#include "io/json_archive.h"
#include "leggen/atomic_file.h"
#include "leggen/champion_file.h"
#include "leggen/assert.h"
#include "leggen/error.h"
#include "leggen/ga/optimizer_settings.h"
#include "leggen/version.h"
#include "run/worker_protocol.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using io::Json;

constexpr const char* kRunSchema = "leggen.run/1";
constexpr const char* kCheckpointSchema = "leggen.checkpoint/1";

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void appendNumber(std::string& out, double value) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, r.ptr);
}

std::vector<GeneBounds> boundsOf(const GenomeLayout& layout) {
  std::vector<GeneBounds> bounds;
  for (const GeneInfo& g : layout) bounds.push_back({g.lo, g.hi});
  return bounds;
}

std::string path(const std::string& dir, const char* file) { return (fs::path(dir) / file).string(); }

Json configToJson(const RunConfig& c) {
  Json j;
  j["schema"] = kRunSchema;
  j["version"] = versionString();
  j["seed"] = c.seed;
  j["method"] = toString(c.setup.method);
  j["pattern"] = toString(c.setup.pattern);
  j["optimizer"] = std::string(optimizerKindName(c.setup.params.optimizer.kind));
  j["scaling"] = std::string(scalingModeName(c.setup.params.optimizer.ga.scaling));
  j["robot_source"] = c.setup.robotSource;
  j["robot"] = Json::parse(robotToJsonText(c.setup.robot));
  j["params"] = Json::parse(paramsToJsonText(c.setup.params));
  return j;
}

RunConfig configFromJson(const Json& j, const std::string& file) {
  if (!j.is_object() || j.value("schema", std::string()) != kRunSchema)
    throw InputError(file + ": schema: must be \"" + std::string(kRunSchema) + "\" (a run's config.json)");
  RunConfig c;
  try {
    c.seed = j.at("seed").get<std::uint64_t>();
    c.setup.robotSource = j.at("robot_source").get<std::string>();
    c.setup.robot = parseRobot(j.at("robot").dump(), file + ": robot").spec();
    c.setup.params = parseParams(j.at("params").dump(), file + ": params");
    c.setup.method = parseGaitMethod(j.at("method").get<std::string>(), file + ": method");
    c.setup.pattern = parseGaitPattern(j.at("pattern").get<std::string>(), file + ": pattern");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file + ": not a complete run configuration: " + e.what());
  }
  return c;
}

Json championToJson(const Champion& c) {
  Json j;
  j["generation"] = c.generation;
  j["index"] = c.index;
  j["genes"] = c.genes;
  j["walk"] = Json::parse(run::encodeResult(c.walk));
  return j;
}

Champion championFromJson(const Json& j) {
  Champion c;
  c.generation = j.at("generation").get<int>();
  c.index = j.at("index").get<std::size_t>();
  c.genes = j.at("genes").get<std::vector<double>>();
  c.walk = run::decodeResult(j.at("walk").dump());
  return c;
}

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
  if (fs::exists(path(dir, run_files::kConfig)))
    throw InputError(dir + ": already holds a run (continue it with `leggen-cli resume " + dir +
                     "`, or choose another --out)");
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw InputError(dir + ": cannot create the run folder: " + error.message());
  // The CSV headers first, then the configuration: a folder with a config.json is a run.
  std::string genes;
  for (const GeneInfo& g : run->m_layout) genes += "," + g.name;
  writeFileAtomically(path(dir, run_files::kIndividuals),
                      "generation,index,fitness,distance,instability,contacts,fell,outcome" + genes + "\n");
  writeFileAtomically(path(dir, run_files::kGenerations),
                      "generation,evaluations,best_fitness,mean_fitness,min_fitness,max_fitness,"
                      "std_fitness,best_distance,best_instability,best_contacts,elapsed_s\n");
  run->writeCheckpoint();
  writeFileAtomically(path(dir, run_files::kConfig), io::dumpJson(configToJson(config)));
  return run;
}

std::unique_ptr<EvolutionRun> EvolutionRun::open(const std::string& dir) {
  const std::string configFile = path(dir, run_files::kConfig);
  if (!fs::exists(configFile)) throw InputError(dir + ": holds no run (no " + run_files::kConfig + ")");
  std::unique_ptr<EvolutionRun> run(new EvolutionRun());
  run->m_dir = dir;
  run->m_config = configFromJson(io::readJsonFile(configFile), configFile);
  run->initialise();

  const std::string checkpointFile = path(dir, run_files::kCheckpoint);
  const Json checkpoint = io::readJsonFile(checkpointFile);
  try {
    if (checkpoint.value("schema", std::string()) != kCheckpointSchema)
      throw InputError(checkpointFile + ": schema: must be \"" + std::string(kCheckpointSchema) + "\"");
    run->m_optimizer->loadState(nlohmann::json::parse(checkpoint.at("optimizer").dump()));
    if (!checkpoint.at("champion").is_null()) run->m_champion = championFromJson(checkpoint.at("champion"));
    run->m_finished = checkpoint.at("finished").get<bool>();
    const std::string championFile = path(dir, run_files::kChampion);
    if (run->m_finished && fs::exists(championFile))
      run->m_reference = readChampionFile(championFile).reference;
    run->m_elapsedBefore = checkpoint.at("elapsed_s").get<double>();
    // Cut the CSV files back to what the checkpoint saw: rows appended after it (by a run that
    // was killed before its next checkpoint) will be written again, identically.
    for (const char* file : {run_files::kGenerations, run_files::kIndividuals}) {
      const std::string csv = path(dir, file);
      const auto size = checkpoint.at("files").at(file).get<std::uintmax_t>();
      std::error_code error;
      const std::uintmax_t actual = fs::file_size(csv, error);
      if (error || actual < size)
        throw InputError(csv + ": shorter than its checkpoint recorded (" + std::to_string(size) +
                         " bytes): the run folder is damaged");
      if (actual > size) fs::resize_file(csv, size);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(checkpointFile + ": damaged checkpoint: " + e.what());
  }
  return run;
}

int generationSize(const WalkSetupData& setup) {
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

GenerationStats EvolutionRun::step(Evaluator& evaluator, const RunProgress& progress) {
  LEG_DEMAND(!m_finished, "step() on a finished run");
  const int generation = m_optimizer->generation();
  const double failure = m_config.setup.params.walk.failureFitness;

  // Walk every genome of the generation that needs a score.
  const std::vector<std::size_t> pending = m_optimizer->pendingEvaluations();
  std::vector<std::vector<double>> genomes;
  for (std::size_t i : pending) genomes.push_back(m_optimizer->population()[i].genes);
  WalkProgress onWalk;
  if (progress.onWalk)
    onWalk = [&](std::size_t k, const WalkResult& r, std::size_t done, std::size_t total) {
      WalkResult scored = r;
      if (!std::isfinite(scored.fitness)) scored.fitness = failure;
      progress.onWalk(WalkDone{generation, pending[k], scored, done, total});
    };
  const std::vector<WalkResult> results = evaluator.evaluate(genomes, onWalk);

  // Score them in index order, record every walk, and keep the champion (first best found).
  std::string individuals;
  bool newChampion = false;
  for (std::size_t k = 0; k < pending.size(); ++k) {
    const WalkResult& r = results[k];
    const double fitness = std::isfinite(r.fitness) ? r.fitness : failure;
    m_optimizer->setFitness(pending[k], fitness);
    individuals += std::to_string(generation) + "," + std::to_string(pending[k]) + ",";
    for (double v : {fitness, r.distance, r.instability, r.contacts}) {
      appendNumber(individuals, v);
      individuals += ',';
    }
    individuals += (r.outcome == WalkOutcome::Fell ? "1," : "0,") + toString(r.outcome);
    for (double g : genomes[k]) {
      individuals += ',';
      appendNumber(individuals, g);
    }
    individuals += '\n';
    if (!m_champion || fitness > m_champion->walk.fitness) {
      m_champion = Champion{generation, pending[k], genomes[k], r};
      m_champion->walk.fitness = fitness;
      newChampion = true;
    }
  }
  const GenerationStats stats = m_optimizer->stats();
  const double elapsed = m_elapsedBefore + nowSeconds() - m_sessionStart;
  std::string row = std::to_string(stats.generation) + "," + std::to_string(stats.evaluations);
  for (double v : {stats.best, stats.mean, stats.min, stats.max, stats.stddev,
                   m_champion->walk.distance, m_champion->walk.instability,
                   m_champion->walk.contacts, elapsed}) {
    row += ',';
    appendNumber(row, v);
  }
  row += '\n';

  // Rows first, then the champion, then the checkpoint that makes them count.
  appendRows(run_files::kIndividuals, individuals);
  appendRows(run_files::kGenerations, row);
  if (newChampion) writeChampion();
  if (m_optimizer->done())
    m_finished = true;
  else
    m_optimizer->advance();
  writeCheckpoint();
  if (progress.onGeneration) progress.onGeneration(stats, *m_champion);
  return stats;
}

void EvolutionRun::run(Evaluator& evaluator, const RunProgress& progress,
                       const std::atomic<bool>* stop) {
  while (!m_finished && !(stop && stop->load())) step(evaluator, progress);
  if (m_finished) checkChampion(progress);
}

bool EvolutionRun::checkChampion(const RunProgress& progress) {
  LEG_DEMAND(m_finished, "checkChampion() on a run that has not finished");
  const VerifyParams& verify = m_config.setup.params.verify;
  if (verify.timeStep <= 0.0 || !m_champion) return false;
  const std::vector<double> steps = referenceTimeSteps(verify);
  if (m_reference && sameTimeSteps(*m_reference, steps)) return false;  // done before
  if (progress.onReferenceCheckStart) progress.onReferenceCheckStart(steps);
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  m_reference = checkAtReference(m_config.setup, m_champion->genes, steps, threads);
  writeChampion();
  if (progress.onReferenceCheck) progress.onReferenceCheck(*m_reference);
  return true;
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
  writeFileAtomically(path(m_dir, run_files::kChampion), championToJsonText(file, m_layout));
}

void EvolutionRun::writeCheckpoint() {
  Json j;
  j["schema"] = kCheckpointSchema;
  j["generation"] = m_optimizer->generation();
  j["finished"] = m_finished;
  j["elapsed_s"] = m_elapsedBefore + nowSeconds() - m_sessionStart;
  Json files;
  for (const char* file : {run_files::kGenerations, run_files::kIndividuals})
    files[file] = fs::file_size(path(m_dir, file));
  j["files"] = files;
  j["champion"] = m_champion ? championToJson(*m_champion) : Json();
  j["optimizer"] = Json::parse(m_optimizer->saveState().dump());
  writeFileAtomically(path(m_dir, run_files::kCheckpoint), j.dump() + "\n");
}

}  // namespace leggen

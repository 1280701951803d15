// Payloads of the queued signals between the evolution worker thread and the GUI: plain copies,
// registered with Qt's meta-type system (registerEvolutionTypes) before the first connection.
#pragma once

#include <QMetaType>
#include <QString>
#include <QVector>

#include <cstdint>
#include <string>
#include <vector>

#include "leggen/ga/optimizer.h"
#include "leggen/run/evolution_run.h"

namespace leggen::ui {

/// One walk of a run, as recorded in individuals.csv.
struct WalkRecord {
  int generation = 0;
  int index = 0;             ///< index in the generation's population
  double fitness = 0.0;      ///< F
  double distance = 0.0;     ///< D, m
  double instability = 0.0;  ///< G, rad/s
  double contacts = 0.0;     ///< B, endpoints on the ground on average
};

/// The record of walk `index` of `generation` that gave `walk` (−1, −1: not from a generation).
inline WalkRecord walkRecordOf(int generation, int index, const WalkResult& walk) {
  return {generation, index, walk.fitness, walk.distance, walk.instability, walk.contacts};
}
inline WalkRecord walkRecordOf(const WalkRow& row) {
  return walkRecordOf(row.generation, static_cast<int>(row.index), row.walk);
}

/// What the GUI asks the worker to do: a new run in `dir`, or (resume) the run already in `dir`.
struct RunRequest {
  bool resume = false;
  RunConfig config;  ///< ignored when resuming (the folder's config.json is used)
  QString dir;
  int workers = 1;        ///< walk worker processes
  QString workerProgram;  ///< path of leggen-cli, started as `leggen-cli worker`
};

/// What the GUI asks the worker to do for a batch: run (or continue) the experiment set `setFile`
/// into the batch folder `dir`, as `leggen-cli batch setFile --out dir [--seeds] [--set]` does.
struct BatchRequest {
  QString setFile;
  QString dir;
  int workers = 1;
  QString workerProgram;
  std::vector<std::uint64_t> seeds;    ///< instead of the file's (empty: the file's)
  std::vector<std::string> overrides;  ///< "section.key=value" for every experiment
};

/// How a batch ended.
struct BatchStatus {
  QString dir;
  int runs = 0;          ///< runs in the plan
  int failed = 0;        ///< runs that could not run (bad configuration)
  bool stopped = false;  ///< stopped before its end (run it again to continue)
};

/// Where a run stands, sent when it starts and when it ends.
struct RunStatus {
  QString dir;
  int nextGeneration = 0;  ///< generation the next step walks
  std::int64_t evaluationsUsed = 0;
  std::int64_t evaluationBudget = 0;
  int generationSize = 0;  ///< individuals per generation
  bool finished = false;   ///< the optimizer reached its limit
};

/// Registers the payload types (idempotent; call before connecting queued signals).
void registerEvolutionTypes();

}  // namespace leggen::ui

Q_DECLARE_METATYPE(leggen::GenerationStats)
Q_DECLARE_METATYPE(leggen::ui::WalkRecord)
Q_DECLARE_METATYPE(leggen::ui::RunRequest)
Q_DECLARE_METATYPE(leggen::ui::RunStatus)
Q_DECLARE_METATYPE(leggen::ui::BatchRequest)
Q_DECLARE_METATYPE(leggen::ui::BatchStatus)

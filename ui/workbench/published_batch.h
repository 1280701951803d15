// A published batch: a batch folder kept for its results only, as under docs/results/ — its
// batch.json, summary.csv and figures/, without the run folders (`leggen-cli report` wrote the
// summary and the figures while they were there). The workbench shows its figures and says
// what it holds, since there is nothing to continue or replay.
#pragma once

#include <QString>

#include <optional>

namespace leggen::ui {

struct PublishedBatch {
  int runs = 0;             ///< runs the summary was made of (its "runs" column, summed)
  QString fitnessFigure;    ///< figures/fitness_by_experiment.png, if there
  QString championsFigure;  ///< figures/champions.png, if there
};

/// The summary of the batch folder `dir` (its summary.csv and figures), or nothing when it has no
/// readable summary.csv.
std::optional<PublishedBatch> readPublishedBatch(const QString& dir);

}  // namespace leggen::ui

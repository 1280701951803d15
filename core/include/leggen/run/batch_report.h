// What `leggen-cli report DIR` reads from a batch folder and the tables it writes
// (docs/experiment-set.md): per experiment the champions' F, D, G, B over the seeds (mean and
// sample standard deviation, the layout of the paper's results table), and pairwise two-sided
// Mann–Whitney comparisons of F with Holm-adjusted p-values.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "leggen/ga/optimizer.h"
#include "leggen/run/design_history.h"
#include "leggen/run/tradeoff.h"
#include "leggen/stats/pairwise_comparison.h"

namespace leggen {

struct RunRecord {
  std::uint64_t seed = 0;
  std::string dir;
  bool finished = false;
  double fitness = 0.0, distance = 0.0, instability = 0.0, contacts = 0.0;  ///< the champion's
  std::vector<GenerationStats> generations;
  /// The champion's reference check (champion.json), when it has one: the figures of the walk
  /// of median distance and its time step (s).
  bool checked = false;
  double referenceFitness = 0.0, referenceDistance = 0.0, referenceTimeStep = 0.0;
  /// |D_ref / D − 1| (0 when unchecked).
  double referenceGap = 0.0;
  /// The speed–stability front of every walk of the run (leggen/run/tradeoff.h, its own rule):
  /// its size and hypervolume; hasFront is false for a run without a walk log (published).
  bool hasFront = false;
  double frontSize = 0.0, frontHypervolume = 0.0;
  std::vector<WalkRow> front{};  ///< the walks on it, in log order
  TradeoffRule rule{};           ///< the run's own rule (its robot and parameters)
  /// A co-design run's champion design (its robot has design ranges; empty otherwise): each
  /// range's dimension and the champion's value, in design-gene order, and the total mass of the
  /// robot they describe (kg).
  std::vector<std::pair<std::string, double>> design{};
  double designedMass = 0.0;
  /// Its champion's design after each generation (design_history.h), from the walk log.
  std::vector<GenerationDesign> designHistory{};
};

struct ExperimentRecord {
  std::string label, robot, method, pattern;
  std::vector<RunRecord> runs;  ///< runs with a champion (started ones), in seed order
  int plannedRuns = 0;
  std::vector<double> values(double RunRecord::*figure) const;
  /// The same, of the runs whose champion has a reference check.
  std::vector<double> checkedValues(double RunRecord::*figure) const;
};

struct BatchReport {
  std::string dir;
  std::vector<ExperimentRecord> experiments;
};

/// Whether any champion of the report has a reference check.
bool hasReferenceChecks(const BatchReport& report);

/// Reads DIR/batch.json and every run folder under it that has a champion.
/// @throws InputError if DIR is not a batch folder.
BatchReport readBatchReport(const std::string& dir);

/// A family of comparisons, Holm-adjusted within the family.
struct ComparisonFamily {
  std::string name;  ///< e.g. "methods within HexaL3J"
  std::vector<PairwiseComparison> comparisons;
};

/// Methods within each robot, robots within each method, and the `named` pairs of labels:
/// two-sided Mann–Whitney U on the finished runs' champions' F. Experiments with fewer than 2
/// finished runs are left out.
/// @throws InputError naming a label of `named` that is not in the report.
std::vector<ComparisonFamily> compareExperiments(
    const BatchReport& report, const std::vector<std::pair<std::string, std::string>>& named);

/// The `named` pairs of labels compared on their finished runs' front hypervolumes (two-sided
/// Mann–Whitney U, Holm within the family "front hypervolume"). Empty without pairs.
/// @throws InputError naming a label of `named` that is not in the report.
std::vector<ComparisonFamily> compareFrontHypervolumes(
    const BatchReport& report, const std::vector<std::pair<std::string, std::string>>& named);

/// summary.csv: one row per experiment (label, robot, method, pattern, runs, mean and sd of F,
/// D, G, B; then the runs whose champion has a reference check, the mean and sd of their F and D
/// at the reference, and the median and largest gap |D_ref / D − 1|; empty cells without one).
std::string summaryCsv(const BatchReport& report);
/// summary.md: the results table and the comparisons.
/// With runs that have walk logs, also the table of their fronts (size and hypervolume) and the
/// `frontFamilies` comparisons.
/// designs.csv: a row per co-design run (experiment, seed, the champion's F, D, G, B, its value
/// of every design dimension of the batch, in the order the experiments first name them, empty
/// where its robot has no such range, and its robot's mass). Empty when no run has a design.
std::string designsCsv(const BatchReport& report);

std::string summaryMarkdown(const BatchReport& report, const std::vector<ComparisonFamily>& families,
                            const std::vector<ComparisonFamily>& frontFamilies = {});

}  // namespace leggen

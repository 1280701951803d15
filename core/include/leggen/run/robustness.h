// Robustness of champions (docs/robustness.md): each champion walked on drawn worlds of a world
// file's perturbation set — the nominal world once, then `trials` worlds per kind the set varies
// (that kind alone), then `trials` worlds varying everything at once — and the figures of those
// walks as distributions.
//
// Trial i of every kind is drawn from the same seed (leggen/sim/perturbed_walk.h, trialSeed) for
// every champion, so champions are compared on the same worlds; the walks run on any WalkPool
// and give the same numbers on any number of walkers.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "leggen/run/evaluator.h"
#include "leggen/stats/pairwise_comparison.h"

namespace leggen {

class WalkPool;

/// A champion to measure.
struct RobustnessSubject {
  std::string name;   ///< names it in tables: its file or run folder, as given
  std::string label;  ///< the group it is summarised and compared in (an experiment's label)
  WalkSetup setup;    ///< as it was evolved (its world is replaced by the measuring world)
  std::vector<double> genes;
};

/// The champions of `path`: a champion file, a run folder (its champion.json) or a batch folder
/// (every run with a champion, labelled by its experiment). A lone champion is labelled
/// "ROBOT METHOD". @throws InputError when `path` is none of them or a champion cannot be read.
std::vector<RobustnessSubject> robustnessSubjects(const std::string& path);

/// The groups of walks, in the order they are walked and written.
inline constexpr const char* kNominalGroup = "nominal";
inline constexpr const char* kAllKindsGroup = "all";

struct RobustnessWalk {
  std::size_t subject = 0;  ///< index into the subjects
  std::string group;        ///< "nominal", a kind's name, or "all"
  int trial = 0;            ///< 0 … trials − 1 (0 for nominal)
  double size = 0.0;        ///< the kind's drawn value (PerturbationDraw::size); NaN for nominal and all
  WalkResult result;
};

/// What to walk.
struct RobustnessRequest {
  WorldSpec world;  ///< with the perturbation set to draw from
  int trials = 10;
};

/// The groups a request walks: nominal, each kind the world's set varies, all.
std::vector<std::string> robustnessGroups(const WorldSpec& world);

/// Walks every subject on every group's trials, on `pool`; `progress(done, total)` after each
/// walk. Results in a fixed order (subject, group, trial), whatever order the walks finish in.
/// @throws InputError when the world's set varies nothing or trials < 1.
std::vector<RobustnessWalk> runRobustness(const std::vector<RobustnessSubject>& subjects,
                                          const RobustnessRequest& request, WalkPool& pool,
                                          const std::function<void(std::size_t, std::size_t)>& progress = {});

/// A distribution's median, quartiles (type 7) and worst value.
struct Spread {
  double median = 0.0, q1 = 0.0, q3 = 0.0, worst = 0.0;
};

/// One champion (or one label, pooled) in one group.
struct RobustnessSummary {
  std::string name;  ///< the subject's name, or the label for a pooled row
  std::string label;
  std::string group;
  int walks = 0;
  Spread distance;        ///< worst: the shortest
  Spread instability;     ///< worst: the highest
  Spread contacts;        ///< worst: the farthest from L/2
  Spread fitness;         ///< worst: the lowest
  double fallRate = 0.0;  ///< walks that fell, of all
  int blewUp = 0;
};

/// Per subject and group, then per label and group (every subject of the label pooled).
std::vector<RobustnessSummary> summarizeRobustness(const std::vector<RobustnessSubject>& subjects,
                                                   const std::vector<RobustnessWalk>& walks);

/// Label A against label B on the worlds varying everything: each champion's mean F and its fall
/// rate, two-sided Mann–Whitney over the champions (Holm within the F tests and within the fall
/// rate tests). @throws InputError naming a label that no subject has.
struct RobustnessComparison {
  PairwiseComparison fitness, fallRate;
};
std::vector<RobustnessComparison> compareRobustness(
    const std::vector<RobustnessSubject>& subjects, const std::vector<RobustnessWalk>& walks,
    const std::vector<std::pair<std::string, std::string>>& pairs);

/// CSV text: one row per walk; one row per summary; one row per comparison.
std::string robustnessWalksCsv(const std::vector<RobustnessSubject>& subjects,
                               const std::vector<RobustnessWalk>& walks);
std::string robustnessSummaryCsv(const std::vector<RobustnessSummary>& summaries);
std::string robustnessComparisonsCsv(const std::vector<RobustnessComparison>& comparisons);

/// Reads a walks.csv that robustnessWalksCsv wrote: the walks, and their subjects (name and label
/// only). @throws InputError naming the file and line.
void readRobustnessWalks(const std::string& path, std::vector<RobustnessSubject>& subjects,
                         std::vector<RobustnessWalk>& walks);

/// The summaries as a table for people (fixed-width columns).
std::string robustnessTable(const std::vector<RobustnessSummary>& summaries);

}  // namespace leggen

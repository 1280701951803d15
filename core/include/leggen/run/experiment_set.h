// Experiment-set files (docs/experiment-set.md): experiments × seeds, run by `leggen-cli batch`.
//
//   {"schema": "leggen.experiments/1", "name": "paper", "seeds": 10,
//    "params": "../resources/params/paper.json", "set": {"walk.time": 60},
//    "experiments": [{"label": "01", "robot": "../robots/hexa_l3j.json",
//                     "method": "angles", "pattern": "trot", "set": {}}, ...]}
//
// Paths are relative to the experiment file's folder. "seeds" is a count n (seeds 1..n) or a
// list. "set" holds parameter overrides by "section.key", shared (top level) or per experiment.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "leggen/control/gait.h"

namespace leggen {

struct ExperimentSpec {
  std::string label;  ///< names the experiment's folder and its rows in the report
  std::string robot;  ///< robot file, resolved against the set's folder
  GaitMethod method = GaitMethod::Angles;
  GaitPattern pattern = GaitPattern::Trot;
  std::vector<std::string> overrides;  ///< "section.key=value", applied after the shared ones
  std::string world{};                 ///< world file, resolved; empty = the set's world
};

struct ExperimentSet {
  std::string source;  ///< the file it came from
  std::string name;
  std::vector<std::uint64_t> seeds;
  std::string params;                  ///< parameter file, resolved; empty = the built-in defaults
  std::vector<std::string> overrides;  ///< shared "section.key=value"
  std::string world{};                 ///< world file, resolved; empty = the flat ground
  std::vector<ExperimentSpec> experiments;
};

/// Reads and checks the file's structure (labels unique and usable as folder names, methods and
/// patterns known, seeds positive). Robots and parameters are checked per experiment when the
/// batch runs, so one bad experiment does not stop the others.
/// @throws InputError naming the file and the field.
ExperimentSet loadExperimentSet(const std::string& path);

/// Replaces the set's seeds (unless `seeds` is empty) and appends `overrides` to its shared ones,
/// as `leggen-cli batch --seeds/--set` do, so that the batch folder's copy of the set records what
/// was run. @throws InputError on a bad override (before anything runs).
void adjustExperimentSet(ExperimentSet& set, const std::vector<std::uint64_t>& seeds,
                         const std::vector<std::string>& overrides);

/// The set as JSON text with its paths resolved (the copy a batch folder keeps).
std::string experimentSetToJsonText(const ExperimentSet& set);

}  // namespace leggen

// The experiment-set file (docs/experiment-set.md): loadExperimentSet on the input as a file,
// then every override it holds applied with applyOverride to the default parameters (as a batch
// does). Only InputError may escape. A set that loads must save (experimentSetToJsonText, the
// batch folder's batch.json) as a file that loads back as the same set.
#include <cstdint>
#include <optional>

#include "fuzz_support.h"
#include "leggen/robot/params.h"
#include "leggen/run/experiment_set.h"

using namespace leggen;

namespace {

bool sameSpec(const ExperimentSpec& a, const ExperimentSpec& b) {
  return a.label == b.label && a.robot == b.robot && a.method == b.method && a.pattern == b.pattern &&
         a.overrides == b.overrides;
}

bool sameSet(const ExperimentSet& a, const ExperimentSet& b) {
  if (a.name != b.name || a.seeds != b.seeds || a.params != b.params || a.overrides != b.overrides ||
      a.experiments.size() != b.experiments.size())
    return false;
  for (std::size_t i = 0; i < a.experiments.size(); ++i)
    if (!sameSpec(a.experiments[i], b.experiments[i])) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string dir = fuzz::scratchDir() + "/set";
  static const bool made = std::filesystem::create_directories(dir);
  (void)made;
  const std::string path = dir + "/experiments.json";
  fuzz::writeFile(path, fuzz::textOf(data, size));
  std::optional<ExperimentSet> set;
  if (!fuzz::allowOnly("loadExperimentSet", [&] { set = loadExperimentSet(path); })) return 0;

  for (const ExperimentSpec& e : set->experiments) {
    Params params = defaultParams();
    std::vector<std::string> overrides = set->overrides;
    overrides.insert(overrides.end(), e.overrides.begin(), e.overrides.end());
    for (const std::string& assignment : overrides)
      fuzz::allowOnly("applyOverride", [&] { applyOverride(params, assignment); });
  }

  const std::string saved = experimentSetToJsonText(*set);
  const std::string copy = dir + "/batch.json";
  fuzz::writeFile(copy, saved);
  std::optional<ExperimentSet> back;
  if (!fuzz::allowOnly("loadExperimentSet (of the saved set)", [&] { back = loadExperimentSet(copy); }))
    fuzz::fail("a set that loads saves as a file that does not:\n" + saved);
  if (!sameSet(*set, *back)) fuzz::fail("a saved set reads back as another:\n" + saved);
  return 0;
}

#include "leggen/run/experiment_set.h"

#include <filesystem>
#include <set>

#include "io/json_archive.h"
#include "leggen/common/error.h"
#include "leggen/run/run_folder.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using io::Json;

constexpr const char* kSchema = "leggen.experiments/1";

// {"walk.time": 60, "physics.stepper": "step"} → {"walk.time=60", "physics.stepper=\"step\""}.
std::vector<std::string> readOverrides(const Json& j, const std::string& file, const std::string& field,
                                       std::vector<InputProblem>& problems) {
  std::vector<std::string> out;
  if (!j.is_object()) {
    problems.push_back({file, field, "must be an object of \"section.key\": value"});
    return out;
  }
  for (const auto& item : j.items()) {
    if (item.key().find('.') == std::string::npos || item.key().find('=') != std::string::npos)
      problems.push_back(
          {file, field + "." + item.key(), "must name section.key (without '='), e.g. \"walk.time\""});
    out.push_back(item.key() + "=" + item.value().dump());
  }
  return out;
}

std::string resolve(const fs::path& base, const std::string& path) {
  const fs::path p(path);
  return p.is_absolute() ? p.string() : (base / p).lexically_normal().string();
}

// Runs per experiment: far beyond any study, and small enough that the plan fits in memory.
constexpr std::uint64_t kMaxSeeds = 100000;

bool usableLabel(const std::string& label) {
  if (label.empty() || label == "." || label == ".." || label == "figures") return false;
  for (char c : label)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return true;
}

}  // namespace

ExperimentSet loadExperimentSet(const std::string& path) {
  const Json j = io::readJsonFile(path);
  const fs::path base = fs::path(path).parent_path();
  std::vector<InputProblem> problems;
  ExperimentSet set;
  set.source = path;
  io::JsonReader reader(j, path, "", problems);
  std::string schema = kSchema;
  reader.field("schema", schema, io::Need::Optional);
  if (schema != kSchema) reader.problem("schema", std::string("must be \"") + kSchema + "\"");
  reader.field("name", set.name, io::Need::Optional);
  if (reader.has("seeds")) {
    const Json& seeds = j.at("seeds");
    if (seeds.is_number_unsigned() && seeds.get<std::uint64_t>() >= 1 &&
        seeds.get<std::uint64_t>() <= kMaxSeeds) {
      for (std::uint64_t s = 1; s <= seeds.get<std::uint64_t>(); ++s) set.seeds.push_back(s);
    } else if (seeds.is_number_unsigned() && seeds.get<std::uint64_t>() > kMaxSeeds) {
      reader.problem("seeds", "at most " + std::to_string(kMaxSeeds) + " seeds (runs per experiment), got " +
                                  seeds.dump());
    } else if (seeds.is_array() && !seeds.empty() && seeds.size() <= kMaxSeeds) {
      std::set<std::uint64_t> seen;
      for (const Json& s : seeds)
        if (!s.is_number_unsigned() || s.get<std::uint64_t>() > kMaxRunSeed)
          reader.problem("seeds", "every seed must be a whole number within [0, " +
                                      std::to_string(kMaxRunSeed) + "], got " + s.dump());
        else if (!seen.insert(s.get<std::uint64_t>()).second)
          reader.problem("seeds", s.dump() + " is listed twice (each seed is one run)");
        else
          set.seeds.push_back(s.get<std::uint64_t>());
    } else if (seeds.is_array() && seeds.size() > kMaxSeeds) {
      reader.problem("seeds", "at most " + std::to_string(kMaxSeeds) + " seeds (runs per experiment), got " +
                                  std::to_string(seeds.size()));
    } else {
      reader.problem("seeds", "must be a count >= 1 or a list of seeds, got " + seeds.dump());
    }
  } else {
    reader.problem("seeds", "missing required field");
  }
  if (reader.has("params")) {
    if (j.at("params").is_string())
      set.params = resolve(base, j.at("params").get<std::string>());
    else
      reader.problem("params", "must be the path of a parameter file");
  }
  if (reader.has("set")) set.overrides = readOverrides(j.at("set"), path, "set", problems);
  std::string world;
  reader.field("world", world, io::Need::Optional);
  if (!world.empty()) set.world = resolve(base, world);
  if (!reader.has("experiments") || !j.at("experiments").is_array() || j.at("experiments").empty()) {
    reader.problem("experiments", "must be a non-empty list of experiments");
  } else {
    std::set<std::string> labels;
    const Json& list = j.at("experiments");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string at = "experiments[" + std::to_string(i) + "]";
      io::JsonReader e(list[i], path, at, problems);
      ExperimentSpec spec;
      std::string robot, method = "angles", pattern = "trot";
      e.field("label", spec.label, io::Need::Required);
      e.field("robot", robot, io::Need::Required);
      e.field("method", method, io::Need::Required);
      e.field("pattern", pattern, io::Need::Optional);
      std::string experimentWorld;
      e.field("world", experimentWorld, io::Need::Optional);
      if (!experimentWorld.empty()) spec.world = resolve(base, experimentWorld);
      if (e.has("set")) spec.overrides = readOverrides(list[i].at("set"), path, at + ".set", problems);
      const bool hasLabel = e.has("label");
      e.finish();
      if (hasLabel && !usableLabel(spec.label))
        e.problem("label",
                  "must be letters, digits, '-', '_' or '.' (it names a folder), got \"" + spec.label + "\"");
      if (!labels.insert(spec.label).second) e.problem("label", "\"" + spec.label + "\" is used twice");
      spec.robot = robot.empty() ? "" : resolve(base, robot);
      try {
        spec.method = parseGaitMethod(method, path + ": " + at + ".method");
        spec.pattern = parseGaitPattern(pattern, path + ": " + at + ".pattern");
      } catch (const InputError& error) {
        problems.insert(problems.end(), error.details().begin(), error.details().end());
      }
      set.experiments.push_back(std::move(spec));
    }
  }
  reader.finish();
  if (!problems.empty()) throw InputError(std::move(problems));
  return set;
}

void adjustExperimentSet(ExperimentSet& set, const std::vector<std::uint64_t>& seeds,
                         const std::vector<std::string>& overrides) {
  for (const std::string& assignment : overrides) {
    Params check = defaultParams();
    applyOverride(check, assignment);  // a bad key or value stops here
  }
  if (!seeds.empty()) set.seeds = seeds;
  set.overrides.insert(set.overrides.end(), overrides.begin(), overrides.end());
}

std::string experimentSetToJsonText(const ExperimentSet& set) {
  auto overrides = [](const std::vector<std::string>& list) {
    Json o = Json::object();
    for (const std::string& a : list) {
      const auto eq = a.find('=');
      const Json value = Json::parse(a.substr(eq + 1), nullptr, false);
      o[a.substr(0, eq)] = value.is_discarded() ? Json(a.substr(eq + 1)) : value;
    }
    return o;
  };
  Json j;
  j["schema"] = kSchema;
  j["name"] = set.name;
  j["seeds"] = set.seeds;
  if (!set.params.empty()) j["params"] = set.params;
  j["set"] = overrides(set.overrides);
  if (!set.world.empty()) j["world"] = set.world;
  Json list = Json::array();
  for (const ExperimentSpec& e : set.experiments) {
    list.push_back({{"label", e.label},
                    {"robot", e.robot},
                    {"method", toString(e.method)},
                    {"pattern", toString(e.pattern)},
                    {"set", overrides(e.overrides)}});
    if (!e.world.empty()) list.back()["world"] = e.world;
  }
  j["experiments"] = std::move(list);
  return io::dumpJson(j);
}

}  // namespace leggen

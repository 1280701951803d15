#include "leggen/run/champion_file.h"

#include "leggen/control/expressed_genome.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "io/json_archive.h"
#include "leggen/common/error.h"
#include "leggen/control/genome_file.h"
#include "leggen/io/atomic_file.h"
#include "run/worker_protocol.h"

namespace leggen {

namespace {

using io::Json;

constexpr const char* kChampionSchema = "leggen.champion/1";

}  // namespace

std::string championToJsonText(const ChampionFile& c, const GenomeLayout& layout) {
  io::Json j;
  j["schema"] = kChampionSchema;
  j["robot_source"] = c.setup.robotSource;
  j["method"] = toString(c.setup.method);
  j["pattern"] = toString(c.setup.pattern);
  j["seed"] = c.seed;
  j["generation"] = c.generation;
  j["index"] = c.index;
  j["figures"] = io::Json::parse(run::encodeResult(c.figures));
  io::Json genes = io::Json::object();
  for (std::size_t i = 0; i < layout.size(); ++i) genes[layout[i].name] = c.genes[i];
  j["genes"] = std::move(genes);
  j["robot"] = io::Json::parse(robotToJsonText(c.setup.robot));
  j["params"] = io::Json::parse(paramsToJsonText(c.setup.params));
  if (!isDefaultWorld(c.setup.world)) j["world"] = io::Json::parse(worldToJsonText(c.setup.world));
  if (c.reference) {
    io::Json walks = io::Json::array();
    for (const ReferenceWalk& w : c.reference->walks)
      walks.push_back({{"time_step", w.timeStep}, {"figures", io::Json::parse(run::encodeResult(w.result))}});
    const ReferenceWalk& median = c.reference->reference();
    j["reference"] = {{"time_step", median.timeStep},
                      {"figures", io::Json::parse(run::encodeResult(median.result))},
                      {"walks", std::move(walks)}};
  }
  return io::dumpJson(j);
}

void writeChampionFile(const ChampionFile& champion, const std::string& path) {
  const RobotModel model = buildRobotModel(champion.setup.robot, champion.setup.robotSource);
  const GenomeLayout layout =
      genomeLayout(champion.setup.method, champion.setup.pattern, model, champion.setup.params);
  writeFileAtomically(path, championToJsonText(champion, layout));
}

bool isChampionFile(const std::string& path) {
  const io::Json j = io::readJsonFile(path);
  return io::schemaOf(j) == kChampionSchema;
}

namespace {

ChampionFile championFromJson(const io::Json& j, const std::string& path) {
  if (io::schemaOf(j) != kChampionSchema)
    throw InputError(path + ": schema: must be \"" + kChampionSchema + "\" (a champion file)");
  ChampionFile c;
  try {
    c.setup.robotSource = j.value("robot_source", path);
    c.setup.robot = parseRobot(j.at("robot").dump(), path + ": robot").spec();
    c.setup.params = parseParams(j.at("params").dump(), path + ": params");
    c.setup.method = parseGaitMethod(j.at("method").get<std::string>(), path + ": method");
    c.setup.pattern = parseGaitPattern(j.at("pattern").get<std::string>(), path + ": pattern");
    if (j.contains("world")) c.setup.world = parseWorld(j.at("world").dump(), path + ": world");
    c.seed = io::wholeNumber<std::uint64_t>(j, "seed");
    c.generation = io::wholeNumber<int>(j, "generation");
    c.index = io::wholeNumber<std::size_t>(j, "index");
    c.figures = run::decodeResult(j.at("figures").dump());
    if (j.contains("reference")) {
      const io::Json& r = j.at("reference");
      ReferenceCheck check;
      for (const io::Json& w : r.at("walks"))
        check.walks.push_back({w.at("time_step").get<double>(), run::decodeResult(w.at("figures").dump())});
      const double medianStep = r.at("time_step").get<double>();
      const auto median = std::find_if(check.walks.begin(), check.walks.end(),
                                       [&](const ReferenceWalk& w) { return w.timeStep == medianStep; });
      if (median == check.walks.end())
        throw InputError(path + ": reference.time_step: must be the step of one of its walks");
      check.median = static_cast<std::size_t>(median - check.walks.begin());
      c.reference = std::move(check);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path + ": not a complete champion file: " + io::describeJsonError(e));
  }
  const RobotModel model = buildRobotModel(c.setup.robot, path);
  GenomeFile genome;
  genome.method = c.setup.method;
  genome.pattern = c.setup.pattern;
  if (!j.contains("genes") || !j.at("genes").is_object())
    throw InputError(path + ": genes: missing (an object of the genome's genes by name)");
  for (const auto& item : j.at("genes").items()) {
    if (!item.value().is_number()) throw InputError(path + ": genes." + item.key() + ": must be a number");
    genome.genes.emplace_back(item.key(), item.value().get<double>());
  }
  c.genes = genesInLayout(genome, genomeLayout(c.setup.method, c.setup.pattern, model, c.setup.params), path);
  return c;
}

}  // namespace

ChampionFile readChampionFile(const std::string& path) {
  return championFromJson(io::readJsonFile(path), path);
}

ChampionFile parseChampionFile(const std::string& text, const std::string& source) {
  return championFromJson(io::parseJson(text, source), source);
}

RobotSpec championRobot(const ChampionFile& champion) {
  const WalkSetup& s = champion.setup;
  const RobotModel model = buildRobotModel(s.robot, s.robotSource);
  return expressGenome(s.method, s.pattern, model, s.params, champion.genes).robot(model).spec();
}

}  // namespace leggen

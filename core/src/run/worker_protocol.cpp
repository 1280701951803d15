#include "run/worker_protocol.h"

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include "io/json_archive.h"
#include "leggen/common/error.h"

namespace leggen::run {

using io::Json;

std::string encodeSetup(const WalkSetup& setup) {
  Json j;
  j["robot"] = Json::parse(robotToJsonText(setup.robot));
  j["robot_source"] = setup.robotSource;
  j["params"] = Json::parse(paramsToJsonText(setup.params));
  j["method"] = toString(setup.method);
  j["pattern"] = toString(setup.pattern);
  // A flat world is left out: the setup line is then what it was before worlds existed.
  if (!isDefaultWorld(setup.world)) j["world"] = Json::parse(worldToJsonText(setup.world));
  if (setup.trial) {
    Json kinds = Json::array();
    for (int k = 0; k < kPerturbationKinds; ++k)
      if (setup.trial->kinds & (1u << k)) kinds.push_back(toString(static_cast<PerturbationKind>(k)));
    j["trial"] = {{"index", setup.trial->index}, {"kinds", kinds}};
  }
  return j.dump() + "\n";
}

WalkSetup decodeSetup(const std::string& line) {
  const Json j = io::parseJson(line, "worker setup");
  WalkSetup setup;
  try {
    setup.robotSource = j.value("robot_source", std::string("worker setup"));
    setup.robot = parseRobot(j.at("robot").dump(), setup.robotSource).spec();
    setup.params = parseParams(j.at("params").dump(), setup.robotSource + " (parameters)");
    setup.method = parseGaitMethod(j.at("method").get<std::string>());
    setup.pattern = parseGaitPattern(j.at("pattern").get<std::string>());
    if (j.contains("world")) setup.world = parseWorld(j.at("world").dump(), setup.robotSource + " (world)");
    if (j.contains("trial")) {
      PerturbationTrial trial;
      trial.index = j.at("trial").at("index").get<int>();
      trial.kinds = 0;
      for (const Json& kind : j.at("trial").at("kinds"))
        trial.kinds |= kindBit(perturbationKindNamed(kind.get<std::string>()));
      setup.trial = trial;
    }
  } catch (const Json::exception& e) {
    // A key missing or of the wrong type (nlohmann/json's own exceptions).
    throw InputError(std::string("worker setup: not a complete setup: ") + io::describeJsonError(e));
  }
  return setup;
}

std::string encodeSetup(const WalkSetup& setup, std::size_t id) {
  if (id == 0) return encodeSetup(setup);
  std::string line = encodeSetup(setup);
  line.pop_back();  // the newline, then the closing brace: the id goes last
  line.pop_back();
  return line + ",\"setup_id\":" + std::to_string(id) + "}\n";
}

std::size_t setupIdOf(const std::string& line) {
  // The id is the last key when there is one: look there before parsing anything.
  const auto at = line.rfind("\"setup_id\":");
  if (at == std::string::npos) return 0;
  std::size_t id = 0, digits = 0;
  for (std::size_t i = at + 11; i < line.size() && line[i] >= '0' && line[i] <= '9'; ++i, ++digits)
    id = id * 10 + static_cast<std::size_t>(line[i] - '0');
  if (digits == 0 || digits > 12) throw std::runtime_error("not a setup id: " + line.substr(at, 40));
  return id;
}

// Every setup holds a robot; a job holds numbers only.
bool isJobLine(const std::string& line) { return line.find("\"robot\"") == std::string::npos; }

std::string encodeJob(const std::vector<double>& genes) {
  Json j;
  j["genes"] = genes;
  return j.dump() + "\n";
}

std::string encodeJob(const std::vector<double>& genes, std::size_t setupId) {
  std::string line = encodeJob(genes);
  if (setupId == 0) return line;
  line.pop_back();
  line.pop_back();
  return line + ",\"setup_id\":" + std::to_string(setupId) + "}\n";
}

std::vector<double> decodeJob(const std::string& line) {
  const Json j = Json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("genes") || !j.at("genes").is_array())
    throw std::runtime_error("not a walk job: " + line.substr(0, 200));
  std::vector<double> genes;
  for (const Json& gene : j.at("genes")) {
    if (!gene.is_number())
      throw std::runtime_error("not a walk job (a gene that is not a number): " + gene.dump());
    genes.push_back(gene.get<double>());
  }
  return genes;
}

std::string encodeResult(const WalkResult& r) {
  Json j;
  j["outcome"] = toString(r.outcome);
  j["reason"] = r.reason;
  j["distance"] = r.distance;
  j["instability"] = r.instability;
  j["contacts"] = r.contacts;
  j["fitness"] = r.fitness;
  j["simulated_time"] = r.simulatedTime;
  j["samples"] = r.samples;
  return j.dump() + "\n";
}

WalkResult decodeResult(const std::string& line) {
  const Json j = Json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("fitness") || !j["fitness"].is_number())
    throw std::runtime_error("not a walk result: " + line.substr(0, 200));
  WalkResult r;
  try {
    const std::string outcome = j.at("outcome").get<std::string>();
    bool known = false;
    for (WalkOutcome o :
         {WalkOutcome::Completed, WalkOutcome::Fell, WalkOutcome::BlewUp, WalkOutcome::Crashed})
      if (outcome == toString(o)) {
        r.outcome = o;
        known = true;
      }
    if (!known) throw std::runtime_error("not a walk result: unknown outcome " + j.at("outcome").dump());
    r.reason = j.at("reason").get<std::string>();
    for (auto [key, value] : {std::pair{"distance", &r.distance},
                              {"instability", &r.instability},
                              {"contacts", &r.contacts},
                              {"fitness", &r.fitness},
                              {"simulated_time", &r.simulatedTime}}) {
      if (!j.at(key).is_number())
        throw std::runtime_error(std::string("not a walk result: ") + key + " is not a number");
      *value = j.at(key).get<double>();
    }
    // A count: a whole number a long holds (a double beyond it would not convert).
    const Json& samples = j.at("samples");
    if (!samples.is_number_integer() ||
        (samples.is_number_unsigned() && samples.get<std::uint64_t>() > std::numeric_limits<long>::max()))
      throw std::runtime_error("not a walk result: samples is not a whole number: " + samples.dump());
    r.samples = samples.get<long>();
  } catch (const Json::exception& e) {
    // A key missing or of the wrong type (nlohmann/json's own exceptions).
    throw std::runtime_error(std::string("not a walk result: ") + e.what());
  }
  return r;
}

WalkResult crashedWalk(const std::string& reason, double failureFitness) {
  WalkResult r;
  r.outcome = WalkOutcome::Crashed;
  r.reason = reason;
  r.fitness = failureFitness;
  return r;
}

}  // namespace leggen::run

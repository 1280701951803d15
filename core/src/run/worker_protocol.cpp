#include "run/worker_protocol.h"

#include <stdexcept>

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
  return j.dump() + "\n";
}

WalkSetup decodeSetup(const std::string& line) {
  const Json j = io::parseJson(line, "worker setup");
  WalkSetup setup;
  setup.robotSource = j.value("robot_source", std::string("worker setup"));
  setup.robot = parseRobot(j.at("robot").dump(), setup.robotSource).spec();
  setup.params = parseParams(j.at("params").dump(), setup.robotSource + " (parameters)");
  setup.method = parseGaitMethod(j.at("method").get<std::string>());
  setup.pattern = parseGaitPattern(j.at("pattern").get<std::string>());
  return setup;
}

std::string encodeJob(const std::vector<double>& genes) {
  Json j;
  j["genes"] = genes;
  return j.dump() + "\n";
}

std::vector<double> decodeJob(const std::string& line) {
  return Json::parse(line).at("genes").get<std::vector<double>>();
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
  const std::string outcome = j.at("outcome").get<std::string>();
  for (WalkOutcome o : {WalkOutcome::Completed, WalkOutcome::Fell, WalkOutcome::BlewUp, WalkOutcome::Crashed})
    if (outcome == toString(o)) r.outcome = o;
  r.reason = j.at("reason").get<std::string>();
  r.distance = j.at("distance").get<double>();
  r.instability = j.at("instability").get<double>();
  r.contacts = j.at("contacts").get<double>();
  r.fitness = j.at("fitness").get<double>();
  r.simulatedTime = j.at("simulated_time").get<double>();
  r.samples = j.at("samples").get<long>();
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

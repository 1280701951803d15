#include "leggen/control/genome_file.h"

#include <map>

#include "io/json_archive.h"
#include "leggen/common/error.h"

namespace leggen {
namespace {

constexpr const char* kGenomeSchema = "leggen.genome/1";

GenomeFile genomeFromJson(const io::Json& json, const std::string& source) {
  std::vector<InputProblem> problems;
  io::JsonReader reader(json, source, "", problems);
  GenomeFile file;
  std::string schema = kGenomeSchema, method = "angles", pattern = "trot";
  reader.field("schema", schema, io::Need::Optional);
  if (schema != kGenomeSchema)
    reader.problem("schema", std::string("must be \"") + kGenomeSchema + "\", got \"" + schema + "\"");
  reader.field("robot", file.robot, io::Need::Optional);
  reader.field("method", method, io::Need::Required);
  reader.field("pattern", pattern, io::Need::Optional);
  try {
    file.method = parseGaitMethod(method, source + ": method");
    file.pattern = parseGaitPattern(pattern, source + ": pattern");
  } catch (const InputError& e) {
    problems.insert(problems.end(), e.details().begin(), e.details().end());
  }
  if (reader.has("genes")) {
    const io::Json& genes = json.at("genes");
    if (!genes.is_object()) {
      reader.problem("genes", "must be an object of gene name to value");
    } else {
      for (const auto& item : genes.items()) {
        double value = 0.0;
        io::JsonReader one(genes, source, "genes", problems);
        one.field(item.key().c_str(), value, io::Need::Required, io::Rule{});
        file.genes.emplace_back(item.key(), value);
      }
    }
  } else {
    reader.problem("genes", "missing required field");
  }
  reader.finish();
  if (!problems.empty()) throw InputError(std::move(problems));
  return file;
}

}  // namespace

GenomeFile readGenomeFile(const std::string& path) { return genomeFromJson(io::readJsonFile(path), path); }

GenomeFile parseGenomeFile(const std::string& text, const std::string& source) {
  return genomeFromJson(io::parseJson(text, source), source);
}

std::vector<double> genesInLayout(const GenomeFile& file, const GenomeLayout& layout,
                                  const std::string& source) {
  std::map<std::string, double> byName(file.genes.begin(), file.genes.end());
  std::vector<InputProblem> problems;
  std::vector<double> genes;
  for (const GeneInfo& g : layout) {
    const auto it = byName.find(g.name);
    if (it == byName.end()) {
      problems.push_back({source, "genes." + g.name,
                          "missing (the " + toString(file.method) + " genome of this robot has " +
                              std::to_string(layout.size()) + " genes)"});
      continue;
    }
    if (!(it->second >= g.lo && it->second <= g.hi))
      problems.push_back({source, "genes." + g.name,
                          "must be " + io::describeRule(io::within(g.lo, g.hi, g.unit.c_str())) + ", got " +
                              io::formatNumber(it->second)});
    genes.push_back(it->second);
    byName.erase(it);
  }
  for (const auto& [name, value] : byName)
    problems.push_back({source, "genes." + name, "not a gene of this robot and method"});
  if (!problems.empty()) throw InputError(std::move(problems));
  return genes;
}

std::string genomeToJsonText(const std::string& robot, GaitMethod method, GaitPattern pattern,
                             const GenomeLayout& layout, const std::vector<double>& genes) {
  io::Json out;
  out["schema"] = kGenomeSchema;
  out["robot"] = robot;
  out["method"] = toString(method);
  out["pattern"] = toString(pattern);
  io::Json g = io::Json::object();
  for (std::size_t i = 0; i < layout.size() && i < genes.size(); ++i) g[layout[i].name] = genes[i];
  out["genes"] = std::move(g);
  return io::dumpJson(out);
}

std::vector<double> randomGenome(const GenomeLayout& layout, Rng& rng) {
  std::vector<double> genes;
  genes.reserve(layout.size());
  for (const GeneInfo& g : layout) genes.push_back(rng.uniform(g.lo, g.hi));
  return genes;
}

}  // namespace leggen

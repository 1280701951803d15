#include "leggen/run/batch_report.h"

#include "leggen/run/tradeoff.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "io/json_archive.h"
#include "leggen/common/error.h"
#include "leggen/robot/robot_design.h"
#include "leggen/robot/robot_model.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/design_history.h"
#include "leggen/run/reference_check.h"
#include "leggen/run/run_folder.h"
#include "leggen/stats/descriptive.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using io::Json;

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string meanSd(const std::vector<double>& v, const char* pattern = "%.3f") {
  if (v.empty()) return "–";
  return format(pattern, mean(v)) + " ± " + format(pattern, sampleStdDev(v));
}

std::string formatP(double p) { return p < 0.0001 ? "< 0.0001" : format("%.4f", p); }

// The tables of `families`, one per family, appended to `md`.
void comparisonTables(std::string& md, const std::vector<ComparisonFamily>& families);

}  // namespace

std::vector<double> ExperimentRecord::values(double RunRecord::*figure) const {
  std::vector<double> out;
  for (const RunRecord& r : runs) out.push_back(r.*figure);
  return out;
}

std::vector<double> ExperimentRecord::checkedValues(double RunRecord::*figure) const {
  std::vector<double> out;
  for (const RunRecord& r : runs)
    if (r.checked) out.push_back(r.*figure);
  return out;
}

bool hasReferenceChecks(const BatchReport& report) {
  for (const ExperimentRecord& e : report.experiments)
    for (const RunRecord& r : e.runs)
      if (r.checked) return true;
  return false;
}

BatchReport readBatchReport(const std::string& dir) {
  const std::string batchFile = (fs::path(dir) / "batch.json").string();
  if (!fs::exists(batchFile)) throw InputError(dir + ": not a batch folder (no batch.json)");
  const Json batch = io::readJsonFile(batchFile);
  BatchReport report{dir, {}};
  try {
    const auto seeds = batch.at("seeds").get<std::vector<std::uint64_t>>();
    for (const Json& e : batch.at("experiments")) {
      ExperimentRecord x;
      x.label = e.at("label").get<std::string>();
      x.method = e.at("method").get<std::string>();
      x.pattern = e.at("pattern").get<std::string>();
      x.robot = fs::path(e.at("robot").get<std::string>()).stem().string();
      x.plannedRuns = static_cast<int>(seeds.size());
      for (std::uint64_t seed : seeds) {
        const fs::path runDir = fs::path(dir) / x.label / ("seed-" + std::to_string(seed));
        if (!fs::exists(runDir / run_files::kChampion)) continue;
        const ChampionFile champion = readChampionFile((runDir / run_files::kChampion).string());
        x.robot = champion.setup.robot.name;
        const WalkResult& f = champion.figures;
        std::vector<GenerationStats> log;
        // (A published run keeps config.json and champion.json only: no generation log.)
        if (fs::exists(runDir / run_files::kGenerations))
          for (const GenerationRow& row : readGenerationLog(runDir.string())) log.push_back(row.stats);
        RunRecord r{seed,       runDir.string(), readRunFolderInfo(runDir.string()).finished,
                    f.fitness,  f.distance,      f.instability,
                    f.contacts, std::move(log)};
        if (champion.reference) {
          const ReferenceWalk& ref = champion.reference->reference();
          r.checked = true;
          r.referenceFitness = ref.result.fitness;
          r.referenceDistance = ref.result.distance;
          r.referenceTimeStep = ref.timeStep;
          r.referenceGap = leggen::referenceGap(r.distance, r.referenceDistance);
        }
        const std::vector<DesignRange> ranges = orderedDesignRanges(champion.setup.robot);
        if (!ranges.empty()) {
          // (championRobot first: it refuses a genome that does not fit the robot.)
          r.designedMass = buildRobotModel(championRobot(champion), runDir.string()).totalMass();
          for (std::size_t i = 0; i < ranges.size(); ++i)
            r.design.emplace_back(ranges[i].dimension, champion.genes[i]);
        }
        if (fs::exists(runDir / run_files::kIndividuals)) {
          const std::vector<WalkRow> log = readWalkLog(runDir.string());
          std::vector<WalkResult> walks;
          for (const WalkRow& w : log) walks.push_back(w.walk);
          r.rule = tradeoffRule(champion.setup);
          r.hasFront = true;
          for (std::size_t i : tradeoffFront(walks, r.rule)) r.front.push_back(log[i]);
          r.frontSize = static_cast<double>(r.front.size());
          r.frontHypervolume = tradeoffHypervolume(walks, r.rule);
          r.designHistory = championDesignByGeneration(log, ranges.size());
        }
        x.runs.push_back(std::move(r));
      }
      report.experiments.push_back(std::move(x));
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(batchFile + ": damaged batch folder: " + io::describeJsonError(e));
  }
  return report;
}

std::vector<ComparisonFamily> compareExperiments(
    const BatchReport& report, const std::vector<std::pair<std::string, std::string>>& named) {
  // Only finished runs: an unfinished run's champion is the best so far, not its result.
  auto finishedF = [](const ExperimentRecord& e) {
    std::vector<double> f;
    for (const RunRecord& r : e.runs)
      if (r.finished) f.push_back(r.fitness);
    return f;
  };
  auto compare = [&](const ExperimentRecord& a, const ExperimentRecord& b) {
    return compareGroups(a.label, finishedF(a), b.label, finishedF(b));
  };
  std::vector<const ExperimentRecord*> usable;
  for (const ExperimentRecord& e : report.experiments)
    if (finishedF(e).size() >= 2) usable.push_back(&e);
  // Families: methods within each robot, robots within each method (in order of appearance).
  std::vector<ComparisonFamily> families;
  std::map<std::string, std::size_t> familyIndex;
  auto familyFor = [&](const std::string& name) -> ComparisonFamily& {
    const auto [it, added] = familyIndex.emplace(name, families.size());
    if (added) families.push_back({name, {}});
    return families[it->second];
  };
  for (std::size_t i = 0; i < usable.size(); ++i)
    for (std::size_t j = i + 1; j < usable.size(); ++j) {
      const ExperimentRecord& a = *usable[i];
      const ExperimentRecord& b = *usable[j];
      if (a.robot == b.robot && a.method != b.method)
        familyFor("methods within " + a.robot).comparisons.push_back(compare(a, b));
      if (a.method == b.method && a.robot != b.robot)
        familyFor("robots within " + a.method).comparisons.push_back(compare(a, b));
    }
  if (!named.empty()) {
    ComparisonFamily& chosen = familyFor("chosen pairs");
    for (const auto& [first, second] : named) {
      const ExperimentRecord* a = nullptr;
      const ExperimentRecord* b = nullptr;
      for (const ExperimentRecord* e : usable) {
        if (e->label == first) a = e;
        if (e->label == second) b = e;
      }
      if (!a || !b)
        throw InputError("--compare " + first + ":" + second + ": " + (!a ? first : second) +
                         " is not an experiment of this batch with at least 2 finished runs");
      chosen.comparisons.push_back(compare(*a, *b));
    }
  }
  for (ComparisonFamily& f : families) adjustHolm(f.comparisons);
  return families;
}

std::vector<ComparisonFamily> compareFrontHypervolumes(
    const BatchReport& report, const std::vector<std::pair<std::string, std::string>>& named) {
  auto finishedHypervolumes = [](const ExperimentRecord& e) {
    std::vector<double> v;
    for (const RunRecord& r : e.runs)
      if (r.finished && r.hasFront) v.push_back(r.frontHypervolume);
    return v;
  };
  ComparisonFamily family{"front hypervolume", {}};
  for (const auto& [first, second] : named) {
    const ExperimentRecord* a = nullptr;
    const ExperimentRecord* b = nullptr;
    for (const ExperimentRecord& e : report.experiments) {
      if (e.label == first && finishedHypervolumes(e).size() >= 2) a = &e;
      if (e.label == second && finishedHypervolumes(e).size() >= 2) b = &e;
    }
    if (!a || !b)
      throw InputError("--compare " + first + ":" + second + ": " + (!a ? first : second) +
                       " is not an experiment of this batch with at least 2 finished runs with walk logs");
    family.comparisons.push_back(
        compareGroups(a->label, finishedHypervolumes(*a), b->label, finishedHypervolumes(*b)));
  }
  if (family.comparisons.empty()) return {};
  adjustHolm(family.comparisons);
  return {family};
}

std::string summaryCsv(const BatchReport& report) {
  std::string csv =
      "label,robot,method,pattern,runs,F_mean,F_sd,D_mean,D_sd,G_mean,G_sd,B_mean,B_sd,"
      "checked,Fref_mean,Fref_sd,Dref_mean,Dref_sd,gap_median,gap_max\n";
  for (const ExperimentRecord& e : report.experiments) {
    csv += e.label + "," + e.robot + "," + e.method + "," + e.pattern + "," + std::to_string(e.runs.size());
    for (double RunRecord::*f :
         {&RunRecord::fitness, &RunRecord::distance, &RunRecord::instability, &RunRecord::contacts}) {
      const std::vector<double> v = e.values(f);
      csv += "," + (v.empty() ? std::string() : format("%.17g", mean(v)));
      csv += "," + (v.empty() ? std::string() : format("%.17g", sampleStdDev(v)));
    }
    const std::vector<double> gaps = e.checkedValues(&RunRecord::referenceGap);
    csv += "," + std::to_string(gaps.size());
    for (double RunRecord::*f : {&RunRecord::referenceFitness, &RunRecord::referenceDistance}) {
      const std::vector<double> v = e.checkedValues(f);
      csv += "," + (v.empty() ? std::string() : format("%.17g", mean(v)));
      csv += "," + (v.empty() ? std::string() : format("%.17g", sampleStdDev(v)));
    }
    csv += "," + (gaps.empty() ? std::string() : format("%.17g", median(gaps)));
    csv += "," + (gaps.empty() ? std::string() : format("%.17g", maximum(gaps)));
    csv += "\n";
  }
  return csv;
}

namespace {

// Every design dimension of the batch's runs, in the order the experiments first name them.
std::vector<std::string> designColumns(const BatchReport& report) {
  std::vector<std::string> keys;
  for (const ExperimentRecord& e : report.experiments)
    for (const RunRecord& r : e.runs)
      for (const auto& [key, value] : r.design)
        if (std::ranges::find(keys, key) == keys.end()) keys.push_back(key);
  return keys;
}

// The run's value of dimension `key`, if its robot has that range.
std::optional<double> designValue(const RunRecord& r, const std::string& key) {
  for (const auto& [k, value] : r.design)
    if (k == key) return value;
  return std::nullopt;
}

}  // namespace

std::string designsCsv(const BatchReport& report) {
  const std::vector<std::string> keys = designColumns(report);
  if (keys.empty()) return {};
  std::string csv = "experiment,seed,fitness,distance,instability,contacts";
  for (const std::string& key : keys) csv += "," + key;
  csv += ",mass\n";
  for (const ExperimentRecord& e : report.experiments)
    for (const RunRecord& r : e.runs) {
      if (r.design.empty()) continue;
      csv += e.label + "," + std::to_string(r.seed);
      for (double v : {r.fitness, r.distance, r.instability, r.contacts}) csv += "," + format("%.17g", v);
      for (const std::string& key : keys) {
        const std::optional<double> v = designValue(r, key);
        csv += "," + (v ? format("%.17g", *v) : std::string());
      }
      csv += "," + format("%.17g", r.designedMass) + "\n";
    }
  return csv;
}

std::string summaryMarkdown(const BatchReport& report, const std::vector<ComparisonFamily>& families,
                            const std::vector<ComparisonFamily>& frontFamilies) {
  std::string md = "# Batch " + report.dir + "\n\n";
  md += "Champions of every run (mean ± sample standard deviation over the runs).\n\n";
  md += "| Exp | Robot | Method | Gait | Runs | F | D (m) | G (rad/s) | B |\n";
  md += "|---|---|---|---|---|---|---|---|---|\n";
  for (const ExperimentRecord& e : report.experiments) {
    std::string runs = std::to_string(e.runs.size());
    if (static_cast<int>(e.runs.size()) < e.plannedRuns) runs += " of " + std::to_string(e.plannedRuns);
    md += "| " + e.label + " | " + e.robot + " | " + e.method + " | " + e.pattern + " | " + runs + " | " +
          meanSd(e.values(&RunRecord::fitness)) + " | " + meanSd(e.values(&RunRecord::distance)) + " | " +
          meanSd(e.values(&RunRecord::instability)) + " | " + meanSd(e.values(&RunRecord::contacts), "%.2f") +
          " |\n";
  }
  if (hasReferenceChecks(report)) {
    md +=
        "\n## At the reference steps\n\nEach champion walked again at finer time steps (the walk "
        "of median distance; docs/physics.md), beside its evolved figures; gap = |D_ref / D − 1|.\n\n";
    md += "| Exp | Checked | F | F_ref | D (m) | D_ref (m) | gap median | gap max |\n";
    md += "|---|---|---|---|---|---|---|---|\n";
    for (const ExperimentRecord& e : report.experiments) {
      const std::vector<double> gaps = e.checkedValues(&RunRecord::referenceGap);
      if (gaps.empty()) continue;
      md += "| " + e.label + " | " + std::to_string(gaps.size()) + " | " +
            meanSd(e.checkedValues(&RunRecord::fitness)) + " | " +
            meanSd(e.checkedValues(&RunRecord::referenceFitness)) + " | " +
            meanSd(e.checkedValues(&RunRecord::distance)) + " | " +
            meanSd(e.checkedValues(&RunRecord::referenceDistance)) + " | " +
            format("%.1f %%", 100.0 * median(gaps)) + " | " + format("%.1f %%", 100.0 * maximum(gaps)) +
            " |\n";
    }
  }
  md +=
      "\n## Comparisons of F\n\nTwo-sided Mann–Whitney U test (exact p without ties and up to 50 "
      "runs per side, otherwise the normal approximation with tie and continuity corrections); "
      "p adjusted by Holm's method within each family. Effect sizes: A = P(F of the first > F of "
      "the second) + ½ P(tie), and the rank-biserial correlation r = 2A − 1.\n";
  comparisonTables(md, families);
  bool anyFront = false;
  for (const ExperimentRecord& e : report.experiments)
    for (const RunRecord& r : e.runs) anyFront |= r.hasFront;
  if (anyFront) {
    md +=
        "\n## Speed–stability fronts\n\nPer run, the front of all its walks (distance against "
        "instability, the walks that completed on about half their legs; docs/params-file.md, "
        "`tradeoff`) and the area it dominates up to the reference point (mean ± sd over the runs).\n\n";
    md += "| Exp | Runs | front walks | hypervolume (m·rad/s) | median |\n|---|---|---|---|---|\n";
    for (const ExperimentRecord& e : report.experiments) {
      std::vector<double> size, volume;
      for (const RunRecord& r : e.runs)
        if (r.hasFront) size.push_back(r.frontSize), volume.push_back(r.frontHypervolume);
      if (volume.empty()) continue;
      md += "| " + e.label + " | " + std::to_string(volume.size()) + " | " + meanSd(size, "%.1f") + " | " +
            meanSd(volume) + " | " + format("%.3f", median(volume)) + " |\n";
    }
    if (!frontFamilies.empty()) {
      md +=
          "\n## Comparisons of the front hypervolume\n\nThe same test as for F, on the runs' hypervolumes.\n";
      comparisonTables(md, frontFamilies);
    }
  }
  if (const std::vector<std::string> keys = designColumns(report); !keys.empty()) {
    md +=
        "\n## Champions' designs\n\nThe co-design runs' champions (designs.csv has each): median [min, max] "
        "over the runs of every design dimension (m; N·m and rad/s for the motors) and of the robot's "
        "mass.\n\n";
    md += "| Exp | Runs |";
    for (const std::string& key : keys) md += " " + key + " |";
    md += " mass (kg) |\n|---|---|";
    for (std::size_t i = 0; i <= keys.size(); ++i) md += "---|";
    md += "\n";
    const auto spread = [](const std::vector<double>& v) {
      return v.empty() ? std::string()
                       : format("%.3f", median(v)) + " [" + format("%.3f", minimum(v)) + ", " +
                             format("%.3f", maximum(v)) + "]";
    };
    for (const ExperimentRecord& e : report.experiments) {
      std::vector<double> masses;
      for (const RunRecord& r : e.runs)
        if (!r.design.empty()) masses.push_back(r.designedMass);
      if (masses.empty()) continue;
      md += "| " + e.label + " | " + std::to_string(masses.size()) + " |";
      for (const std::string& key : keys) {
        std::vector<double> values;
        for (const RunRecord& r : e.runs)
          if (const std::optional<double> v = designValue(r, key)) values.push_back(*v);
        md += " " + spread(values) + " |";
      }
      md += " " + spread(masses) + " |\n";
    }
  }
  return md;
}

namespace {

void comparisonTables(std::string& md, const std::vector<ComparisonFamily>& families) {
  for (const ComparisonFamily& f : families) {
    md += "\n### " + f.name + "\n\n| first | second | n | U | p | p (Holm) | A | r | larger median |\n";
    md += "|---|---|---|---|---|---|---|---|---|\n";
    for (const PairwiseComparison& c : f.comparisons) {
      md += "| " + c.name1 + " | " + c.name2 + " | " + std::to_string(c.test.n1) + "+" +
            std::to_string(c.test.n2) + " | " + format("%g", c.test.u) + " | " + formatP(c.test.p) +
            (c.test.method == MannWhitneyMethod::Exact ? " (exact)" : "") + " | " + formatP(c.pAdjusted) +
            " | " + format("%.2f", c.test.probabilityOfSuperiority) + " | " +
            format("%+.2f", c.test.rankBiserial) + " | " + std::string(largerGroupName(c)) + " |\n";
    }
  }
}

}  // namespace

}  // namespace leggen

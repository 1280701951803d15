#include "leggen/run/robustness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <optional>

#include "leggen/common/error.h"
#include "leggen/run/batch_report.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/walk_pool.h"
#include "leggen/stats/descriptive.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;

std::string number(double v) {
  if (std::isnan(v)) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// A text field of a CSV row: quoted when it holds a comma, a quote or a line break.
std::string text(const std::string& field) {
  if (field.find_first_of(",\"\n") == std::string::npos) return field;
  std::string quoted = "\"";
  for (char c : field) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

RobustnessSubject subjectOf(const std::string& championPath, const std::string& name,
                            const std::string& label) {
  ChampionFile c = readChampionFile(championPath);
  RobustnessSubject s;
  s.name = name;
  s.label = label.empty() ? c.setup.robot.name + " " + toString(c.setup.method) : label;
  s.setup = std::move(c.setup);
  s.genes = std::move(c.genes);
  return s;
}

// Which kind a group is (none for nominal and all).
std::optional<PerturbationKind> kindOf(const std::string& group) {
  if (group == kNominalGroup || group == kAllKindsGroup) return std::nullopt;
  return perturbationKindNamed(group);
}

PerturbationKinds kindsOf(const std::string& group) {
  if (group == kNominalGroup) return 0;
  if (group == kAllKindsGroup) return kAllPerturbationKinds;
  return kindBit(*kindOf(group));
}

Spread spreadOf(std::vector<double> v, bool lowIsWorst) {
  Spread s;
  s.median = median(v);
  s.q1 = quantile(v, 0.25);
  s.q3 = quantile(v, 0.75);
  s.worst = lowIsWorst ? minimum(v) : maximum(v);
  return s;
}

RobustnessSummary summaryOf(const std::string& name, const std::string& label, const std::string& group,
                            const std::vector<const RobustnessWalk*>& walks, int legs) {
  RobustnessSummary s;
  s.name = name;
  s.label = label;
  s.group = group;
  std::vector<double> d, g, b, f;
  double farthest = -1.0;
  for (const RobustnessWalk* w : walks) {
    d.push_back(w->result.distance);
    g.push_back(w->result.instability);
    b.push_back(w->result.contacts);
    f.push_back(w->result.fitness);
    if (w->result.outcome == WalkOutcome::Fell) s.fallRate += 1.0;
    if (w->result.outcome == WalkOutcome::BlewUp) ++s.blewUp;
    const double off = std::abs(w->result.contacts - legs / 2.0);
    if (off > farthest) {
      farthest = off;
      s.contacts.worst = w->result.contacts;
    }
  }
  s.walks = static_cast<int>(walks.size());
  s.fallRate /= std::max(1, s.walks);
  s.distance = spreadOf(d, true);
  s.instability = spreadOf(g, false);
  const double worstContacts = s.contacts.worst;
  s.contacts = spreadOf(b, true);
  s.contacts.worst = worstContacts;
  s.fitness = spreadOf(f, true);
  return s;
}

}  // namespace

std::vector<RobustnessSubject> robustnessSubjects(const std::string& path) {
  if (fs::is_regular_file(path)) return {subjectOf(path, path, "")};
  if (fs::is_regular_file(fs::path(path) / "champion.json"))
    return {subjectOf((fs::path(path) / "champion.json").string(), path, "")};
  if (fs::is_regular_file(fs::path(path) / "batch.json")) {
    std::vector<RobustnessSubject> subjects;
    for (const ExperimentRecord& e : readBatchReport(path).experiments)
      for (const RunRecord& r : e.runs) {
        const fs::path champion = fs::path(r.dir) / "champion.json";
        if (fs::is_regular_file(champion)) subjects.push_back(subjectOf(champion.string(), r.dir, e.label));
      }
    if (subjects.empty()) throw InputError(path + ": the batch has no run with a champion yet");
    return subjects;
  }
  throw InputError(path +
                   ": not a champion file, a run folder (champion.json) or a batch folder (batch.json)");
}

std::vector<std::string> robustnessGroups(const WorldSpec& world) {
  std::vector<std::string> groups{kNominalGroup};
  for (int k = 0; k < kPerturbationKinds; ++k)
    if (varies(world.perturbations, static_cast<PerturbationKind>(k)))
      groups.push_back(toString(static_cast<PerturbationKind>(k)));
  groups.push_back(kAllKindsGroup);
  return groups;
}

std::vector<RobustnessWalk> runRobustness(const std::vector<RobustnessSubject>& subjects,
                                          const RobustnessRequest& request, WalkPool& pool,
                                          const std::function<void(std::size_t, std::size_t)>& progress) {
  if (!variesAnything(request.world.perturbations))
    throw InputError("the world \"" + request.world.name +
                     "\" has no perturbation set that varies anything: nothing to measure robustness on");
  if (request.trials < 1) throw InputError("--trials must be at least 1");
  std::vector<RobustnessWalk> walks;
  for (std::size_t s = 0; s < subjects.size(); ++s) {
    for (const std::string& group : robustnessGroups(request.world)) {
      const int trials = group == kNominalGroup ? 1 : request.trials;
      for (int t = 0; t < trials; ++t) {
        RobustnessWalk w{s, group, t, std::numeric_limits<double>::quiet_NaN(), {}};
        if (const auto kind = kindOf(group))
          w.size = drawPerturbation(request.world.perturbations, trialSeed(t), kindBit(*kind)).size(*kind);
        WalkSetup setup = subjects[s].setup;
        setup.world = request.world;
        setup.trial = PerturbationTrial{t, kindsOf(group)};
        pool.submit({walks.size(), pool.addSetup(setup), subjects[s].genes,
                     subjects[s].name + " " + group + " trial " + std::to_string(t)});
        walks.push_back(std::move(w));
      }
    }
  }
  for (std::size_t done = 1; done <= walks.size(); ++done) {
    FinishedWalk f = pool.next();
    walks[f.ticket].result = std::move(f.result);
    if (progress) progress(done, walks.size());
  }
  return walks;
}

std::vector<RobustnessSummary> summarizeRobustness(const std::vector<RobustnessSubject>& subjects,
                                                   const std::vector<RobustnessWalk>& walks) {
  std::vector<RobustnessSummary> out;
  std::vector<std::string> groups, labels;
  std::map<std::pair<std::size_t, std::string>, std::vector<const RobustnessWalk*>> bySubject;
  std::map<std::pair<std::string, std::string>, std::vector<const RobustnessWalk*>> byLabel;
  for (const RobustnessWalk& w : walks) {
    if (std::find(groups.begin(), groups.end(), w.group) == groups.end()) groups.push_back(w.group);
    const std::string& label = subjects.at(w.subject).label;
    if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
    bySubject[{w.subject, w.group}].push_back(&w);
    byLabel[{label, w.group}].push_back(&w);
  }
  for (std::size_t s = 0; s < subjects.size(); ++s)
    for (const std::string& g : groups)
      if (const auto it = bySubject.find({s, g}); it != bySubject.end())
        out.push_back(summaryOf(subjects[s].name, subjects[s].label, g, it->second,
                                subjects[s].setup.robot.legs.count));
  // Pooled rows only say more than the subjects' own when a label has several subjects.
  for (const std::string& label : labels) {
    const auto members = std::count_if(subjects.begin(), subjects.end(),
                                       [&](const RobustnessSubject& s) { return s.label == label; });
    if (members < 2) continue;
    const int legs = std::find_if(subjects.begin(), subjects.end(), [&](const RobustnessSubject& s) {
                       return s.label == label;
                     })->setup.robot.legs.count;
    for (const std::string& g : groups)
      if (const auto it = byLabel.find({label, g}); it != byLabel.end())
        out.push_back(summaryOf(label, label, g, it->second, legs));
  }
  return out;
}

std::vector<RobustnessComparison> compareRobustness(
    const std::vector<RobustnessSubject>& subjects, const std::vector<RobustnessWalk>& walks,
    const std::vector<std::pair<std::string, std::string>>& pairs) {
  // Per subject, over the worlds varying everything: mean F and the fall rate.
  std::vector<double> fitnessSum(subjects.size(), 0.0), falls(subjects.size(), 0.0),
      count(subjects.size(), 0.0);
  for (const RobustnessWalk& w : walks) {
    if (w.group != kAllKindsGroup) continue;
    fitnessSum[w.subject] += w.result.fitness;
    falls[w.subject] += w.result.outcome == WalkOutcome::Fell ? 1.0 : 0.0;
    count[w.subject] += 1.0;
  }
  auto sample = [&](const std::string& label, const std::vector<double>& sums) {
    std::vector<double> v;
    for (std::size_t s = 0; s < subjects.size(); ++s)
      if (subjects[s].label == label && count[s] > 0) v.push_back(sums[s] / count[s]);
    if (v.empty()) throw InputError("--compare: no champion labelled \"" + label + "\" was measured");
    return v;
  };
  std::vector<RobustnessComparison> out;
  std::vector<PairwiseComparison> fitnessFamily, fallFamily;
  for (const auto& [a, b] : pairs) {
    fitnessFamily.push_back(compareGroups(a, sample(a, fitnessSum), b, sample(b, fitnessSum)));
    fallFamily.push_back(compareGroups(a, sample(a, falls), b, sample(b, falls)));
  }
  adjustHolm(fitnessFamily);
  adjustHolm(fallFamily);
  for (std::size_t i = 0; i < pairs.size(); ++i) out.push_back({fitnessFamily[i], fallFamily[i]});
  return out;
}

std::string robustnessWalksCsv(const std::vector<RobustnessSubject>& subjects,
                               const std::vector<RobustnessWalk>& walks) {
  std::string csv = "champion,label,group,trial,size,outcome,distance,instability,contacts,fitness,reason\n";
  for (const RobustnessWalk& w : walks) {
    const RobustnessSubject& s = subjects.at(w.subject);
    csv += text(s.name) + "," + text(s.label) + "," + w.group + "," + std::to_string(w.trial) + "," +
           number(w.size) + "," + toString(w.result.outcome) + "," + number(w.result.distance) + "," +
           number(w.result.instability) + "," + number(w.result.contacts) + "," + number(w.result.fitness) +
           "," + text(w.result.reason) + "\n";
  }
  return csv;
}

std::string robustnessSummaryCsv(const std::vector<RobustnessSummary>& summaries) {
  std::string csv = "champion,label,group,walks,fall_rate,blew_up";
  for (const char* figure : {"distance", "instability", "contacts", "fitness"})
    for (const char* stat : {"median", "q1", "q3", "worst"}) csv += std::string(",") + figure + "_" + stat;
  csv += "\n";
  for (const RobustnessSummary& s : summaries) {
    csv += text(s.name) + "," + text(s.label) + "," + s.group + "," + std::to_string(s.walks) + "," +
           number(s.fallRate) + "," + std::to_string(s.blewUp);
    for (const Spread* v : {&s.distance, &s.instability, &s.contacts, &s.fitness})
      csv += "," + number(v->median) + "," + number(v->q1) + "," + number(v->q3) + "," + number(v->worst);
    csv += "\n";
  }
  return csv;
}

std::string robustnessComparisonsCsv(const std::vector<RobustnessComparison>& comparisons) {
  std::string csv = "figure,label1,label2,n1,n2,median1,median2,U,p,p_holm,rank_biserial\n";
  for (const RobustnessComparison& c : comparisons)
    for (const auto& [figure, p] : {std::pair{"mean_fitness", &c.fitness}, {"fall_rate", &c.fallRate}})
      csv += std::string(figure) + "," + text(p->name1) + "," + text(p->name2) + "," +
             std::to_string(p->test.n1) + "," + std::to_string(p->test.n2) + "," + number(p->median1) + "," +
             number(p->median2) + "," + number(p->test.u) + "," + number(p->test.p) + "," +
             number(p->pAdjusted) + "," + number(p->test.rankBiserial) + "\n";
  return csv;
}

namespace {

// The cells of one CSV line, quotes as `text` writes them.
std::vector<std::string> csvCells(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cells.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

double cellNumber(const std::string& cell, const std::string& where) {
  if (cell.empty()) return std::numeric_limits<double>::quiet_NaN();
  try {
    std::size_t used = 0;
    const double v = std::stod(cell, &used);
    if (used == cell.size()) return v;
  } catch (const std::exception&) {
  }
  throw InputError(where + ": not a number: '" + cell + "'");
}

}  // namespace

void readRobustnessWalks(const std::string& path, std::vector<RobustnessSubject>& subjects,
                         std::vector<RobustnessWalk>& walks) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  std::string line;
  std::getline(in, line);
  if (line.rfind("champion,label,group,trial,size,outcome,", 0) != 0)
    throw InputError(path + ": not a robustness walks.csv (its header is \"" + line + "\")");
  std::map<std::string, std::size_t> index;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> c = csvCells(line);
    if (c.size() != 11) throw InputError(where + ": expected 11 cells, got " + std::to_string(c.size()));
    auto [it, added] = index.emplace(c[0], subjects.size());
    if (added) {
      RobustnessSubject s;
      s.name = c[0];
      s.label = c[1];
      subjects.push_back(std::move(s));
    }
    RobustnessWalk w;
    w.subject = it->second;
    w.group = c[2];
    w.trial = static_cast<int>(cellNumber(c[3], where));
    w.size = cellNumber(c[4], where);
    const auto outcome = walkOutcomeNamed(c[5]);
    if (!outcome) throw InputError(where + ": unknown outcome '" + c[5] + "'");
    w.result.outcome = *outcome;
    w.result.distance = cellNumber(c[6], where);
    w.result.instability = cellNumber(c[7], where);
    w.result.contacts = cellNumber(c[8], where);
    w.result.fitness = cellNumber(c[9], where);
    w.result.reason = c[10];
    walks.push_back(std::move(w));
  }
}

std::string robustnessTable(const std::vector<RobustnessSummary>& summaries) {
  std::size_t nameWidth = 8;
  for (const RobustnessSummary& s : summaries) nameWidth = std::max(nameWidth, s.name.size());
  auto pad = [](std::string text, std::size_t width) {
    if (text.size() < width) text.append(width - text.size(), ' ');
    return text;
  };
  std::string out = pad("champion", nameWidth) + "  " + pad("group", 14) +
                    "  walks  fell   F median  F q1..q3          F worst   D median  G median\n";
  for (const RobustnessSummary& s : summaries) {
    out += pad(s.name, nameWidth) + "  " + pad(s.group, 14) + "  " + pad(std::to_string(s.walks), 5) + "  " +
           pad(std::to_string(static_cast<int>(std::lround(s.fallRate * 100))) + " %", 5) + "  " +
           pad(shortNumber(s.fitness.median), 9) + "  " +
           pad(shortNumber(s.fitness.q1) + ".." + shortNumber(s.fitness.q3), 16) + "  " +
           pad(shortNumber(s.fitness.worst), 8) + "  " + pad(shortNumber(s.distance.median), 8) + "  " +
           shortNumber(s.instability.median) + "\n";
  }
  return out;
}

}  // namespace leggen

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/qt_part.h"
#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"
#include "leggen/run/batch_report.h"
#include "leggen/run/run_folder.h"
#include "leggen/run/tradeoff.h"

namespace leggen::cli {
namespace {

namespace fs = std::filesystem;

// The figures, drawn here in leggen-render, or by leggen-render for leggen-cli.
void writeFigures(const BatchReport& report, const std::string& dir) {
  const std::string figuresDir = (fs::path(dir) / "figures").string();
  const auto& draw = qtPart().drawReportFigures;
  drawFigures(draw ? std::function([&] { return draw(report, figuresDir); }) : nullptr, figuresDir, "report",
              {dir, "--figures-only"});
}

// A double in its shortest text that reads back exactly.
std::string number(double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

// fronts.csv: per experiment, the walks on each run's speed–stability front (tradeoff.h, the
// run's own rule), and whether each is on the front of the union of those fronts (a walk on the
// union's front is on its own run's, so these rows hold the union's front too). The union keeps
// the first of equal walks, in seed order. Runs without a walk log (published) are left out.
std::string frontsCsv(const BatchReport& report) {
  std::string csv = "experiment,seed,generation,index,distance,instability,contacts,fitness,on_union_front\n";
  for (const ExperimentRecord& e : report.experiments) {
    struct FrontRow {
      std::uint64_t seed;
      WalkRow row;
    };
    std::vector<FrontRow> rows;
    std::optional<TradeoffRule> rule;  // the experiment's runs share their robot and parameters
    for (const RunRecord& r : e.runs) {
      if (!r.hasFront) continue;
      if (!rule) rule = r.rule;
      for (const WalkRow& w : r.front) rows.push_back({r.seed, w});
    }
    if (!rule) continue;
    std::vector<WalkResult> walks;
    for (const FrontRow& f : rows) walks.push_back(f.row.walk);
    std::vector<bool> onUnion(rows.size(), false);
    for (std::size_t i : tradeoffFront(walks, *rule)) onUnion[i] = true;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const WalkRow& w = rows[i].row;
      csv += e.label + "," + std::to_string(rows[i].seed) + "," + std::to_string(w.generation) + "," +
             std::to_string(w.index) + "," + number(w.walk.distance) + "," + number(w.walk.instability) +
             "," + number(w.walk.contacts) + "," + number(w.walk.fitness) + "," +
             (onUnion[i] ? "true" : "false") + "\n";
    }
  }
  return csv;
}

}  // namespace

int reportCommand(const Args& rawArgs) {
  ArgParser parser("report", "DIR [--compare A:B ...] [--no-figures]",
                   "Writes DIR/summary.csv and DIR/summary.md for a batch folder: per experiment the\n"
                   "mean and standard deviation of the champions' F, D, G and B, and Mann-Whitney\n"
                   "comparisons of F (methods within each robot, robots within each method, and the\n"
                   "pairs named with --compare) with Holm-adjusted p-values; DIR/fronts.csv, the\n"
                   "walks on each run's speed-stability front and on their union's; for co-design\n"
                   "runs, DIR/designs.csv, each champion's design and mass; and the figures in\n"
                   "DIR/figures/ (PNG and SVG), drawn without a display.");
  parser.positional("DIR", "The batch folder.");
  parser.option("compare", "A:B", "Also compare experiments A and B (labels).", true);
  parser.flag("no-figures", "Write the tables only.");
  parser.flag("figures-only", "Draw the figures only (the tables as they are).");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  const std::string dir = args.positional().at(0);
  std::vector<std::pair<std::string, std::string>> named;
  for (const std::string& pair : args.all("compare")) {
    const auto colon = pair.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == pair.size())
      throw InputError("--compare: must be LABEL:LABEL, got '" + pair + "'");
    named.emplace_back(pair.substr(0, colon), pair.substr(colon + 1));
  }
  const BatchReport report = readBatchReport(dir);
  if (!args.has("figures-only")) {
    const std::vector<ComparisonFamily> families = compareExperiments(report, named);
    writeFileAtomically((fs::path(dir) / "summary.csv").string(), summaryCsv(report));
    writeFileAtomically((fs::path(dir) / "summary.md").string(),
                        summaryMarkdown(report, families, compareFrontHypervolumes(report, named)));
    writeFileAtomically((fs::path(dir) / "fronts.csv").string(), frontsCsv(report));
    std::printf("%s/summary.csv, %s/summary.md, %s/fronts.csv", dir.c_str(), dir.c_str(), dir.c_str());
    if (const std::string designs = designsCsv(report); !designs.empty()) {
      writeFileAtomically((fs::path(dir) / "designs.csv").string(), designs);
      std::printf(", %s/designs.csv", dir.c_str());
    }
    std::printf("\n");
  }
  if (!args.has("no-figures")) writeFigures(report, dir);
  return 0;
}

}  // namespace leggen::cli

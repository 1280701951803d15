#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/qt_part.h"
#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"
#include "leggen/run/batch_report.h"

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

}  // namespace

int reportCommand(const Args& rawArgs) {
  ArgParser parser("report", "DIR [--compare A:B ...] [--no-figures]",
                   "Writes DIR/summary.csv and DIR/summary.md for a batch folder: per experiment the\n"
                   "mean and standard deviation of the champions' F, D, G and B, and Mann-Whitney\n"
                   "comparisons of F (methods within each robot, robots within each method, and the\n"
                   "pairs named with --compare) with Holm-adjusted p-values; and the figures in\n"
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
    writeFileAtomically((fs::path(dir) / "summary.md").string(), summaryMarkdown(report, families));
    std::printf("%s/summary.csv, %s/summary.md\n", dir.c_str(), dir.c_str());
  }
  if (!args.has("no-figures")) writeFigures(report, dir);
  return 0;
}

}  // namespace leggen::cli

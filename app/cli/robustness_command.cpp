#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/qt_part.h"
#include "cli/setup.h"
#include "cli/worker_pool.h"
#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"
#include "leggen/run/process_walk_pool.h"
#include "leggen/run/robustness.h"

namespace leggen::cli {
namespace {

namespace fs = std::filesystem;

// The figures, drawn here in leggen-render, or by leggen-render for leggen-cli.
void writeFigures(const std::string& dir) {
  const std::string figuresDir = (fs::path(dir) / "figures").string();
  const auto& draw = qtPart().drawRobustnessFigures;
  drawFigures(draw ? std::function([&] { return draw(dir, figuresDir); }) : nullptr, figuresDir, "robustness",
              {dir, "--figures-only"});
}

std::vector<std::pair<std::string, std::string>> comparedPairs(const ParsedArgs& args) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const std::string& pair : args.all("compare")) {
    const auto comma = pair.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == pair.size())
      throw InputError("--compare: expected LABEL_A,LABEL_B, got \"" + pair + "\"");
    pairs.emplace_back(pair.substr(0, comma), pair.substr(comma + 1));
  }
  return pairs;
}

}  // namespace

int robustnessCommand(const Args& rawArgs) {
  ArgParser parser("robustness",
                   "CHAMPION_OR_RUN --world FILE [--trials N] [--out DIR] [--workers N] [--compare A,B]...",
                   "Walks champions on drawn worlds of a world file's perturbation set: the nominal\n"
                   "world once, then N worlds per kind the set varies (that kind alone), then N worlds\n"
                   "varying everything. Trial i is the same world for every champion. Writes\n"
                   "DIR/walks.csv (one row per walk), DIR/summary.csv (median, quartiles and worst\n"
                   "of D, G, B and F, and the fall rate, per champion and group, and per label\n"
                   "pooled), DIR/world.json, figures in DIR/figures, and prints the summary.\n"
                   "With --compare, labels A and B are compared on the worlds varying everything\n"
                   "(each champion's mean F and fall rate; Mann-Whitney, Holm) in\n"
                   "DIR/comparisons.csv.");
  parser.positional("CHAMPION_OR_RUN",
                    "A champion file, a run folder, or a batch folder (every run's champion, labelled by its "
                    "experiment).");
  parser.option("world", "FILE", "The world and its perturbation set (a file, or a preset's name).");
  parser.option("trials", "N", "Worlds per kind and all together (default 10).");
  parser.option("out", "DIR", "Where to write (default: robustness).");
  parser.option("workers", "N", "Walk workers (default: the number of cores).");
  parser.option("compare", "A,B", "Compare label A with label B (repeatable).", true);
  parser.flag("no-figures", "Write no figures.");
  parser.flag("figures-only",
              "Draw the figures of DIR's walks.csv again, walking nothing (DIR is the argument).");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  if (args.has("figures-only")) {
    writeFigures(args.positional().at(0));
    return 0;
  }
  if (!args.has("world"))
    throw InputError("--world: required (a world file with a perturbation set, e.g. rough_perturbed)");
  RobustnessRequest request;
  request.world = loadWorldFromFlag(args);
  request.trials = static_cast<int>(args.integer("trials", 10, 1, 100000));
  const std::string out = args.value("out", "robustness");
  const auto pairs = comparedPairs(args);
  const std::vector<RobustnessSubject> subjects = robustnessSubjects(args.positional().at(0));
  if (!variesAnything(request.world.perturbations))
    throw InputError("--world " + args.value("world") + ": the world \"" + request.world.name +
                     "\" has no perturbation set (or it varies nothing): nothing to measure");

  const std::vector<std::string> groups = robustnessGroups(request.world);
  const std::size_t total =
      subjects.size() * (1 + (groups.size() - 1) * static_cast<std::size_t>(request.trials));
  std::fprintf(stderr, "%zu champion(s) × %zu groups on \"%s\": %zu walks\n", subjects.size(), groups.size(),
               request.world.name.c_str(), total);
  ProcessWalkPool pool(workerArgv(), workerCountFrom(args));
  std::size_t shown = 0;
  const std::vector<RobustnessWalk> walks =
      runRobustness(subjects, request, pool, [&](std::size_t done, std::size_t all) {
        if (done * 10 / all != shown) {
          shown = done * 10 / all;
          std::fprintf(stderr, "  %zu / %zu walks\n", done, all);
        }
      });
  const std::vector<RobustnessSummary> summaries = summarizeRobustness(subjects, walks);

  fs::create_directories(out);
  writeFileAtomically((fs::path(out) / "walks.csv").string(), robustnessWalksCsv(subjects, walks));
  writeFileAtomically((fs::path(out) / "summary.csv").string(), robustnessSummaryCsv(summaries));
  saveWorld(request.world, (fs::path(out) / "world.json").string());
  std::cout << robustnessTable(summaries);
  if (!pairs.empty()) {
    const std::vector<RobustnessComparison> comparisons = compareRobustness(subjects, walks, pairs);
    writeFileAtomically((fs::path(out) / "comparisons.csv").string(), robustnessComparisonsCsv(comparisons));
    std::printf(
        "\nOn the worlds varying everything (per champion: mean F, fall rate), two-sided Mann-Whitney:\n");
    for (const RobustnessComparison& c : comparisons)
      for (const PairwiseComparison* p : {&c.fitness, &c.fallRate})
        std::printf("  %-10s %s (n %zu, median %.4g) vs %s (n %zu, median %.4g): U %.1f, p %.4g, Holm %.4g\n",
                    p == &c.fitness ? "mean F" : "fall rate", p->name1.c_str(), p->test.n1, p->median1,
                    p->name2.c_str(), p->test.n2, p->median2, p->test.u, p->test.p, p->pAdjusted);
  }
  std::printf("%s: walks.csv, summary.csv, world.json%s\n", out.c_str(),
              pairs.empty() ? "" : ", comparisons.csv");
  if (!args.has("no-figures")) writeFigures(out);
  return 0;
}

}  // namespace leggen::cli

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/args.h"
#include "cli/commands.h"
#include "leggen/common/error.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/folder_lock.h"
#include "leggen/run/reference_check.h"
#include "leggen/run/run_folder.h"
#include "leggen/stats/descriptive.h"

namespace leggen::cli {
namespace {

namespace fs = std::filesystem;

// The champion files of DIR: DIR/champion.json for a run folder, every champion.json below DIR
// for a batch folder, in path order.
std::vector<fs::path> championFiles(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": not a folder");
  if (fs::exists(dir / "champion.json")) return {dir / "champion.json"};
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() == "champion.json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir.string() + ": holds no champion.json (not a run or batch folder)");
  return files;
}

}  // namespace

int verifyCommand(const Args& rawArgs) {
  ArgParser parser("verify", "RUN_OR_BATCH [--time-step S] [--steps N] [--threads N] [--force]",
                   "Walks the champion of a run folder (or of every run of a batch folder) again\n"
                   "at the reference steps: S, S/2, S/4, ... (N steps), and records the walk of the\n"
                   "median distance in its champion.json beside the evolved figures. Prints both\n"
                   "and the gap |D_ref / D - 1|. A champion already checked at the same steps is\n"
                   "not walked again (unless --force). Defaults: the run's own verify settings, or\n"
                   "0.002 s and 3 steps for runs made before they existed.");
  parser.positional("RUN_OR_BATCH", "A run folder or a batch folder.");
  parser.option("time-step", "S", "Coarsest reference step, s (default: the run's verify.time_step).");
  parser.option("steps", "N", "Number of reference steps, each half the one before (1-8).");
  parser.option("threads", "N", "Walks at once (default: the number of cores).");
  parser.flag("force", "Walk again even a champion already checked at these steps.");
  if (ArgParser::wantsHelp(rawArgs)) {
    std::cout << parser.help();
    return 0;
  }
  const ParsedArgs args = parser.parse(rawArgs);
  const double step = args.number("time-step", 0.0);
  if (args.has("time-step") && !(step > 0.0 && step <= 0.1))
    throw InputError("--time-step: must be within (0, 0.1] s, got " + args.value("time-step"));
  const long steps = args.integer("steps", 0);
  if (args.has("steps") && (steps < 1 || steps > 8))
    throw InputError("--steps: must be within [1, 8], got " + args.value("steps"));
  const long threads =
      args.integer("threads", static_cast<long>(std::max(1u, std::thread::hardware_concurrency())));
  if (threads < 1) throw InputError("--threads: must be at least 1, got " + args.value("threads"));
  const std::vector<fs::path> files = championFiles(args.positional().at(0));

  std::printf("%-40s %10s %10s %9s %8s %10s %10s\n", "champion", "D (m)", "D_ref (m)", "dt_ref", "gap", "F",
              "F_ref");
  std::vector<double> gaps;
  for (const fs::path& file : files) {
    ChampionFile champion = readChampionFile(file.string());
    VerifyParams verify = champion.setup.params.verify;
    if (verify.timeStep <= 0.0) verify = VerifyParams{};
    if (args.has("time-step")) verify.timeStep = step;
    if (args.has("steps")) verify.steps = static_cast<int>(steps);
    Params asked = champion.setup.params;  // only to check the steps asked for against it
    asked.verify = verify;
    checkParams(asked, file.string() + " with the steps asked for");
    const std::vector<double> timeSteps = referenceTimeSteps(verify);
    if (args.has("force") || !champion.reference || !sameTimeSteps(*champion.reference, timeSteps)) {
      // A run folder's champion file is the run's to write: not while a run is writing it.
      std::unique_ptr<FolderLock> hold;
      if (fs::exists(file.parent_path() / run_files::kConfig))
        hold = std::make_unique<FolderLock>(file.parent_path().string());
      champion.reference =
          checkAtReference(champion.setup, champion.genes, timeSteps, static_cast<int>(threads));
      writeChampionFile(champion, file.string());
    }
    const ReferenceWalk& ref = champion.reference->reference();
    const double gap = referenceGap(champion.figures.distance, ref.result.distance);
    gaps.push_back(gap);
    const std::string name = fs::relative(file.parent_path(), fs::path(args.positional().at(0))).string();
    std::printf("%-40s %+10.4f %+10.4f %9g %7.1f%% %+10.4f %+10.4f\n",
                name == "." ? file.parent_path().string().c_str() : name.c_str(), champion.figures.distance,
                ref.result.distance, ref.timeStep, 100.0 * gap, champion.figures.fitness, ref.result.fitness);
    std::fflush(stdout);
  }
  if (gaps.size() > 1)
    std::printf("%zu champions: median gap %.1f%%, worst %.1f%%\n", gaps.size(), 100.0 * median(gaps),
                100.0 * maximum(gaps));
  return 0;
}

}  // namespace leggen::cli

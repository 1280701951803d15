// "Killed at any moment, then resumed, gives the uninterrupted result": leggen-cli killed
// (SIGKILL) at every point where it writes a file (LEGGEN_KILL_AT_WRITE=N, N = 1, 2, ... until
// the command runs to its end), then continued as a user would (`resume`, or the same `evolve`
// or `batch` again where nothing of the run was left), ends with the files of a process that
// was never killed, byte for byte (the logs' elapsed seconds aside).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shell_run.h"
#include "test_support.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::freshDir;
using testing::generationsWithoutTime;
using testing::readFile;

testing::ShellRun cli(const std::string& arguments, long killAt = 0) {
  const std::string env = killAt > 0 ? "LEGGEN_KILL_AT_WRITE=" + std::to_string(killAt) + " " : "";
  return testing::runInShell(env + LEG_CLI_PATH + " " + arguments);
}

constexpr int kKilled = 128 + 9;  // the shell's status of a child killed by SIGKILL

// Every file of a run folder that holds a result, and nothing that should not be there.
void expectSameRunFolder(const fs::path& expected, const fs::path& actual, const std::string& where) {
  EXPECT_EQ(readFile(expected / "individuals.csv"), readFile(actual / "individuals.csv")) << where;
  EXPECT_EQ(generationsWithoutTime(expected), generationsWithoutTime(actual)) << where;
  EXPECT_EQ(readFile(expected / "champion.json"), readFile(actual / "champion.json")) << where;
  EXPECT_EQ(readFile(expected / "config.json"), readFile(actual / "config.json")) << where;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(actual)) files.push_back(entry.path().filename());
  std::sort(files.begin(), files.end());
  EXPECT_THAT(files, ::testing::ElementsAre("champion.json", "checkpoint.json", "config.json",
                                            "generations.csv", "individuals.csv"))
      << where;
}

// Kills `command` (which writes into `out`) at every write point in turn and continues it with
// `resume` (or `command` again if the kill left no config.json); returns the number of points.
long killAtEveryWritePoint(const std::string& command, const fs::path& out, const fs::path& whole,
                           bool isBatch) {
  long point = 1;
  for (; point < 2000; ++point) {
    fs::remove_all(out);
    const testing::ShellRun killed = cli(command, point);
    if (killed.status == 0) break;  // past the last write point
    EXPECT_EQ(killed.status, kKilled) << "point " << point << ": " << killed.output;
    const bool noRun = !fs::exists(out / "config.json");
    const testing::ShellRun rest = isBatch || noRun ? cli(command) : cli("resume " + out.string());
    EXPECT_EQ(rest.status, 0) << "point " << point << ": " << rest.output;
    if (isBatch) {
      for (const char* run : {"a/seed-1", "b/seed-1"})
        expectSameRunFolder(whole / run, out / run, "point " + std::to_string(point) + ", " + run);
      EXPECT_EQ(readFile(whole / "summary.csv"), readFile(out / "summary.csv")) << "point " << point;
    } else {
      expectSameRunFolder(whole, out, "point " + std::to_string(point));
    }
    if (::testing::Test::HasFailure()) break;  // one point's failure says it all
  }
  std::printf("killed and continued at each of %ld write points\n", point - 1);
  return point - 1;
}

std::string evolveArgs(const char* optimizer, const fs::path& out) {
  return std::string("evolve --robot ") + testing::repoPath("robots/tetra_l2j.json") +
         " --seed 4 --workers 1 --walk-time 0.5 --set optimizer.kind=" + optimizer +
         " --set ga.population=4 --set ga.generations=9 --set optimizer.max_evaluations=48"
         " --set verify.time_step=0.005 --set verify.steps=1 --out " +
         out.string();
}

// The GA: 10 generations of 4, the champion checked at one reference step.
TEST(KillPointsTest, EvolveKilledAtEveryWritePointResumesToTheSameRun) {
  const fs::path whole = freshDir("kill_ga_whole", FreshDir::Absent);
  const fs::path out = freshDir("kill_ga_cut", FreshDir::Absent);
  ASSERT_EQ(cli(evolveArgs("ga", whole)).status, 0);
  const long points = killAtEveryWritePoint(evolveArgs("ga", out), out, whole, false);
  EXPECT_GE(points, 10 * 8);  // per generation: 2 appends (3 points each), 2 replacements (2 each)
}

// CMA-ES: 48 walks, generations of its default population.
TEST(KillPointsTest, CmaEsKilledAtEveryWritePointResumesToTheSameRun) {
  const fs::path whole = freshDir("kill_cma_whole", FreshDir::Absent);
  const fs::path out = freshDir("kill_cma_cut", FreshDir::Absent);
  ASSERT_EQ(cli(evolveArgs("cmaes", whole)).status, 0);
  const long points = killAtEveryWritePoint(evolveArgs("cmaes", out), out, whole, false);
  EXPECT_GE(points, 4 * 8);
}

// A batch of two experiments, run again after each kill (a batch continues its unfinished runs).
TEST(KillPointsTest, BatchKilledAtEveryWritePointRerunsToTheSameBatch) {
  const fs::path set = fs::path(::testing::TempDir()) / "kill_points_set.json";
  std::ofstream(set) << R"({"schema": "leggen.experiments/1", "name": "kill points", "seeds": 1,
    "set": {"ga.population": 4, "ga.generations": 2, "walk.time": 0.5, "verify.time_step": 0},
    "experiments": [
      {"label": "a", "robot": ")"
                     << testing::repoPath("robots/tetra_l2j.json") << R"(", "method": "angles"},
      {"label": "b", "robot": ")"
                     << testing::repoPath("robots/tetra_l2j.json")
                     << R"(", "method": "ellipse", "pattern": "walk"}]})";
  const fs::path whole = freshDir("kill_batch_whole", FreshDir::Absent);
  const fs::path out = freshDir("kill_batch_cut", FreshDir::Absent);
  const std::string args = "batch " + set.string() + " --workers 1 --no-report --out ";
  ASSERT_EQ(cli(args + whole.string()).status, 0);
  const long points = killAtEveryWritePoint(args + out.string(), out, whole, true);
  EXPECT_GE(points, 2 * 3 * 8);
}

}  // namespace
}  // namespace leggen

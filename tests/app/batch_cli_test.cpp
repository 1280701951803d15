// `leggen-cli batch` and `report` as a user runs them: every file, the summary against the run
// folders, a second run that changes nothing, and a batch killed midway that ends identical.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "shell_run.h"
#include "test_support.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::freshDir;
using ::testing::HasSubstr;
using testing::readFile;

// Two experiments × two seeds, a small budget.
std::string writeTinySet(const std::string& name, int generations) {
  const fs::path file = fs::path(::testing::TempDir()) / (name + ".json");
  std::ofstream(file) << R"({"schema": "leggen.experiments/1", "name": "tiny", "seeds": 2,
    "set": {"ga.population": 6, "ga.generations": )"
                      << generations << R"(, "walk.time": 2},
    "experiments": [
      {"label": "angles", "robot": ")"
                      << testing::repoPath("robots/tetra_l2j.json") << R"(", "method": "angles"},
      {"label": "ellipse", "robot": ")"
                      << testing::repoPath("robots/tetra_l2j.json")
                      << R"(", "method": "ellipse", "pattern": "walk"}]})";
  return file.string();
}

// leggen-cli with `arguments`: its exit status (-1 if it did not exit) and what it printed.
testing::ShellRun run(const std::string& arguments) {
  return testing::runInShell(std::string(LEG_CLI_PATH) + " " + arguments);
}

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23).
std::pair<std::uint32_t, std::uint32_t> pngSize(const fs::path& file) {
  const std::string b = readFile(file);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be = [&](int at) {
    return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
  };
  return {be(16), be(20)};
}

TEST(BatchCliTest, TinyBatchWritesEveryFileAndItsSummaryMatchesTheRuns) {
  const std::string set = writeTinySet("tiny_set", 2);
  const std::string dir = freshDir("batch_tiny", FreshDir::Absent);
  const testing::ShellRun batch = run("batch " + set + " --out " + dir + " --workers 2");
  ASSERT_EQ(batch.status, 0) << batch.output;
  for (const char* label : {"angles", "ellipse"})
    for (const char* seed : {"seed-1", "seed-2"})
      for (const char* file :
           {"config.json", "generations.csv", "individuals.csv", "champion.json", "checkpoint.json"})
        EXPECT_TRUE(fs::exists(fs::path(dir) / label / seed / file)) << label << "/" << seed << "/" << file;
  // summary.csv: per experiment, the mean of the champions' F over the two seeds.
  std::ifstream summary(fs::path(dir) / "summary.csv");
  std::string header, line;
  std::getline(summary, header);
  EXPECT_EQ(header,
            "label,robot,method,pattern,runs,F_mean,F_sd,D_mean,D_sd,G_mean,G_sd,B_mean,B_sd,"
            "checked,Fref_mean,Fref_sd,Dref_mean,Dref_sd,gap_median,gap_max");
  int rows = 0;
  while (std::getline(summary, line)) {
    std::stringstream cells(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(cells, cell, ',');) c.push_back(cell);
    ASSERT_EQ(c.size(), 20u) << line;
    const auto j1 = nlohmann::json::parse(readFile(fs::path(dir) / c[0] / "seed-1" / "champion.json"));
    const auto j2 = nlohmann::json::parse(readFile(fs::path(dir) / c[0] / "seed-2" / "champion.json"));
    const double f1 = j1["figures"]["fitness"].get<double>(), f2 = j2["figures"]["fitness"].get<double>();
    EXPECT_EQ(c[4], "2");
    EXPECT_NEAR(std::stod(c[5]), (f1 + f2) / 2, 1e-12 * (1 + std::abs(f1 + f2)));
    EXPECT_NEAR(std::stod(c[6]), std::abs(f1 - f2) / std::sqrt(2.0),
                1e-12 * (1 + std::abs(f1 - f2)));  // sd of two
    // Every finished run checked its champion: the reference distances' mean, and the gaps.
    EXPECT_EQ(c[13], "2");
    const double r1 = j1["reference"]["figures"]["distance"].get<double>();
    const double r2 = j2["reference"]["figures"]["distance"].get<double>();
    EXPECT_NEAR(std::stod(c[16]), (r1 + r2) / 2, 1e-12 * (1 + std::abs(r1 + r2)));
    const double d1 = j1["figures"]["distance"].get<double>(), d2 = j2["figures"]["distance"].get<double>();
    const double g1 = std::abs(r1 / d1 - 1), g2 = std::abs(r2 / d2 - 1);
    EXPECT_NEAR(std::stod(c[18]), (g1 + g2) / 2, 1e-12);  // the median of two
    EXPECT_NEAR(std::stod(c[19]), std::max(g1, g2), 1e-12);
    ++rows;
  }
  EXPECT_EQ(rows, 2);
  const std::string md = readFile(fs::path(dir) / "summary.md");
  EXPECT_THAT(md, HasSubstr("| angles | TetraL2J | angles | trot | 2 |"));
  EXPECT_THAT(md, HasSubstr("### methods within TetraL2J"));
  EXPECT_THAT(md, HasSubstr("## At the reference steps"));
  // Figures: PNG at the report's size (900 × 560) and SVG documents, drawn by leggen-render;
  // a build without Qt has none (and the tables all the same).
  if (!LEG_HAS_UI) {
    EXPECT_FALSE(fs::exists(fs::path(dir) / "figures"));
  }
  for (const char* figure : {"fitness_by_experiment", "fitness_TetraL2J", "generations_angles",
                             "generations_ellipse_seed1", "scatter_angles_seed1", "champions", "reference"}) {
    if (!LEG_HAS_UI) break;
    const fs::path png = fs::path(dir) / "figures" / (std::string(figure) + ".png");
    EXPECT_EQ(pngSize(png), (std::pair<std::uint32_t, std::uint32_t>{900, 560})) << png;
    const std::string svg = readFile(fs::path(dir) / "figures" / (std::string(figure) + ".svg"));
    EXPECT_THAT(svg, HasSubstr("<svg")) << figure;
    EXPECT_THAT(svg, HasSubstr("</svg>")) << figure;
  }
  // Running it again does nothing: the run folders are finished and stay as they were.
  const std::string before = readFile(fs::path(dir) / "ellipse" / "seed-2" / "checkpoint.json");
  const testing::ShellRun again = run("batch " + set + " --out " + dir + " --workers 2 --no-report");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(readFile(fs::path(dir) / "ellipse" / "seed-2" / "checkpoint.json"), before);
}

TEST(BatchCliTest, KilledBatchRerunEndsIdentical) {
  const std::string set = writeTinySet("kill_set", 25);
  const std::string whole = freshDir("batch_whole", FreshDir::Absent);
  const std::string killed = freshDir("batch_killed", FreshDir::Absent);
  const testing::ShellRun first = run("batch " + set + " --out " + whole + " --workers 2 --no-report");
  ASSERT_EQ(first.status, 0) << first.output;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string command = std::string("exec ") + LEG_CLI_PATH + " batch " + set + " --out " + killed +
                                " --workers 2 --no-report > /dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
    ::_exit(127);
  }
  // Kill it in the middle of the second run.
  for (int i = 0; i < 1000 && !fs::exists(fs::path(killed) / "angles" / "seed-2" / "champion.json"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch ended before it could be killed";
  const testing::ShellRun rerun = run("batch " + set + " --out " + killed + " --workers 1 --no-report");
  ASSERT_EQ(rerun.status, 0) << rerun.output;
  for (const char* label : {"angles", "ellipse"})
    for (const char* seed : {"seed-1", "seed-2"}) {
      const fs::path a = fs::path(whole) / label / seed, b = fs::path(killed) / label / seed;
      EXPECT_EQ(readFile(a / "individuals.csv"), readFile(b / "individuals.csv")) << label << seed;
      EXPECT_EQ(readFile(a / "champion.json"), readFile(b / "champion.json")) << label << seed;
    }
}

TEST(BatchCliTest, BadExperimentIsReportedAndOthersRun) {
  const fs::path file = fs::path(::testing::TempDir()) / "bad_set.json";
  std::ofstream(file) << R"({"seeds": 1, "set": {"ga.population": 4, "ga.generations": 1, "walk.time": 1},
    "experiments": [
      {"label": "good", "robot": ")"
                      << testing::repoPath("robots/tetra_l2j.json") << R"(", "method": "angles"},
      {"label": "walkangles", "robot": ")"
                      << testing::repoPath("robots/tetra_l2j.json")
                      << R"(", "method": "angles", "pattern": "walk"}]})";
  const std::string dir = freshDir("batch_bad", FreshDir::Absent);
  EXPECT_EQ(run("batch " + file.string() + " --out " + dir + " --no-report").status, 1);
  EXPECT_TRUE(fs::exists(fs::path(dir) / "good" / "seed-1" / "champion.json"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "walkangles"));
  // A file that is not an experiment set is refused at once, naming the field.
  const fs::path broken = fs::path(::testing::TempDir()) / "broken_set.json";
  std::ofstream(broken) << R"({"seeds": 0, "experiments": []})";
  EXPECT_EQ(run("batch " + broken.string() + " --out " + freshDir("batch_broken", FreshDir::Absent)).status,
            2);
}

// --seeds takes a count or a list: the batch runs exactly the seeds named, and batch.json says so;
// a list that does not read is refused before anything runs, naming the flag.
TEST(BatchCliTest, SeedsAreACountOrAList) {
  const std::string set = writeTinySet("seeds_list", 0);
  const std::string dir = freshDir("batch_seed_list", FreshDir::Absent);
  const testing::ShellRun listed =
      run("batch " + set + " --out " + dir + " --seeds 3,7-8 --set walk.time=0.5 --no-report");
  ASSERT_EQ(listed.status, 0) << listed.output;
  for (const char* seed : {"seed-3", "seed-7", "seed-8"})
    EXPECT_TRUE(fs::exists(fs::path(dir) / "angles" / seed / "champion.json")) << seed;
  EXPECT_FALSE(fs::exists(fs::path(dir) / "angles" / "seed-1"));
  const nlohmann::json recorded = nlohmann::json::parse(readFile(fs::path(dir) / "batch.json"));
  EXPECT_EQ(recorded.at("seeds"), nlohmann::json::parse("[3, 7, 8]"));

  const std::string bad = freshDir("batch_seed_bad", FreshDir::Absent);
  const testing::ShellRun refused = run("batch " + set + " --out " + bad + " --seeds 5-3");
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.output, HasSubstr("--seeds: the range 5-3 runs backwards"));
  EXPECT_FALSE(fs::exists(bad));
  const testing::ShellRun zero = run("batch " + set + " --out " + bad + " --seeds 0");
  EXPECT_EQ(zero.status, 2);
  EXPECT_THAT(zero.output, HasSubstr("--seeds: a count of seeds is 1 or more"));
}

}  // namespace
}  // namespace leggen

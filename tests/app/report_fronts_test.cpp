// `leggen-cli report`'s speed–stability fronts: fronts.csv of a tiny batch whose walk logs are
// replaced by hand-written ones (each run's front and the union's worked out by hand), and the
// fronts figure of each experiment as PNG and SVG; and designs.csv of a co-design batch.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include "hand_walk_log.h"

#include "leggen/robot/robot_model.h"
#include "leggen/run/run_folder.h"
#include "shell_run.h"
#include "test_support.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

using testing::writeWalkLog;

// Width and height from a PNG's IHDR chunk (big-endian at bytes 16..23).
std::pair<std::uint32_t, std::uint32_t> pngSize(const fs::path& file) {
  const std::string b = testing::readFile(file);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be = [&](int at) {
    return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
  };
  return {be(16), be(20)};
}

TEST(ReportFrontsTest, FrontsCsvHoldsEachRunsFrontAndMarksTheUnionsFront) {
  const fs::path set = fs::path(::testing::TempDir()) / "fronts_set.json";
  std::ofstream(set) << R"({"schema": "leggen.experiments/1", "seeds": 2,
    "set": {"ga.population": 4, "ga.generations": 1, "walk.time": 1},
    "experiments": [{"label": "a", "robot": ")"
                     << testing::repoPath("robots/tetra_l3j.json") << R"(", "method": "angles"}]})";
  const std::string dir = testing::freshDir("report_fronts", testing::FreshDir::Absent);
  const std::string cli = LEG_CLI_PATH;
  const testing::ShellRun batch =
      testing::runInShell(cli + " batch " + set.string() + " --out " + dir + " --workers 2 --no-report");
  ASSERT_EQ(batch.status, 0) << batch.output;
  // TetraL3J: L = 4, a walk may be on a front when it completed with B in [1, 3].
  // Seed 1's front: (1, 0.5) and (2, 1); (3, 0.4) stands on 4 legs.
  writeWalkLog(fs::path(dir) / "a" / "seed-1",
               {{0, 0, 1.0, 0.5, 2.0}, {0, 1, 2.0, 1.0, 2.0}, {0, 2, 3.0, 0.4, 4.0}});
  // Seed 2's front: (1.5, 0.6) and (2, 0.8); (0.5, 0.3) fell.
  writeWalkLog(fs::path(dir) / "a" / "seed-2",
               {{0, 0, 0.5, 0.3, 2.0, WalkOutcome::Fell}, {1, 0, 1.5, 0.6, 2.0}, {1, 1, 2.0, 0.8, 2.0}});
  // The union's front: (1, 0.5), (1.5, 0.6), (2, 0.8); seed 1's (2, 1) is beaten by (2, 0.8).
  const testing::ShellRun report = testing::runInShell(cli + " report " + dir);
  ASSERT_EQ(report.status, 0) << report.output;
  EXPECT_THAT(report.output, HasSubstr("fronts.csv"));
  EXPECT_EQ(testing::readFile(fs::path(dir) / "fronts.csv"),
            "experiment,seed,generation,index,distance,instability,contacts,fitness,on_union_front\n"
            "a,1,0,0,1,0.5,2,1,true\n"
            "a,1,0,1,2,1,2,2,false\n"
            "a,2,1,0,1.5,0.6,2,1.5,true\n"
            "a,2,1,1,2,0.8,2,2,true\n");
  // summary.md: each run's front and hypervolume up to (D = 0, G = 2 rad/s), strips from the
  // stable end: seed 1, 1 × (1 − 0.5) + 2 × (2 − 1) = 2.5; seed 2, 1.5 × 0.2 + 2 × 1.2 = 2.7.
  EXPECT_THAT(testing::readFile(fs::path(dir) / "summary.md"),
              HasSubstr("| a | 2 | 2.0 ± 0.0 | 2.600 ± 0.141 | 2.600 |"));
  EXPECT_FALSE(fs::exists(fs::path(dir) / "designs.csv"));  // no co-design run
  EXPECT_THAT(report.output, Not(HasSubstr("designs.csv")));
  if (!LEG_HAS_UI) return;  // (no figures without Qt)
  const fs::path png = fs::path(dir) / "figures" / "fronts_a.png";
  EXPECT_EQ(pngSize(png), (std::pair<std::uint32_t, std::uint32_t>{900, 560})) << png;
  const std::string svg = testing::readFile(fs::path(dir) / "figures" / "fronts_a.svg");
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("</svg>"));
  EXPECT_THAT(svg, HasSubstr("seed 2"));  // its legend
}

// A batch of a fixed and a co-designed TetraL3J: designs.csv has a row per co-design run, its
// champion's design genes (read back from champion.json) under the dimensions' names and the mass
// of its champion_robot.json (built from that file); summary.md has their medians.
TEST(ReportDesignsTest, DesignsCsvHoldsEachCodesignChampionsDesignAndMass) {
  const fs::path set = fs::path(::testing::TempDir()) / "designs_set.json";
  std::ofstream(set) << R"({"schema": "leggen.experiments/1", "seeds": 2,
    "set": {"ga.population": 4, "ga.generations": 1, "walk.time": 1},
    "experiments": [{"label": "fixed", "robot": ")"
                     << testing::repoPath("robots/tetra_l3j.json") << R"(", "method": "angles"},
      {"label": "codesign", "robot": ")"
                     << testing::repoPath("robots/tetra_l3j_codesign.json") << R"(", "method": "angles"}]})";
  const std::string dir = testing::freshDir("report_designs", testing::FreshDir::Absent);
  const std::string cli = LEG_CLI_PATH;
  const testing::ShellRun batch =
      testing::runInShell(cli + " batch " + set.string() + " --out " + dir + " --workers 2 --no-report");
  ASSERT_EQ(batch.status, 0) << batch.output;
  const testing::ShellRun report = testing::runInShell(cli + " report " + dir);
  ASSERT_EQ(report.status, 0) << report.output;
  EXPECT_THAT(report.output, HasSubstr(dir + "/designs.csv"));
  const std::vector<std::vector<std::string>> cells = testing::readCsvCells(dir + "/designs.csv");
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[0],
            (std::vector<std::string>{"experiment", "seed", "fitness", "distance", "instability", "contacts",
                                      "body.size.x", "legs.thigh.size.y", "legs.shin.size.y", "mass"}));
  for (int seed = 1; seed <= 2; ++seed) {
    const std::vector<std::string>& row = cells[static_cast<std::size_t>(seed)];
    ASSERT_EQ(row.size(), 10u);
    EXPECT_EQ(row[0], "codesign");
    EXPECT_EQ(row[1], std::to_string(seed));
    const fs::path run = fs::path(dir) / "codesign" / ("seed-" + std::to_string(seed));
    const nlohmann::json champion = nlohmann::json::parse(testing::readFile(run / "champion.json"));
    EXPECT_EQ(std::stod(row[2]), champion["figures"]["fitness"].get<double>());
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_EQ(std::stod(row[6 + i]), champion["genes"]["design." + cells[0][6 + i]].get<double>())
          << cells[0][6 + i];
    EXPECT_EQ(std::stod(row[9]), loadRobot((run / "champion_robot.json").string()).totalMass());
  }
  const std::string summary = testing::readFile(fs::path(dir) / "summary.md");
  const std::size_t designs = summary.find("## Champions' designs");
  ASSERT_NE(designs, std::string::npos);
  const std::string table = summary.substr(designs);
  EXPECT_THAT(table,
              HasSubstr("| Exp | Runs | body.size.x | legs.thigh.size.y | legs.shin.size.y | mass (kg) |"));
  EXPECT_THAT(table, HasSubstr("| codesign | 2 |"));
  EXPECT_THAT(table, Not(HasSubstr("| fixed |")));  // the fixed robot has no design row
  // The first co-design run's design per generation, as the window's Design tab draws it.
  if (!LEG_HAS_UI) return;
  const fs::path figures = fs::path(dir) / "figures";
  EXPECT_EQ(pngSize(figures / "design_codesign_seed1.png"),
            (std::pair<std::uint32_t, std::uint32_t>{900, 560}));
  EXPECT_THAT(testing::readFile(figures / "design_codesign_seed1.svg"), HasSubstr("thigh length"));
  EXPECT_FALSE(fs::exists(figures / "design_fixed_seed1.png"));
}

}  // namespace
}  // namespace leggen

// Co-design as a user runs it: a robot file with design ranges validated, evolved, its champion's
// robot written beside the champion, and the champion's gait replayed on that robot as an
// ordinary pair of files. And NSGA-II from the command line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "leggen/robot/robot_design.h"
#include "leggen/robot/robot_model.h"
#include "leggen/run/champion_file.h"
#include "shell_run.h"
#include "test_support.h"

namespace leggen {
namespace {

using testing::FreshDir;
using testing::freshDir;
using ::testing::HasSubstr;

testing::ShellRun cli(const std::string& arguments) {
  return testing::runInShell(std::string(LEG_CLI_PATH) + " " + arguments);
}

TEST(CodesignCliTest, ValidateTellsTheDesignGenesAndTheMassSpan) {
  const auto out = cli("validate " + testing::repoPath("robots/tetra_l3j_codesign.json"));
  ASSERT_EQ(out.status, 0) << out.output;
  // Smallest: body 4 kg × 0.27 / 0.45 = 2.4, thigh and shin 0.6 × 0.09 / 0.15 = 0.36, paws 0.2:
  // 2.4 + 4 × 0.92 = 6.08 kg. Largest: 4 × 0.63 / 0.45 = 5.6 and 0.84: 5.6 + 4 × 1.88 = 13.12 kg.
  EXPECT_THAT(out.output, HasSubstr("design ranges: 3 design genes, masses by density; 6.08 to 13.12 kg"));
}

TEST(CodesignCliTest, TheChampionsRobotAndGaitWalkTheChampionsWalk) {
  const std::string dir = freshDir("codesign_cli", FreshDir::Empty);
  const auto evolve =
      cli("evolve --robot tetra_l3j_codesign --set ga.population=4 --set ga.generations=1 "
          "--walk-time 2 --seed 3 --workers 1 --out " +
          dir + "/run");
  ASSERT_EQ(evolve.status, 0) << evolve.output;
  EXPECT_THAT(evolve.output,
              HasSubstr("the champion's robot (co-design): " + dir + "/run/champion_robot.json"));
  const auto genome = cli("genome --robot tetra_l3j_codesign --method angles");
  // The design genes first, in dimension order, then the gait's.
  EXPECT_THAT(genome.output, ::testing::ContainsRegex("\ndesign\\.body\\.size\\.x +0\\.2700 +0\\.6300  m "));
  EXPECT_THAT(genome.output, HasSubstr("TetraL3J co-design, angles trot: 21 genes"));  // 3 + Angles 18
  const auto replay = cli("replay " + dir + "/run/champion.json --save-genome " + dir + "/gait.json");
  ASSERT_EQ(replay.status, 0) << replay.output;
  EXPECT_THAT(replay.output, HasSubstr("The figures equal the recorded ones exactly."));

  const ChampionFile champion = readChampionFile(dir + "/run/champion.json");
  const RobotModel robot = loadRobot(dir + "/run/champion_robot.json");
  EXPECT_FALSE(hasDesign(robot.spec()));
  EXPECT_EQ(robot.spec().body.size[0], champion.genes[0]);
  char expected[64];
  std::snprintf(expected, sizeof expected, "F fitness      %+.6f", champion.figures.fitness);
  const auto walk = cli("simulate --robot " + dir + "/run/champion_robot.json --genome " + dir +
                        "/gait.json --walk-time 2");
  ASSERT_EQ(walk.status, 0) << walk.output;
  EXPECT_THAT(walk.output, HasSubstr(expected));
}

TEST(CodesignCliTest, ABadRangeIsNamedAtItsField) {
  const std::string dir = freshDir("codesign_cli_bad", FreshDir::Empty);
  RobotSpec spec = loadRobot(testing::repoPath("robots/tetra_l3j.json")).spec();
  spec.design.ranges = {{"legs.thigh.size.y", {0.2, 0.3}}};
  // Written as text: saveRobot would not check it, and the file is what a user could type.
  std::ofstream(dir + "/bad.json") << robotToJsonText(spec);
  const auto out = cli("validate " + dir + "/bad.json");
  EXPECT_NE(out.status, 0);
  EXPECT_THAT(out.output, HasSubstr(dir + "/bad.json: design.ranges[0]: range: must hold the robot's own "
                                          "legs.thigh.size.y (0.15 m), got [0.2, 0.3]"));
}

TEST(Nsga2CliTest, EvolvesAFrontAndRefusesAPopulationItCannotPair) {
  const std::string dir = freshDir("nsga2_cli", FreshDir::Empty);
  const auto run =
      cli("evolve --robot tetra_l2j --optimizer nsga2 --set nsga2.population=8 "
          "--set nsga2.generations=1 --walk-time 1 --workers 1 --out " +
          dir + "/run");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("nsga2"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/run/champion.json"));
  const auto bad =
      cli("evolve --robot tetra_l2j --optimizer nsga2 --set nsga2.population=10 --out " + dir + "/bad");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_THAT(bad.output, HasSubstr("nsga2.population: must be a multiple of 4 and >= 8, got 10"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad"));
}

}  // namespace
}  // namespace leggen

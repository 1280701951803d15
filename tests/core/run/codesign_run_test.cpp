// Co-design runs: the robot's design ranges evolve with the gait, bit-identically on one and two
// workers and after a resume, and the champion's robot is an ordinary robot file that replays and
// exports the champion's walk.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "leggen/control/expressed_genome.h"
#include "leggen/control/genome_file.h"
#include "leggen/replay/gait_export.h"
#include "leggen/robot/robot_design.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/run_folder.h"
#include "test_support.h"
#include "tiny_run.h"

namespace leggen {
namespace {

using testing::readFile;

// TetraL3J, Ellipse trot, with its thigh and shin lengths as ranges and masses by density.
RunConfig codesignConfig(OptimizerKind kind) {
  RunConfig c = testing::tinyRunConfig("robots/tetra_l3j.json", 6, 2, 11);
  c.setup.method = GaitMethod::Ellipse;
  c.setup.robot.design.masses = DesignMasses::Density;
  c.setup.robot.design.ranges = {{"legs.thigh.size.y", {0.09, 0.21}}, {"legs.shin.size.y", {0.09, 0.21}}};
  c.setup.params.optimizer.kind = kind;
  c.setup.params.optimizer.maxEvaluations = 18;
  return c;
}

class CodesignRunTest : public ::testing::TestWithParam<OptimizerKind> {};

TEST_P(CodesignRunTest, EvolvesTheSameDesignOnOneAndTwoWorkersAndAfterAResume) {
  const RunConfig config = codesignConfig(GetParam());
  const std::string name = std::string("codesign_") + std::string(optimizerKindName(GetParam()));
  const auto [one, two, cut] = testing::runOneTwoAndResumed(config, name);
  for (const std::string& other : {two, cut})
    for (const char* file : {run_files::kIndividuals, run_files::kChampion, run_files::kChampionRobot})
      EXPECT_EQ(readFile(one + "/" + file), readFile(other + "/" + file)) << other << "/" << file;

  // The design genes vary across the population: evolution searched the body too.
  const std::vector<WalkRow> walks = readWalkLog(one);
  ASSERT_FALSE(walks.empty());
  bool varied = false;
  for (const WalkRow& w : walks) varied |= w.genes[0] != walks.front().genes[0];
  EXPECT_TRUE(varied);
}

INSTANTIATE_TEST_SUITE_P(BothOptimizers, CodesignRunTest,
                         ::testing::Values(OptimizerKind::Ga, OptimizerKind::CmaEs),
                         [](const auto& info) { return std::string(optimizerKindName(info.param)); });

TEST(CodesignChampionTest, TheChampionsRobotReplaysAndExportsItsWalk) {
  const RunConfig config = codesignConfig(OptimizerKind::Ga);
  const std::string dir = testing::freshDir("codesign_champion", testing::FreshDir::Absent);
  SerialEvaluator evaluator(config.setup);
  EvolutionRun::create(dir, config)->run(evaluator);
  const ChampionFile champion = readChampionFile(dir + "/" + run_files::kChampion);

  // An ordinary robot: no ranges, the champion's lengths, masses 0.6 kg × length / 0.15 m.
  const RobotModel robot = loadRobot(dir + "/" + run_files::kChampionRobot);
  EXPECT_FALSE(hasDesign(robot.spec()));
  EXPECT_EQ(robot.spec().legs.thigh.size[1], champion.genes[0]);
  EXPECT_EQ(robot.spec().legs.shin.size[1], champion.genes[1]);
  EXPECT_NEAR(robot.spec().legs.thigh.mass, 0.6 * champion.genes[0] / 0.15, 1e-12);
  EXPECT_NEAR(robot.spec().legs.shin.mass, 0.6 * champion.genes[1] / 0.15, 1e-12);
  EXPECT_EQ(robot.spec().body.mass, 4.0);

  // The replay shows that robot and gives the recorded figures.
  GaitExportPaths paths;
  paths.genome = testing::freshDir("codesign_champion_gait", testing::FreshDir::Empty) + "/gait.json";
  const GaitExport exported =
      exportGait({champion.setup, champion.genes, champion.figures, "champion"}, paths);
  EXPECT_TRUE(exported.replay.matchesRecorded);
  ASSERT_GE(exported.replay.parts.size(), 2u);
  EXPECT_EQ(exported.replay.parts[1].size[1], champion.genes[0]);  // the first leg's thigh

  // The exported genome on the champion's robot, an ordinary pair of files, walks the same walk.
  const GenomeLayout layout =
      genomeLayout(champion.setup.method, champion.setup.pattern, robot, champion.setup.params);
  const std::vector<double> gait = genesInLayout(readGenomeFile(paths.genome), layout, paths.genome);
  EXPECT_EQ(gait.size(), champion.genes.size() - 2);
  const WalkResult again =
      runWalk(robot, champion.setup.params, champion.setup.method, champion.setup.pattern, gait);
  EXPECT_TRUE(sameFigures(again, champion.figures));

  // A run killed between its champion and its robot gets the robot back when it is opened.
  std::filesystem::remove(dir + "/" + run_files::kChampionRobot);
  EvolutionRun::open(dir);
  EXPECT_EQ(loadRobot(dir + "/" + run_files::kChampionRobot).spec().legs.thigh.size[1], champion.genes[0]);
}

TEST(CodesignChampionTest, AFixedRobotsRunWritesNoRobotFile) {
  const std::string dir =
      testing::makeTinyRunFolder(testing::freshDir("fixed_robot_run", testing::FreshDir::Absent), 3);
  EXPECT_FALSE(std::filesystem::exists(dir + "/" + run_files::kChampionRobot));
}

}  // namespace
}  // namespace leggen

// NSGA-II runs: every walk scored on (−D, G) with the contact rule as its constraint, the same run
// on one and two workers and after a resume, with the robot's design genes too.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "leggen/run/run_folder.h"
#include "leggen/run/tradeoff.h"
#include "test_support.h"
#include "tiny_run.h"

namespace leggen {
namespace {

using testing::readFile;

RunConfig nsgaConfig(const std::string& robot) {
  RunConfig c = testing::tinyRunConfig(robot, 4, 1, 21);
  c.setup.params.optimizer.kind = OptimizerKind::Nsga2;
  c.setup.params.optimizer.nsga2.population = 8;
  c.setup.params.optimizer.nsga2.generations = 2;
  return c;
}

TEST(Nsga2RunTest, TheSameRunOnOneAndTwoWorkersAndAfterAResume) {
  const auto [one, two, cut] = testing::runOneTwoAndResumed(nsgaConfig("robots/tetra_l2j.json"), "nsga2_run");
  for (const std::string& other : {two, cut}) {
    EXPECT_EQ(readFile(one + "/individuals.csv"), readFile(other + "/individuals.csv")) << other;
    EXPECT_EQ(readFile(one + "/champion.json"), readFile(other + "/champion.json")) << other;
    EXPECT_EQ(readCheckpoint(one).optimizer, readCheckpoint(other).optimizer) << other;
  }
  // 8 walks per generation, 3 generations (children identical to a parent are not walked again).
  const std::vector<WalkRow> walks = readWalkLog(one);
  EXPECT_LE(walks.size(), 24u);
  EXPECT_GT(walks.size(), 16u);
}

TEST(Nsga2RunTest, EveryWalkIsScoredOnDistanceAndInstabilityWithTheContactRule) {
  const RunConfig config = nsgaConfig("robots/tetra_l3j.json");
  const std::string dir = testing::freshDir("nsga2_scores", testing::FreshDir::Absent);
  SerialEvaluator evaluator(config.setup);
  auto run = EvolutionRun::create(dir, config);
  run->step(evaluator);
  run->step(evaluator);
  // The optimizer's parents (its saved state) carry the scores their walks were given.
  std::map<std::vector<double>, WalkResult> walked;
  for (const WalkRow& w : readWalkLog(dir)) walked[w.genes] = w.walk;
  const nlohmann::json parents = readCheckpoint(dir).optimizer.at("nsga2").at("parents");
  ASSERT_EQ(parents.size(), 8u);
  int checked = 0;
  for (const nlohmann::json& p : parents) {
    const WalkResult& w = walked.at(p.at("genes").get<std::vector<double>>());
    ASSERT_EQ(p.at("objectives").size(), 2u);
    EXPECT_EQ(p.at("objectives")[0].get<double>(), -w.distance);
    EXPECT_EQ(p.at("objectives")[1].get<double>(), w.instability);
    EXPECT_EQ(p.at("fitness").get<double>(), w.fitness);
    // TetraL3J: L/2 = 2, tolerance 1; a walk that did not complete adds L = 4.
    const double expected =
        std::max(0.0, std::abs(w.contacts - 2.0) - 1.0) + (w.outcome == WalkOutcome::Completed ? 0.0 : 4.0);
    EXPECT_DOUBLE_EQ(p.value("violation", 0.0), expected);
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

TEST(Nsga2RunTest, ThreeObjectivesTakeTheContactsAsTheThird) {
  const TradeoffRule rule{6, 1.0, 2.0};
  WalkResult w;
  w.distance = 1.5;
  w.instability = 0.25;
  w.contacts = 1.5;
  w.fitness = 0.1;
  const Optimizer::Score three = tradeoffScore(w, rule, 3);
  EXPECT_EQ(three.objectives, (std::vector<double>{-1.5, 0.25, 1.5}));  // |1.5 − 3|
  EXPECT_EQ(three.violation, 0.0);
  const Optimizer::Score two = tradeoffScore(w, rule, 2);
  EXPECT_EQ(two.objectives, (std::vector<double>{-1.5, 0.25}));
  EXPECT_EQ(two.violation, 0.5);  // 1.5 − 1
  EXPECT_TRUE(tradeoffScore(w, rule, 0).objectives.empty());
  w.outcome = WalkOutcome::BlewUp;
  w.distance = NAN;
  const Optimizer::Score blown = tradeoffScore(w, rule, 2);
  EXPECT_EQ(blown.objectives, (std::vector<double>{0.0, 2.0}));
  EXPECT_EQ(blown.violation, 12.0);
}

TEST(Nsga2RunTest, ACodesignRunIsTheSameOnTwoWorkers) {
  RunConfig config = nsgaConfig("robots/tetra_l3j.json");
  config.setup.robot.design.ranges = {{"legs.thigh.size.y", {0.1, 0.2}}};
  const auto [one, two, cut] = testing::runOneTwoAndResumed(config, "nsga2_codesign");
  for (const std::string& other : {two, cut})
    for (const char* file : {run_files::kIndividuals, run_files::kChampion, run_files::kChampionRobot})
      EXPECT_EQ(readFile(one + "/" + file), readFile(other + "/" + file)) << other << "/" << file;
}

}  // namespace
}  // namespace leggen

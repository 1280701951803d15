#include "leggen/run/run_estimate.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace leggen {
namespace {

WalkSetup tetraSetup() {
  WalkSetup setup;
  setup.robotSource = testing::repoPath("robots/tetra_l2j.json");
  setup.robot = loadRobot(setup.robotSource).spec();
  setup.params = defaultParams();
  return setup;
}

TEST(RunEstimateTest, ARunWalksAtMostItsBudget) {
  WalkSetup setup = tetraSetup();
  setup.params.optimizer.ga.population = 20;
  setup.params.optimizer.ga.generations = 5;
  EXPECT_EQ(walksAtMost(setup), 20 * (5 + 1));
  setup.params.optimizer.maxEvaluations = 77;
  EXPECT_EQ(walksAtMost(setup), 77);
}

TEST(RunEstimateTest, WorkersShareTheWalksUpToTheCores) {
  EXPECT_DOUBLE_EQ(estimatedSeconds(100, 0.5, 1, 2), 50.0);
  EXPECT_DOUBLE_EQ(estimatedSeconds(100, 0.5, 2, 2), 25.0);
  EXPECT_DOUBLE_EQ(estimatedSeconds(100, 0.5, 8, 2), 25.0);  // 8 workers on 2 cores: as 2
  EXPECT_DOUBLE_EQ(estimatedSeconds(0, 0.5, 2, 2), 0.0);
}

TEST(RunEstimateTest, AWalksCostIsMeasuredForTheWholeWalkTime) {
  WalkSetup setup = tetraSetup();
  const double cost = measureWalkCpuSeconds(setup);
  EXPECT_TRUE(std::isfinite(cost));
  EXPECT_GT(cost, 0.0);
}

TEST(RunEstimateTest, ABadSetupIsRefusedBeforeAnythingWalks) {
  WalkSetup setup = tetraSetup();
  setup.params.walk.time = -1.0;
  EXPECT_THAT(testing::inputErrorOf([&] { measureWalkCpuSeconds(setup); }),
              ::testing::HasSubstr("walk.time: must be at least one time step (0.01 s), got -1 s"));
}

// A plan of two experiments × 3 seeds, one of which cannot start: its runs count for nothing
// and its problem is named once; the other's walks are its budget × 3, its CPU that × one walk's.
TEST(RunEstimateTest, ABatchCountsTheRunsThatCanStart) {
  ExperimentSet set;
  set.source = "set.json";
  set.seeds = {1, 2, 3};
  set.overrides = {"ga.population=10", "ga.generations=4"};
  set.experiments = {
      {"good", testing::repoPath("robots/tetra_l2j.json"), GaitMethod::Angles, GaitPattern::Trot, {}},
      {"bad", testing::repoPath("robots/no_such_robot.json"), GaitMethod::Angles, GaitPattern::Trot, {}}};
  const std::vector<BatchRun> plan = planBatch(set, ::testing::TempDir() + "/leggen_estimate_batch", {});
  int measured = 0;
  const BatchEstimate estimate = estimateBatch(plan, [&](const WalkSetup& setup) {
    ++measured;
    EXPECT_EQ(setup.params.optimizer.ga.population, 10);  // the set's overrides are applied
    return 0.25;
  });
  EXPECT_EQ(measured, 1);  // once per experiment, not per seed
  EXPECT_EQ(estimate.runs, 3u);
  EXPECT_EQ(estimate.walks, 3 * 10 * (4 + 1));
  EXPECT_DOUBLE_EQ(estimate.cpuSeconds, 3 * 10 * (4 + 1) * 0.25);
  ASSERT_EQ(estimate.problems.size(), 1u);
  EXPECT_THAT(estimate.problems[0], ::testing::StartsWith("bad: "));
  EXPECT_THAT(estimate.problems[0], ::testing::HasSubstr("no_such_robot.json"));
}

}  // namespace
}  // namespace leggen

#include "leggen/run/reference_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "leggen/control/genome_file.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/evolution_run.h"
#include "leggen/sim/walk.h"
#include "test_support.h"
#include "tiny_run.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;

WalkSetup tetraSetup(double walkTime) {
  WalkSetup s;
  s.robotSource = testing::repoPath("robots/tetra_l2j.json");
  s.robot = loadRobot(s.robotSource).spec();
  s.params = defaultParams();
  s.params.walk.time = walkTime;
  s.params.physics.frictionDirections = FrictionDirections::Fixed;  // the check must not keep it
  s.params.physics.stepper = Stepper::QuickStep;                    // nor this
  return s;
}

std::vector<double> randomGenes(const WalkSetup& s, std::uint64_t seed) {
  const RobotModel m = buildRobotModel(s.robot, s.robotSource);
  Rng rng(seed);
  return randomGenome(genomeLayout(s.method, s.pattern, m, s.params), rng);
}

TEST(ReferenceCheckTest, StepsHalveFromTheCoarsest) {
  EXPECT_EQ(referenceTimeSteps(VerifyParams{0.002, 3}), (std::vector<double>{0.002, 0.001, 0.0005}));
  EXPECT_EQ(referenceTimeSteps(VerifyParams{0.005, 1}), (std::vector<double>{0.005}));
}

// The reference walks are what runWalk gives alone at each step with slip-aligned friction (a
// second way to the same numbers), the median is the middle distance, and the threads change
// nothing.
TEST(ReferenceCheckTest, WalksAtEveryStepAndKeepsTheMedianDistance) {
  const WalkSetup setup = tetraSetup(3.0);
  const RobotModel m = buildRobotModel(setup.robot, setup.robotSource);
  const std::vector<double> genes = randomGenes(setup, 4);
  const std::vector<double> steps = {0.005, 0.0025, 0.00125};
  const ReferenceCheck check = checkAtReference(setup, genes, steps, 3);
  ASSERT_EQ(check.walks.size(), 3u);
  std::vector<double> distances;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    Params p = setup.params;
    p.physics.timeStep = steps[i];
    p.physics.frictionDirections = FrictionDirections::Slip;
    p.physics.stepper = Stepper::Step;
    const WalkResult alone = runWalk(m, p, setup.method, setup.pattern, genes);
    EXPECT_EQ(check.walks[i].timeStep, steps[i]);
    EXPECT_EQ(check.walks[i].result.distance, alone.distance) << steps[i];
    EXPECT_EQ(check.walks[i].result.fitness, alone.fitness) << steps[i];
    distances.push_back(alone.distance);
  }
  std::vector<double> sorted = distances;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(check.reference().result.distance, sorted[1]);
  const ReferenceCheck serial = checkAtReference(setup, genes, steps, 1);
  EXPECT_EQ(serial.median, check.median);
  for (std::size_t i = 0; i < steps.size(); ++i)
    EXPECT_EQ(serial.walks[i].result.distance, check.walks[i].result.distance);
  // Two steps: the lower of the two distances.
  const ReferenceCheck two = checkAtReference(setup, genes, {0.005, 0.0025});
  EXPECT_EQ(two.reference().result.distance, std::min(distances[0], distances[1]));
}

TEST(ReferenceCheckTest, GapIsTheRelativeDifferenceInDistance) {
  EXPECT_DOUBLE_EQ(referenceGap(10.0, 8.0), 0.2);
  EXPECT_DOUBLE_EQ(referenceGap(10.0, 12.5), 0.25);
  EXPECT_DOUBLE_EQ(referenceGap(-2.0, -1.0), 0.5);
  EXPECT_EQ(referenceGap(0.0, 0.0), 0.0);
  EXPECT_EQ(referenceGap(0.0, 1.0), std::numeric_limits<double>::infinity());
}

// A finished run walks its champion at the reference steps once, records the walks in
// champion.json (read back exactly), and a reopened run does not walk them again.
TEST(ReferenceCheckTest, AFinishedRunRecordsItsChampionsCheck) {
  const std::string dir = testing::freshDir("reference_run", testing::FreshDir::Absent);
  RunConfig config = testing::tinyRunConfig("robots/tetra_l2j.json", 4, 1, 5);
  config.setup.params.verify = {0.005, 2};
  auto run = EvolutionRun::create(dir, config);
  SerialEvaluator evaluator(config.setup);
  int started = 0, checked = 0;
  RunProgress progress;
  progress.onReferenceCheckStart = [&](const std::vector<double>& steps) {
    EXPECT_EQ(steps, (std::vector<double>{0.005, 0.0025}));
    ++started;
  };
  progress.onReferenceCheck = [&](const ReferenceCheck&) { ++checked; };
  run->run(evaluator, progress);
  ASSERT_TRUE(run->finished());
  EXPECT_EQ(started, 1);
  EXPECT_EQ(checked, 1);
  const ChampionFile file = readChampionFile(dir + "/champion.json");
  ASSERT_TRUE(file.reference.has_value());
  const ReferenceCheck expected = checkAtReference(config.setup, run->champion()->genes, {0.005, 0.0025});
  ASSERT_EQ(file.reference->walks.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(file.reference->walks[i].timeStep, expected.walks[i].timeStep);
    EXPECT_EQ(file.reference->walks[i].result.distance, expected.walks[i].result.distance);
    EXPECT_EQ(file.reference->walks[i].result.instability, expected.walks[i].result.instability);
  }
  EXPECT_EQ(file.reference->median, expected.median);
  EXPECT_EQ(file.figures.distance, run->champion()->walk.distance);
  run.reset();  // lets go of the folder: one writer at a time
  auto reopened = EvolutionRun::open(dir);
  EXPECT_FALSE(reopened->checkChampion(progress));
  EXPECT_EQ(checked, 1);
}

// Parameters that ask for no check (as the first schema's files do) get none.
TEST(ReferenceCheckTest, NoCheckWhenTheParametersAskForNone) {
  const std::string dir = testing::freshDir("reference_none", testing::FreshDir::Absent);
  RunConfig config = testing::tinyRunConfig("robots/tetra_l2j.json", 4, 0, 5);
  config.setup.params.verify.timeStep = 0.0;
  auto run = EvolutionRun::create(dir, config);
  SerialEvaluator evaluator(config.setup);
  run->run(evaluator);
  EXPECT_FALSE(readChampionFile(dir + "/champion.json").reference.has_value());
}

}  // namespace
}  // namespace leggen

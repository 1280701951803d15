// A run on a world (docs/world-file.md) walks on it everywhere: in this process, in worker
// processes (the setup line carries it), in the reference check, after a resume, and when its
// champion is replayed; a flat run's files are the same as before worlds existed.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "leggen/control/genome_file.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/evolution_run.h"
#include "run/worker_protocol.h"
#include "test_support.h"
#include "tiny_run.h"
#include "walk_checks.h"

namespace leggen {
namespace {

using testing::expectSameResults;

using testing::FreshDir;
using testing::freshDir;
using testing::readFile;

WorldSpec preset(const std::string& name) {
  return readWorldSpec(testing::repoPath("resources/worlds/" + name + ".json"));
}

RunConfig roughConfig(std::uint64_t seed) {
  RunConfig c = testing::tinyRunConfig("robots/tetra_l2j.json", 6, 1, seed);
  c.setup.world = preset("rough_1cm");
  return c;
}

std::vector<std::vector<double>> genomes(const WalkSetup& setup, int count) {
  const RobotModel m = buildRobotModel(setup.robot, setup.robotSource);
  Rng rng(99);
  std::vector<std::vector<double>> out;
  for (int i = 0; i < count; ++i)
    out.push_back(randomGenome(genomeLayout(setup.method, setup.pattern, m, setup.params), rng));
  return out;
}

// The setup line carries the world whole; a flat one is left out, so the line is the old one.
TEST(WorldRunTest, TheSetupLineCarriesTheWorld) {
  WalkSetup setup = roughConfig(1).setup;
  const std::string line = run::encodeSetup(setup);
  EXPECT_NE(line.find("\"world\""), std::string::npos);
  EXPECT_EQ(worldToJsonText(run::decodeSetup(line).world), worldToJsonText(setup.world));
  setup.world = WorldSpec{};
  EXPECT_EQ(run::encodeSetup(setup).find("\"world\""), std::string::npos);
  EXPECT_TRUE(isFlat(run::decodeSetup(run::encodeSetup(setup)).world));
}

// Walks on rough ground give the same results in this process, in one worker and in two; and
// not those of the flat ground (the workers did walk on the world).
TEST(WorldRunTest, WorkersWalkOnTheWorldBitIdenticallyWithOneAndTwo) {
  const WalkSetup setup = roughConfig(1).setup;
  const auto batch = genomes(setup, 6);
  SerialEvaluator serial(setup);
  const auto here = serial.evaluate(batch);
  ProcessPoolEvaluator one(setup, {LEG_CLI_PATH, "worker"}, 1);
  ProcessPoolEvaluator two(setup, {LEG_CLI_PATH, "worker"}, 2);
  expectSameResults(here, one.evaluate(batch));
  expectSameResults(here, two.evaluate(batch));
  WalkSetup flat = setup;
  flat.world = WorldSpec{};
  const auto onFlat = SerialEvaluator(flat).evaluate(batch);
  int differ = 0;
  for (std::size_t i = 0; i < batch.size(); ++i) differ += onFlat[i].distance != here[i].distance;
  EXPECT_GT(differ, 0);
}

// The run folder records the world (config.json and champion.json); the run opens with it; the
// champion replays to the same figures on it and its reference check is walked on it; one and
// two workers, and a resumed run, give the same folder.
TEST(WorldRunTest, TheRunFolderRecordsTheWorldAndEverythingWalksOnIt) {
  const RunConfig config = roughConfig(4);
  const auto [one, two, cut] = testing::runOneTwoAndResumed(config, "world_run");
  EXPECT_EQ(worldToJsonText(EvolutionRun::open(cut)->config().setup.world),
            worldToJsonText(config.setup.world));
  for (const std::string& other : {two, cut}) {
    EXPECT_EQ(readFile(one + "/individuals.csv"), readFile(other + "/individuals.csv")) << other;
    EXPECT_EQ(readFile(one + "/champion.json"), readFile(other + "/champion.json")) << other;
  }
  const auto configJson = nlohmann::json::parse(readFile(one + "/config.json"));
  EXPECT_EQ(configJson.at("world").at("schema"), "leggen.world/1");
  EXPECT_EQ(configJson.at("world").at("ground").at("kind"), "rough");
  EXPECT_EQ(worldToJsonText(readRunConfig(one).setup.world), worldToJsonText(config.setup.world));

  const ChampionFile champion = readChampionFile(one + "/champion.json");
  EXPECT_EQ(worldToJsonText(champion.setup.world), worldToJsonText(config.setup.world));
  const RobotModel model = buildRobotModel(champion.setup.robot, champion.setup.robotSource);
  const WalkResult again = runWalk(model, champion.setup.params, champion.setup.method,
                                   champion.setup.pattern, champion.genes, worldOptions(champion.setup));
  expectSameResults({champion.figures}, {again});
  ASSERT_TRUE(champion.reference);
  std::vector<double> steps;
  for (const ReferenceWalk& w : champion.reference->walks) steps.push_back(w.timeStep);
  const ReferenceCheck check = checkAtReference(champion.setup, champion.genes, steps, 1);
  expectSameResults({champion.reference->reference().result}, {check.reference().result});
  // On the flat ground the reference walks are other walks.
  WalkSetup flat = champion.setup;
  flat.world = WorldSpec{};
  EXPECT_NE(checkAtReference(flat, champion.genes, steps, 1).reference().result.distance,
            check.reference().result.distance);
}

// A flat run's config.json and champion.json name no world: the files are those of before.
TEST(WorldRunTest, AFlatRunWritesNoWorld) {
  RunConfig config = testing::tinyRunConfig("robots/tetra_l2j.json", 4, 0, 2);
  const std::string dir = freshDir("world_run_flat", FreshDir::Absent);
  SerialEvaluator evaluator(config.setup);
  EvolutionRun::create(dir, config)->step(evaluator);
  EXPECT_FALSE(nlohmann::json::parse(readFile(dir + "/config.json")).contains("world"));
  EXPECT_FALSE(nlohmann::json::parse(readFile(dir + "/champion.json")).contains("world"));
}

}  // namespace
}  // namespace leggen

// --world as a user gives it (docs/world-file.md): a file or the name of a preset, from any
// working folder; the flat preset is the flat ground to the last digit; evolve and batch record
// the world in the run folders; validate checks world files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "leggen/run/champion_file.h"
#include "shell_run.h"
#include "test_support.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::freshDir;
using ::testing::HasSubstr;
using testing::readFile;
using testing::repoPath;

testing::ShellRun cli(const std::string& arguments) {
  return testing::runInShell(std::string(LEG_CLI_PATH) + " " + arguments);
}

std::vector<double> figures(const testing::ShellRun& run) {
  const nlohmann::json j = nlohmann::json::parse(run.output.substr(run.output.find('{')));
  return {j.at("distance"), j.at("instability"), j.at("contacts"), j.at("fitness")};
}

TEST(WorldCliTest, AWorldByNameIsThePresetAndTheFlatPresetIsTheFlatGround) {
  const std::string walk = " simulate --robot tetra_l2j --random-genome --seed 4 --walk-time 2 --json";
  const auto byName =
      testing::runInShell("cd / && " + std::string(LEG_CLI_PATH) + walk + " --world rough_1cm");
  const auto byPath = cli(walk + " --world " + repoPath("resources/worlds/rough_1cm.json"));
  const auto flat = cli(walk + " --world flat");
  const auto none = cli(walk);
  for (const auto* r : {&byName, &byPath, &flat, &none}) ASSERT_EQ(r->status, 0) << r->output;
  EXPECT_EQ(figures(byName), figures(byPath));
  EXPECT_EQ(figures(flat), figures(none));
  EXPECT_NE(figures(byPath), figures(none));
  const auto unknown = cli(walk + " --world moon");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.output,
              HasSubstr("--world moon: no such file, and no world of that name comes with the "
                        "program (flat, low_friction_patch, obstacles, perturbed, rough_1cm, "
                        "rough_perturbed, slope_down_5, slope_up_5, steps_2cm)"));
}

TEST(WorldCliTest, ValidateChecksWorldFiles) {
  const auto good = cli("validate " + repoPath("resources/worlds/obstacles.json"));
  EXPECT_EQ(good.status, 0) << good.output;
  EXPECT_THAT(good.output, HasSubstr("valid world file (obstacles, flat ground, 1 feature)"));
  const std::string bad = freshDir("world_cli_bad", FreshDir::Empty) + "/w.json";
  std::ofstream(bad)
      << R"({"schema": "leggen.world/1", "name": "w", "ground": {"kind": "slope", "angle_deg": 90}})";
  const auto refused = cli("validate " + bad);
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.output, HasSubstr(bad + ": ground.angle_deg: must be within [-60, 60] deg, got 90"));
  // The walk commands refuse it the same way, before anything runs.
  const auto evolve = cli("evolve --robot tetra_l2j --world " + bad + " --out " + bad + ".run");
  EXPECT_EQ(evolve.status, 2);
  EXPECT_THAT(evolve.output, HasSubstr("ground.angle_deg"));
  EXPECT_FALSE(fs::exists(bad + ".run"));
}

// evolve records the world in config.json and champion.json; a batch with --world records it in
// batch.json and in every run's config.json.
TEST(WorldCliTest, EvolveAndBatchRecordTheWorld) {
  const std::string dir = freshDir("world_cli_runs", FreshDir::Empty);
  const auto evolve =
      cli("evolve --robot tetra_l2j --world slope_up_5 --walk-time 1 --set ga.population=4 "
          "--set ga.generations=1 --set verify.time_step=0 --workers 2 --out " +
          dir + "/run");
  ASSERT_EQ(evolve.status, 0) << evolve.output;
  for (const char* file : {"config.json", "champion.json"}) {
    const auto j = nlohmann::json::parse(readFile(dir + "/run/" + file));
    EXPECT_EQ(j.at("world").at("ground").at("kind"), "slope") << file;
    EXPECT_EQ(j.at("world").at("ground").at("angle_deg"), 5.0) << file;
  }
  const auto replay = cli("replay " + dir + "/run/champion.json");
  EXPECT_EQ(replay.status, 0) << replay.output;  // the figures are checked to the last bit
  // verify walks the champion at the reference steps on the run's world: what it records is what
  // the reference check gives here on that world.
  const auto verify = cli("verify " + dir + "/run");
  ASSERT_EQ(verify.status, 0) << verify.output;
  const ChampionFile champion = readChampionFile(dir + "/run/champion.json");
  ASSERT_TRUE(champion.reference);
  std::vector<double> steps;
  for (const ReferenceWalk& w : champion.reference->walks) steps.push_back(w.timeStep);
  const ReferenceCheck here = checkAtReference(champion.setup, champion.genes, steps, 1);
  EXPECT_EQ(here.reference().result.distance, champion.reference->reference().result.distance);
  EXPECT_EQ(here.reference().result.fitness, champion.reference->reference().result.fitness);
  EXPECT_EQ(champion.setup.world.ground.kind, GroundKind::Slope);

  const std::string set = dir + "/set.json";
  std::ofstream(set) << R"({"schema": "leggen.experiments/1", "name": "tiny", "seeds": 1,
    "set": {"ga.population": 4, "ga.generations": 0, "walk.time": 1, "verify.time_step": 0},
    "experiments": [{"label": "a", "robot": ")"
                     << repoPath("robots/tetra_l2j.json") << R"(", "method": "angles"}]})";
  const auto batch =
      cli("batch " + set + " --world rough_1cm --workers 2 --no-report --out " + dir + "/batch");
  ASSERT_EQ(batch.status, 0) << batch.output;
  const auto recorded = nlohmann::json::parse(readFile(dir + "/batch/batch.json"));
  EXPECT_EQ(fs::path(recorded.at("world").get<std::string>()).filename(), "rough_1cm.json");
  const auto config = nlohmann::json::parse(readFile(dir + "/batch/a/seed-1/config.json"));
  EXPECT_EQ(config.at("world").at("ground").at("kind"), "rough");
}

// bench --world: one row per world, the flat ground first (its own yardstick).
TEST(WorldCliTest, BenchGivesTheCostOfEachWorldAgainstTheFlatGround) {
  const auto r =
      cli("bench --robot tetra_l2j --method angles --walks 1 --repeats 1 --walk-time 1 "
          "--world rough_1cm --world steps_2cm --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto worlds = nlohmann::json::parse(r.output.substr(r.output.find('{'))).at("worlds");
  ASSERT_EQ(worlds.size(), 3u);
  EXPECT_EQ(worlds[0].at("world"), "flat (no world)");
  EXPECT_EQ(worlds[0].at("ratio_to_flat"), 1.0);
  EXPECT_EQ(worlds[1].at("world"), "rough_1cm");
  EXPECT_EQ(worlds[2].at("world"), "steps_2cm");
  for (const auto& w : worlds) {
    EXPECT_GT(w.at("cpu_seconds_per_walk").get<double>(), 0.0);
    EXPECT_NEAR(
        w.at("ratio_to_flat").get<double>(),
        w.at("cpu_seconds_per_walk").get<double>() / worlds[0].at("cpu_seconds_per_walk").get<double>(),
        1e-12);
  }
}

}  // namespace
}  // namespace leggen

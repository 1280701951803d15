#include "leggen/run/experiment_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "leggen/run/batch.h"
#include "test_support.h"

namespace leggen {
namespace {

using ::testing::HasSubstr;

// An experiment set with `seeds` (JSON text) and one experiment labelled `label`.
std::string setFile(const std::string& name, const std::string& seeds, const std::string& label) {
  const std::string path = ::testing::TempDir() + "/leggen_set_" + name + ".json";
  std::ofstream(path) << R"({"schema": "leggen.experiments/1", "seeds": )" << seeds
                      << R"(, "experiments": [{"label": ")" << label << R"(", "robot": ")"
                      << testing::repoPath("robots/tetra_l2j.json") << R"(", "method": "angles"}]})";
  return path;
}

// A set's world (relative to the set's folder) goes to every experiment but one that names its
// own; batch.json keeps both; a world file that is wrong fails its experiments only.
TEST(ExperimentSetTest, TheSetsWorldAndAnExperimentsOwnReachTheirRuns) {
  const std::string dir = testing::freshDir("set_worlds", testing::FreshDir::Empty);
  std::ofstream(dir + "/bad.json")
      << R"({"schema": "leggen.world/1", "name": "bad", "ground": {"kind": "hill"}})";
  const std::string worlds = testing::repoPath("resources/worlds");
  const std::string robot = testing::repoPath("robots/tetra_l2j.json");
  std::ofstream(dir + "/set.json") << R"({"schema": "leggen.experiments/1", "seeds": 1,
    "world": ")" << worlds << R"(/rough_1cm.json", "experiments": [
      {"label": "shared", "robot": ")"
                                   << robot << R"(", "method": "angles"},
      {"label": "own", "robot": ")" << robot
                                   << R"(", "method": "angles", "world": ")" << worlds
                                   << R"(/steps_2cm.json"},
      {"label": "wrong", "robot": ")"
                                   << robot << R"(", "method": "angles", "world": "bad.json"}]})";
  const ExperimentSet set = loadExperimentSet(dir + "/set.json");
  const std::string bad = (std::filesystem::path(dir) / "bad.json").lexically_normal().string();
  const std::vector<BatchRun> plan = planBatch(set, dir + "/batch", {});
  ASSERT_EQ(plan.size(), 3u);
  EXPECT_EQ(plan[0].config.setup.world.ground.kind, GroundKind::Rough);
  EXPECT_TRUE(plan[0].error.empty()) << plan[0].error;
  ASSERT_EQ(plan[1].config.setup.world.features.size(), 1u);
  EXPECT_EQ(plan[1].config.setup.world.features[0].kind, FeatureKind::Steps);
  EXPECT_THAT(plan[2].error, HasSubstr(bad + ": ground.kind: must be one of flat, slope, rough"));
  // batch.json keeps the worlds, and reads back as the same set.
  const std::string copy = dir + "/copy.json";
  std::ofstream(copy) << experimentSetToJsonText(set);
  const ExperimentSet again = loadExperimentSet(copy);
  EXPECT_EQ(again.world, set.world);
  EXPECT_EQ(again.experiments[1].world, set.experiments[1].world);
  EXPECT_EQ(again.experiments[2].world, bad);
}

TEST(ExperimentSetTest, AnEmptyLabelIsRefused) {
  const std::string path = setFile("empty_label", "1", "");
  EXPECT_THAT(
      testing::inputErrorOf([&] { loadExperimentSet(path); }),
      HasSubstr(
          path +
          ": experiments[0].label: must be letters, digits, '-', '_' or '.' (it names a folder), got \"\""));
}

// A run's seed is at most 2^63 − 1, in an experiment set as on the command line (--seed).
TEST(ExperimentSetTest, ASeedBeyondTheLargestRunSeedIsRefused) {
  const std::string path = setFile("huge_seed", "[1, 18446744073709551615]", "a");
  EXPECT_THAT(
      testing::inputErrorOf([&] { loadExperimentSet(path); }),
      HasSubstr(path + ": seeds: every seed must be a whole number within [0, 9223372036854775807], got "
                       "18446744073709551615"));
  EXPECT_EQ(loadExperimentSet(setFile("largest_seed", "[9223372036854775807]", "a")).seeds,
            std::vector<std::uint64_t>{9223372036854775807ull});
}

// A "set" key with '=' in it would be written to batch.json as another key (the fuzzers' find):
// refused, as a key without a section is.
TEST(ExperimentSetTest, AnOverrideKeyWithAnEqualsSignIsRefused) {
  const std::string path = ::testing::TempDir() + "/leggen_set_equals.json";
  std::ofstream(path)
      << R"({"seeds": 1, "set": {"a=b.c": 1, "walk": 2}, "experiments": [{"label": "x", "robot": ")"
      << testing::repoPath("robots/tetra_l2j.json") << R"(", "method": "angles"}]})";
  const std::string message = testing::inputErrorOf([&] { loadExperimentSet(path); });
  EXPECT_THAT(message,
              HasSubstr(path + ": set.a=b.c: must name section.key (without '='), e.g. \"walk.time\""));
  EXPECT_THAT(message,
              HasSubstr(path + ": set.walk: must name section.key (without '='), e.g. \"walk.time\""));
}

TEST(ExperimentSetTest, ASeedListedTwiceIsRefused) {
  const std::string path = setFile("twice", "[1, 2, 1]", "a");
  EXPECT_THAT(testing::inputErrorOf([&] { loadExperimentSet(path); }),
              HasSubstr(path + ": seeds: 1 is listed twice (each seed is one run)"));
  EXPECT_EQ(loadExperimentSet(setFile("distinct", "[3, 1, 2]", "a")).seeds,
            (std::vector<std::uint64_t>{3, 1, 2}));
}

// A count of a trillion seeds is refused at once, without building the list.
TEST(ExperimentSetTest, AnAbsurdSeedCountIsRefusedAtOnce) {
  const std::string path = setFile("trillion", "1000000000000", "a");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THAT(testing::inputErrorOf([&] { loadExperimentSet(path); }),
              HasSubstr("seeds: at most 100000 seeds (runs per experiment), got 1000000000000"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_EQ(loadExperimentSet(setFile("five", "5", "a")).seeds.size(), 5u);
}

// Seeds and overrides chosen for one batch (the command line's --seeds and --set, the workbench's
// batch dialog) become part of the set, after the file's own overrides.
TEST(ExperimentSetTest, ABatchsSeedsAndOverridesBecomePartOfTheSet) {
  ExperimentSet set = loadExperimentSet(setFile("adjusted", "3", "a"));
  set.overrides = {"walk.time=20"};
  adjustExperimentSet(set, {7, 9}, {"ga.population=12", "walk.time=5"});
  EXPECT_EQ(set.seeds, (std::vector<std::uint64_t>{7, 9}));
  EXPECT_EQ(set.overrides, (std::vector<std::string>{"walk.time=20", "ga.population=12", "walk.time=5"}));
  adjustExperimentSet(set, {}, {});  // nothing chosen: the set stays
  EXPECT_EQ(set.seeds, (std::vector<std::uint64_t>{7, 9}));
  EXPECT_THAT(testing::inputErrorOf([&] { adjustExperimentSet(set, {1}, {"walk.tme=5"}); }),
              HasSubstr("walk.tme"));
  EXPECT_EQ(set.seeds, (std::vector<std::uint64_t>{7, 9}));  // a refused override changes nothing
}

}  // namespace
}  // namespace leggen

#include "leggen/run/experiment_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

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

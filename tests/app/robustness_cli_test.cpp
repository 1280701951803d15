// leggen-cli robustness as a user runs it: a run folder measured on a preset with a perturbation
// set; its files; the same walks on one and two workers; figures when leggen-render is there;
// bad input refused with the reason. And evolve under perturbation with one setting.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "leggen/run/robustness.h"
#include "shell_run.h"
#include "test_support.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::freshDir;
using ::testing::HasSubstr;
using testing::readFile;

testing::ShellRun cli(const std::string& arguments) {
  return testing::runInShell(std::string(LEG_CLI_PATH) + " " + arguments);
}

// A TetraL2J run of 4 individuals on one worker, with `flags`, into `out`.
testing::ShellRun tinyEvolve(const std::string& out, const std::string& flags) {
  return cli("evolve --robot tetra_l2j --set ga.population=4 --workers 1 " + flags + " --out " + out);
}

TEST(RobustnessCliTest, ARunMeasuredOnAPresetWritesItsFilesTheSameOnAnyWorkers) {
  const std::string dir = freshDir("robustness_cli", FreshDir::Empty);
  const auto evolve = tinyEvolve(dir + "/run", "--walk-time 3 --set ga.generations=1 --seed 2");
  ASSERT_EQ(evolve.status, 0) << evolve.output;
  const auto one = cli("robustness " + dir + "/run --world rough_perturbed --trials 2 --workers 1 --out " +
                       dir + "/one --compare \"TetraL2J angles,TetraL2J angles\"");
  ASSERT_EQ(one.status, 0) << one.output;
  const auto two =
      cli("robustness " + dir + "/run --world rough_perturbed --trials 2 --workers 2 --no-figures --out " +
          dir + "/two");
  ASSERT_EQ(two.status, 0) << two.output;
  EXPECT_EQ(readFile(dir + "/one/walks.csv"), readFile(dir + "/two/walks.csv"));
  // rough_perturbed varies 9 kinds: nominal once, 9 kinds and all twice: 21 walks.
  std::vector<RobustnessSubject> subjects;
  std::vector<RobustnessWalk> walks;
  readRobustnessWalks(dir + "/one/walks.csv", subjects, walks);
  ASSERT_EQ(subjects.size(), 1u);
  EXPECT_EQ(subjects[0].label, "TetraL2J angles");
  EXPECT_EQ(walks.size(), 21u);
  EXPECT_THAT(one.output, HasSubstr("nominal"));
  EXPECT_THAT(one.output, HasSubstr("motor_torque"));
  EXPECT_THAT(one.output, HasSubstr("Mann-Whitney"));
  EXPECT_THAT(readFile(dir + "/one/summary.csv"), HasSubstr("champion,label,group,walks,fall_rate,blew_up"));
  EXPECT_TRUE(fs::exists(dir + "/one/comparisons.csv"));
  EXPECT_EQ(nlohmann::json::parse(readFile(dir + "/one/world.json")).at("name"), "rough perturbed");
  if (fs::exists(fs::path(LEG_CLI_PATH).parent_path() / "leggen-render")) {
    EXPECT_TRUE(fs::exists(dir + "/one/figures/fitness_against_friction.png"));
    EXPECT_TRUE(fs::exists(dir + "/one/figures/fitness_by_perturbation_TetraL2J_angles.svg"));
  }
  EXPECT_FALSE(fs::exists(dir + "/two/figures"));
}

TEST(RobustnessCliTest, BadInputIsRefusedWithTheReason) {
  const std::string dir = freshDir("robustness_cli_bad", FreshDir::Empty);
  const auto evolve = tinyEvolve(dir + "/run", "--walk-time 2 --set ga.generations=0");
  ASSERT_EQ(evolve.status, 0) << evolve.output;
  const auto noWorld = cli("robustness " + dir + "/run");
  EXPECT_EQ(noWorld.status, 2);
  EXPECT_THAT(noWorld.output, HasSubstr("--world: required"));
  const auto flat = cli("robustness " + dir + "/run --world steps_2cm");
  EXPECT_EQ(flat.status, 2);
  EXPECT_THAT(flat.output, HasSubstr("has no perturbation set"));
  const auto trials = cli("robustness " + dir + "/run --world perturbed --trials 0");
  EXPECT_EQ(trials.status, 2);
  EXPECT_THAT(trials.output, HasSubstr("--trials"));
  const auto notARun = cli("robustness " + dir + " --world perturbed");
  EXPECT_EQ(notARun.status, 2);
  EXPECT_THAT(notARun.output, HasSubstr("not a champion file, a run folder"));
  const auto pair = cli("robustness " + dir + "/run --world perturbed --compare onlyone");
  EXPECT_EQ(pair.status, 2);
  EXPECT_THAT(pair.output, HasSubstr("--compare: expected LABEL_A,LABEL_B"));
  EXPECT_FALSE(fs::exists(dir + "/robustness"));
}

// One setting: --world perturbed makes evolution score each genome over robustness.worlds (4 by
// default) drawn worlds; the champion's replay says so and reproduces its score.
TEST(RobustnessCliTest, EvolvingOnAPerturbedWorldScoresEachGenomeOverItsDrawnWorlds) {
  const std::string dir = freshDir("robustness_cli_evolve", FreshDir::Empty);
  const auto evolve = tinyEvolve(
      dir + "/run", "--world perturbed --walk-time 2 --set ga.generations=0 --set verify.time_step=0");
  ASSERT_EQ(evolve.status, 0) << evolve.output;
  const auto replay = cli("replay " + dir + "/run/champion.json");
  ASSERT_EQ(replay.status, 0) << replay.output;
  EXPECT_THAT(replay.output, HasSubstr("score over its 4 drawn worlds"));
  EXPECT_THAT(replay.output, HasSubstr("The figures equal the recorded ones exactly."));
  const auto validate = cli("validate " + testing::repoPath("resources/worlds/perturbed.json"));
  EXPECT_EQ(validate.status, 0);
  EXPECT_THAT(validate.output, HasSubstr("perturbations of friction, body_mass, leg_mass, motor_torque, "
                                         "motor_speed, encoder_noise, control_delay, push)"));
}

}  // namespace
}  // namespace leggen

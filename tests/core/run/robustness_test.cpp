// Robustness: champions walked on drawn worlds, the same on any pool; the summaries and
// comparisons against values worked out by hand; evolution under perturbation reproducible on
// any number of workers and after a resume, its champion's recorded score replayed.
#include "leggen/run/robustness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "leggen/control/genome_file.h"
#include "leggen/io/atomic_file.h"
#include "leggen/replay/replay_recording.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/evolution_run.h"
#include "leggen/run/process_walk_pool.h"
#include "leggen/run/walk_pool.h"
#include "test_support.h"
#include "tiny_run.h"
#include "walk_checks.h"

namespace leggen {
namespace {

using testing::FreshDir;
using testing::freshDir;
using testing::readFile;

WorldSpec shaky() {
  WorldSpec w;
  w.name = "shaky";
  w.perturbations.seed = 4;
  w.perturbations.frictionScale = {0.3, 1.0};
  w.perturbations.pushes = {1, {0.5, 1.5}, {2.0, 6.0}, {0.0, 360.0}};
  return w;
}

RobustnessSubject subject(std::uint64_t seed, const std::string& label) {
  RobustnessSubject s;
  s.setup = testing::tinyRunConfig("robots/tetra_l2j.json", 4, 1, seed).setup;
  const RobotModel m = buildRobotModel(s.setup.robot, s.setup.robotSource);
  Rng rng(seed);
  s.genes = randomGenome(genomeLayout(s.setup.method, s.setup.pattern, m, s.setup.params), rng);
  s.name = "genome " + std::to_string(seed);
  s.label = label;
  return s;
}

// Nominal once, each kind varied and all together `trials` times; every walk is the trial's own
// world walked directly; two worker processes give the walks of this process bit for bit.
TEST(RobustnessTest, EveryChampionWalksTheSameTrialsOnAnyPool) {
  const std::vector<RobustnessSubject> subjects{subject(1, "a"), subject(2, "a")};
  const RobustnessRequest request{shaky(), 3};
  EXPECT_EQ(robustnessGroups(request.world),
            (std::vector<std::string>{"nominal", "friction", "push", "all"}));
  SerialWalkPool serial;
  const std::vector<RobustnessWalk> here = runRobustness(subjects, request, serial);
  ASSERT_EQ(here.size(), 2u * (1 + 3 * 3));
  ProcessWalkPool two({LEG_CLI_PATH, "worker"}, 2);
  const std::vector<RobustnessWalk> there = runRobustness(subjects, request, two);
  ASSERT_EQ(there.size(), here.size());
  for (std::size_t i = 0; i < here.size(); ++i) {
    EXPECT_EQ(here[i].group, there[i].group);
    EXPECT_EQ(here[i].subject, there[i].subject);
    testing::expectSameResults({here[i].result}, {there[i].result});
  }
  // Walk 2 is subject 0's friction trial 1: that world walked directly.
  const RobustnessWalk& w = here[2];
  ASSERT_EQ(w.group, "friction");
  ASSERT_EQ(w.trial, 1);
  const PerturbationDraw draw =
      drawPerturbation(request.world.perturbations, trialSeed(1), kindBit(PerturbationKind::Friction));
  EXPECT_EQ(w.size, draw.frictionScale);
  const RobotModel m = buildRobotModel(subjects[0].setup.robot, "m");
  const WalkResult direct = runDrawnWalk(m, subjects[0].setup.params, subjects[0].setup.method,
                                         subjects[0].setup.pattern, subjects[0].genes, request.world, draw);
  testing::expectSameResults({w.result}, {direct});
  // The same trial index is the same world for the other champion: the same drawn size.
  EXPECT_EQ(here[12].group, "friction");
  EXPECT_EQ(here[12].size, w.size);
  // The nominal walk is the champion's walk on the world without its perturbations.
  const WalkResult nominal = runWalk(m, subjects[0].setup.params, subjects[0].setup.method,
                                     subjects[0].setup.pattern, subjects[0].genes);
  testing::expectSameResults({here[0].result}, {nominal});
  EXPECT_TRUE(std::isnan(here[0].size));

  RobustnessRequest none{WorldSpec{}, 3};
  EXPECT_NE(testing::inputErrorOf([&] { runRobustness(subjects, none, serial); }).find("nothing to measure"),
            std::string::npos);
}

RobustnessWalk made(std::size_t subject, const std::string& group, double fitness, WalkOutcome outcome,
                    double contacts = 2.0) {
  RobustnessWalk w;
  w.subject = subject;
  w.group = group;
  w.result.fitness = fitness;
  w.result.distance = 2.0 * fitness;
  w.result.instability = 10.0 - fitness;
  w.result.contacts = contacts;
  w.result.outcome = outcome;
  return w;
}

// F 1, 2, 3, 4 (type 7): median 2.5, quartiles 1.75 and 3.25, worst 1; one fall in four; G
// 9, 8, 7, 6: worst 9; B 2, 2, 3.5, 1 on four legs (L/2 = 2): worst 3.5 (farthest from 2).
TEST(RobustnessTest, TheSummaryIsTheMedianQuartilesWorstAndFallRate) {
  std::vector<RobustnessSubject> subjects{subject(1, "x"), subject(2, "x")};
  const std::vector<RobustnessWalk> walks{
      made(0, "all", 3.0, WalkOutcome::Completed), made(0, "all", 1.0, WalkOutcome::Fell, 3.5),
      made(0, "all", 4.0, WalkOutcome::Completed, 1.0), made(0, "all", 2.0, WalkOutcome::Completed),
      made(1, "all", 5.0, WalkOutcome::BlewUp)};
  const std::vector<RobustnessSummary> s = summarizeRobustness(subjects, walks);
  ASSERT_EQ(s.size(), 3u);  // two subjects, then label x pooled
  EXPECT_EQ(s[0].walks, 4);
  EXPECT_EQ(s[0].fitness.median, 2.5);
  EXPECT_EQ(s[0].fitness.q1, 1.75);
  EXPECT_EQ(s[0].fitness.q3, 3.25);
  EXPECT_EQ(s[0].fitness.worst, 1.0);
  EXPECT_EQ(s[0].distance.worst, 2.0);
  EXPECT_EQ(s[0].instability.worst, 9.0);
  EXPECT_EQ(s[0].contacts.worst, 3.5);
  EXPECT_EQ(s[0].fallRate, 0.25);
  EXPECT_EQ(s[1].blewUp, 1);
  EXPECT_EQ(s[2].name, "x");
  EXPECT_EQ(s[2].walks, 5);
  EXPECT_EQ(s[2].fitness.median, 3.0);
  EXPECT_EQ(s[2].fallRate, 0.2);
}

// Label a's champions all beat label b's on the worlds varying everything: U = 0, and the exact
// two-sided p = 2 / C(6, 3) = 0.1; their fall rates are equal: p = 1.
TEST(RobustnessTest, LabelsAreComparedOverTheirChampionsMeanF) {
  std::vector<RobustnessSubject> subjects;
  std::vector<RobustnessWalk> walks;
  for (int i = 0; i < 6; ++i) {
    subjects.push_back(subject(1, i < 3 ? "a" : "b"));
    subjects.back().name = "c" + std::to_string(i);
    const double base = i < 3 ? 10.0 + i : 1.0 + i;
    walks.push_back(made(static_cast<std::size_t>(i), "all", base, WalkOutcome::Completed));
    walks.push_back(made(static_cast<std::size_t>(i), "all", base + 1.0, WalkOutcome::Fell));
    walks.push_back(made(static_cast<std::size_t>(i), "nominal", -100.0, WalkOutcome::Completed));
  }
  const auto c = compareRobustness(subjects, walks, {{"a", "b"}});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].fitness.test.n1, 3u);
  EXPECT_EQ(c[0].fitness.median1, 11.5);  // means 10.5, 11.5, 12.5
  EXPECT_EQ(c[0].fitness.median2, 5.5);   // 4.5, 5.5, 6.5
  EXPECT_EQ(c[0].fitness.test.u, 0.0);
  EXPECT_NEAR(c[0].fitness.test.p, 0.1, 1e-12);
  EXPECT_EQ(c[0].fallRate.median1, 0.5);
  EXPECT_EQ(c[0].fallRate.test.p, 1.0);
  EXPECT_NE(testing::inputErrorOf([&] {
              compareRobustness(subjects, walks, {{"a", "zzz"}});
            }).find("zzz"),
            std::string::npos);
}

// walks.csv reads back as written, a name with a comma and a quote included.
TEST(RobustnessTest, TheWalksFileReadsBack) {
  std::vector<RobustnessSubject> subjects{subject(1, "lab,el"), subject(2, "b")};
  subjects[0].name = "runs/a \"b\", c";
  std::vector<RobustnessWalk> walks{made(0, "nominal", 0.1, WalkOutcome::Completed),
                                    made(1, "friction", 1.0 / 3.0, WalkOutcome::Fell)};
  walks[0].size = std::nan("");
  walks[1].size = 0.7;
  walks[1].trial = 4;
  walks[1].result.reason = "every endpoint was off the ground for more than 1 s";
  const std::string dir = freshDir("robustness_csv", FreshDir::Empty);
  writeFileAtomically(dir + "/walks.csv", robustnessWalksCsv(subjects, walks));
  std::vector<RobustnessSubject> s;
  std::vector<RobustnessWalk> w;
  readRobustnessWalks(dir + "/walks.csv", s, w);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].name, subjects[0].name);
  EXPECT_EQ(s[0].label, "lab,el");
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(std::isnan(w[0].size));
  EXPECT_EQ(w[1].size, 0.7);
  EXPECT_EQ(w[1].trial, 4);
  EXPECT_EQ(w[1].result.fitness, 1.0 / 3.0);
  EXPECT_EQ(w[1].result.outcome, WalkOutcome::Fell);
  EXPECT_EQ(w[1].result.reason, walks[1].result.reason);
  std::ofstream(dir + "/bad.csv") << "a,b\n";
  EXPECT_NE(testing::inputErrorOf([&] { readRobustnessWalks(dir + "/bad.csv", s, w); }).find("bad.csv"),
            std::string::npos);
}

// Evolution under perturbation: the run folder records the set and K; one and two workers and a
// resumed run give the same folder; the champion's recorded score is its score over its K drawn
// worlds (a replay reproduces it), not its nominal walk.
TEST(RobustnessTest, EvolutionUnderPerturbationIsReproducibleAndRecordsItsWorlds) {
  RunConfig config = testing::tinyRunConfig("robots/tetra_l2j.json", 6, 1, 3);
  config.setup.world = shaky();
  config.setup.params.robustness.worlds = 2;
  const auto [one, two, cut] = testing::runOneTwoAndResumed(config, "robust_run");
  for (const std::string& other : {two, cut}) {
    EXPECT_EQ(readFile(one + "/individuals.csv"), readFile(other + "/individuals.csv")) << other;
    EXPECT_EQ(readFile(one + "/champion.json"), readFile(other + "/champion.json")) << other;
  }
  const auto configJson = nlohmann::json::parse(readFile(one + "/config.json"));
  EXPECT_EQ(configJson.at("world").at("perturbations").at("friction_scale"), nlohmann::json({0.3, 1.0}));
  EXPECT_EQ(configJson.at("params").at("robustness").at("worlds"), 2);

  const ChampionFile champion = readChampionFile(one + "/champion.json");
  const RobotModel m = buildRobotModel(champion.setup.robot, "m");
  std::vector<WalkResult> drawn;
  for (int k = 0; k < 2; ++k)
    drawn.push_back(runDrawnWalk(
        m, champion.setup.params, champion.setup.method, champion.setup.pattern, champion.genes,
        champion.setup.world,
        drawPerturbation(champion.setup.world.perturbations, genomeWorldSeed(champion.genes, k))));
  EXPECT_DOUBLE_EQ(champion.figures.fitness, (drawn[0].fitness + drawn[1].fitness) / 2.0);
  ReplayRequest request{champion.setup, champion.genes, champion.figures, "champion"};
  const ReplayRecording replay = recordReplay(request);
  ASSERT_TRUE(replay.score);
  EXPECT_TRUE(replay.matchesRecorded);
  EXPECT_NE(replay.result.fitness, champion.figures.fitness);  // the frames: the nominal world
  // With one drawn world per genome, the score is that world's walk, and a replay checks it.
  ReplayRequest oneWorld = request;
  oneWorld.setup.params.robustness.worlds = 1;
  oneWorld.recorded = drawn[0];
  const ReplayRecording single = recordReplay(oneWorld);
  ASSERT_TRUE(single.score);
  EXPECT_TRUE(single.matchesRecorded);
}

}  // namespace
}  // namespace leggen

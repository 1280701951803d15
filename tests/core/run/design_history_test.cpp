// The champion's design per generation: worked by hand on a small log, and checked on a real
// co-design run against its champion file and its generation log (two independent records).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "leggen/robot/robot_design.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/design_history.h"
#include "leggen/run/run_folder.h"
#include "test_support.h"
#include "tiny_run.h"

namespace leggen {
namespace {

WalkRow row(int generation, std::size_t index, double fitness, std::vector<double> genes) {
  WalkRow r;
  r.generation = generation;
  r.index = index;
  r.walk.fitness = fitness;
  r.genes = std::move(genes);
  return r;
}

// Generation 0: the best is individual 1 (F 2; individual 2 ties it later and does not take
// over). Generation 1 has nothing better: the champion stays. Generation 2: individual 0 beats
// it. Only the first two genes (the design genes) are kept.
TEST(DesignHistoryTest, TheFirstBestWalkSoFarGivesEachGenerationsDesign) {
  const std::vector<WalkRow> rows = {row(0, 0, 1.0, {0.10, 0.20, 9.0}),  row(0, 1, 2.0, {0.11, 0.21, 9.0}),
                                     row(0, 2, 2.0, {0.12, 0.22, 9.0}),  row(1, 0, 1.5, {0.13, 0.23, 9.0}),
                                     row(1, 1, -1.0, {0.14, 0.24, 9.0}), row(2, 0, 3.0, {0.15, 0.25, 9.0}),
                                     row(2, 1, 0.0, {0.16, 0.26, 9.0})};
  const std::vector<GenerationDesign> expected = {{0, {0.11, 0.21}}, {1, {0.11, 0.21}}, {2, {0.15, 0.25}}};
  EXPECT_EQ(championDesignByGeneration(rows, 2), expected);
  // Rows out of generation order give the same (a log is in order; a caller's rows may not be).
  std::vector<WalkRow> shuffled = {rows[5], rows[0], rows[3], rows[1], rows[6], rows[2], rows[4]};
  EXPECT_EQ(championDesignByGeneration(shuffled, 2), expected);
  EXPECT_TRUE(championDesignByGeneration(rows, 0).empty());
  EXPECT_TRUE(championDesignByGeneration({}, 2).empty());
  EXPECT_THAT(
      testing::inputErrorOf([&] { championDesignByGeneration(rows, 4); }),
      ::testing::HasSubstr("generation 0, individual 0 has 3 genes, fewer than the run's 4 design genes"));
}

// A real co-design run: the last generation's design is the champion file's design genes, and
// at every generation the design is that of a walk whose F is the generation log's best so far.
TEST(DesignHistoryTest, OnARealRunTheLastDesignIsTheChampionsAndEachIsOfTheBestSoFar) {
  RunConfig c = testing::tinyRunConfig("robots/tetra_l3j.json", 6, 3, 5);
  c.setup.robot.design.ranges = {{"body.size.x", {0.3, 0.6}}, {"legs.shin.size.y", {0.09, 0.21}}};
  const std::string dir = testing::freshDir("design_history_run", testing::FreshDir::Absent);
  SerialEvaluator evaluator(c.setup);
  EvolutionRun::create(dir, c)->run(evaluator);
  const std::vector<WalkRow> rows = readWalkLog(dir);
  const std::vector<GenerationDesign> history = championDesignByGeneration(rows, 2);
  const std::vector<GenerationRow> log = readGenerationLog(dir);
  ASSERT_EQ(history.size(), log.size());
  for (std::size_t g = 0; g < history.size(); ++g) {
    EXPECT_EQ(history[g].generation, log[g].stats.generation);
    bool found = false;
    for (const WalkRow& r : rows)
      found |= r.generation <= history[g].generation && r.walk.fitness == log[g].stats.best &&
               std::vector<double>(r.genes.begin(), r.genes.begin() + 2) == history[g].values;
    EXPECT_TRUE(found) << "generation " << g;
  }
  const ChampionFile champion = readChampionFile(dir + "/" + run_files::kChampion);
  EXPECT_EQ(history.back().values, std::vector<double>(champion.genes.begin(), champion.genes.begin() + 2));
}

}  // namespace
}  // namespace leggen

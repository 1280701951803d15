#include "leggen/run/run_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/json_archive.h"
#include "leggen/run/evaluator.h"
#include "leggen/run/evolution_run.h"
#include "test_support.h"
#include "tiny_run.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::freshDir;

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

void appendText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::app) << text;
}

WalkRow sampleWalk() {
  WalkRow row;
  row.generation = 3;
  row.index = 7;
  row.walk.fitness = 0.1;
  row.walk.distance = -2.5;
  row.walk.instability = 1.0 / 3.0;
  row.walk.contacts = 2;
  row.walk.outcome = WalkOutcome::Fell;
  row.genes = {0.25, -1e-300, 12};
  return row;
}

TEST(RunFolderTest, AWalkRowIsWrittenAsDocumentedAndReadBackExactly) {
  const WalkRow row = sampleWalk();
  // Shortest text that reads back as the same double; fell is 1 for a walk that fell.
  EXPECT_EQ(formatWalkRow(row), "3,7,0.1,-2.5,0.3333333333333333,2,1,fell,0.25,-1e-300,12\n");
  const std::string line = formatWalkRow(row);
  const WalkRow back = parseWalkRow(std::string_view(line).substr(0, line.size() - 1), 3, "here");
  EXPECT_EQ(back.generation, 3);
  EXPECT_EQ(back.index, 7u);
  EXPECT_EQ(back.walk.instability, 1.0 / 3.0);
  EXPECT_EQ(back.walk.outcome, WalkOutcome::Fell);
  EXPECT_EQ(back.genes, row.genes);
  // A completed walk has fell 0.
  WalkRow done = row;
  done.walk.outcome = WalkOutcome::Completed;
  EXPECT_NE(formatWalkRow(done).find(",0,completed,"), std::string::npos);
}

TEST(RunFolderTest, ADamagedRowNamesWhereAndWhat) {
  EXPECT_EQ(testing::inputErrorOf([] { parseWalkRow("3,7,0.1,-2.5,x,2,1,fell,0.25", 1, "f: line 9"); }),
            "f: line 9: instability: not a number: 'x'");
  EXPECT_EQ(testing::inputErrorOf([] { parseWalkRow("3,7,0.1,-2.5,1,2,1,fell", 1, "f: line 2"); }),
            "f: line 2: 8 columns, expected 9");
  EXPECT_EQ(testing::inputErrorOf([] { parseWalkRow("3,7,0.1,-2.5,1,2,1,lost,0", 1, "f"); }),
            "f: outcome: unknown outcome 'lost'");
  EXPECT_EQ(testing::inputErrorOf([] { parseWalkRow("3.5,7,0.1,-2.5,1,2,1,fell,0", 1, "f"); }),
            "f: generation: not a whole number: '3.5'");
}

TEST(RunFolderTest, AGenerationRowRoundTrips) {
  GenerationRow row;
  row.stats = {4, 120, 1.5, 0.25, -1, 1.5, 0.75};
  row.champion.distance = 3.125;
  row.champion.instability = 0.5;
  row.champion.contacts = 2.25;
  row.elapsedSeconds = 61.5;
  const std::string line = formatGenerationRow(row);
  EXPECT_EQ(line, "4,120,1.5,0.25,-1,1.5,0.75,3.125,0.5,2.25,61.5\n");
  const GenerationRow back = parseGenerationRow(std::string_view(line).substr(0, line.size() - 1), "g");
  EXPECT_EQ(back.stats, row.stats);
  EXPECT_EQ(back.champion.distance, 3.125);
  EXPECT_EQ(back.elapsedSeconds, 61.5);
  EXPECT_EQ(generationLogHeader(),
            "generation,evaluations,best_fitness,mean_fitness,min_fitness,max_fitness,std_fitness,"
            "best_distance,best_instability,best_contacts,elapsed_s\n");
}

TEST(RunFolderTest, TheWalkLogIsReadAsItGrowsOneWholeLineAtATime) {
  const std::string dir = freshDir("run_folder_growing", FreshDir::Empty);
  const std::string file = dir + "/" + run_files::kIndividuals;
  writeText(file, "generation,index,fitness,distance,instability,contacts,fell,outcome,a,b,c\n");
  WalkLogReader reader(dir);
  EXPECT_TRUE(reader.readNew().empty());
  const std::string row = formatWalkRow(sampleWalk());
  appendText(file, row + row.substr(0, 10));  // one row and the start of the next
  std::vector<WalkRow> rows = reader.readNew();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].genes, sampleWalk().genes);
  EXPECT_TRUE(reader.readNew().empty());  // the half line waits for its newline
  appendText(file, row.substr(10));
  rows = reader.readNew();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].walk.distance, -2.5);
  EXPECT_EQ(reader.rowsRead(), 2u);
  // A damaged whole line is named by its line number (header 1, rows 2 and 3, this one 4).
  appendText(file, "3,8,zz,1,1,1,0,completed,1,2,3\n");
  EXPECT_EQ(testing::inputErrorOf([&] { reader.readNew(); }), file + ": line 4: fitness: not a number: 'zz'");
}

TEST(RunFolderTest, ALogWithTheWrongHeaderIsRefused) {
  const std::string dir = freshDir("run_folder_header", FreshDir::Empty);
  writeText(dir + "/" + run_files::kIndividuals, "generation,index,fitness,distance,outcome\n");
  EXPECT_EQ(testing::inputErrorOf([&] { readWalkLog(dir); }),
            dir + "/individuals.csv: line 1: not the header of a walk log (column 5 must be instability)");
  writeText(dir + "/" + run_files::kGenerations, "generation,evaluations\n");
  EXPECT_EQ(testing::inputErrorOf([&] { readGenerationLog(dir); }),
            dir + "/generations.csv: line 1: not the header of a generation log");
}

TEST(RunFolderTest, ARunsOwnFilesReadBackAsItRecordedThem) {
  const std::string dir = freshDir("run_folder_tiny", FreshDir::Empty) + "/run";
  const RunConfig config = testing::tinyRunConfig("robots/tetra_l2j.json", 6, 2, 11);
  std::vector<WalkRow> handed;
  std::vector<GenerationStats> stats;
  {
    std::unique_ptr<EvolutionRun> run = EvolutionRun::create(dir, config);
    SerialEvaluator evaluator(config.setup);
    RunProgress progress;
    progress.onGeneration = [&](const GenerationDone& g) {
      handed.insert(handed.end(), g.walks.begin(), g.walks.end());
      stats.push_back(g.stats);
    };
    run->run(evaluator, progress);
  }
  const std::vector<WalkRow> read = readWalkLog(dir);
  ASSERT_EQ(read.size(), handed.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(formatWalkRow(read[i]), formatWalkRow(handed[i])) << "row " << i;
    EXPECT_EQ(read[i].walk.instability, handed[i].walk.instability);
  }
  const std::vector<GenerationRow> log = readGenerationLog(dir);
  ASSERT_EQ(log.size(), stats.size());
  for (std::size_t g = 0; g < log.size(); ++g) EXPECT_EQ(log[g].stats, stats[g]);

  // One walk looked up by generation and index is that row; a missing one is none.
  const WalkRow& last = handed.back();
  const std::optional<WalkRow> found = findWalk(dir, last.generation, last.index);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->genes, last.genes);
  EXPECT_FALSE(findWalk(dir, 99, 0));
  // The champion is the first walk with the highest F.
  const std::optional<WalkRow> best = championOf(read);
  ASSERT_TRUE(best);
  for (const WalkRow& w : read) EXPECT_LE(w.walk.fitness, best->walk.fitness);

  const RunFolderInfo info = readRunFolderInfo(dir);
  EXPECT_TRUE(info.finished);
  EXPECT_TRUE(info.resumable);
  EXPECT_EQ(info.config.seed, 11u);
  EXPECT_EQ(info.config.setup.robot.name, "TetraL2J");
  EXPECT_EQ(info.nextGeneration, 2);  // generations 0, 1, 2: the last one stays the current one

  // A published copy (config, logs and champion, no checkpoint) is a finished run that cannot go on.
  fs::remove(fs::path(dir) / run_files::kCheckpoint);
  const RunFolderInfo published = readRunFolderInfo(dir);
  EXPECT_TRUE(published.finished);
  EXPECT_FALSE(published.resumable);
  EXPECT_EQ(published.nextGeneration, 2);
}

TEST(RunFolderTest, AFolderWithoutAConfigIsNoRun) {
  const std::string dir = freshDir("run_folder_empty", FreshDir::Empty);
  EXPECT_EQ(testing::inputErrorOf([&] { readRunFolderInfo(dir); }), dir + ": holds no run (no config.json)");
}

// Found by fuzz/run_folder_fuzzer: a "schema" that is not a string escaped as nlohmann/json's
// type_error instead of an InputError.
TEST(RunFolderTest, AConfigWhoseSchemaIsNoStringIsNoRunConfig) {
  const std::string dir = freshDir("run_folder_schema", FreshDir::Empty);
  writeText(dir + "/" + run_files::kConfig, "{\"schema\": {\"a\": 1}}");
  EXPECT_EQ(testing::inputErrorOf([&] { readRunFolderInfo(dir); }),
            dir + "/config.json: schema: must be \"leggen.run/1\" (a run's config.json)");
  writeText(dir + "/" + run_files::kCheckpoint, "[1]");
  EXPECT_EQ(testing::inputErrorOf([&] { readCheckpoint(dir); }),
            dir + "/checkpoint.json: schema: must be \"leggen.checkpoint/1\"");
}

// A count beyond its type's range was converted from a double (undefined behaviour, UBSan's
// float-cast-overflow); a negative size or seed wrapped around.
TEST(RunFolderTest, ACheckpointOrConfigWithAnImpossibleCountIsDamaged) {
  const std::string dir = freshDir("run_folder_counts", FreshDir::Empty);
  const std::string checkpoint = dir + "/" + run_files::kCheckpoint;
  const auto withGeneration = [&](const std::string& generation, const std::string& bytes) {
    writeText(checkpoint, "{\"schema\": \"leggen.checkpoint/1\", \"generation\": " + generation +
                              ", \"finished\": false, \"elapsed_s\": 1, \"files\": {\"generations.csv\": " +
                              bytes + ", \"individuals.csv\": 0}, \"champion\": null, \"optimizer\": {}}");
  };
  withGeneration("3", "10");
  EXPECT_EQ(readCheckpoint(dir).generation, 3);
  EXPECT_EQ(readCheckpoint(dir).generationLogBytes, 10u);
  withGeneration("1e300", "10");
  EXPECT_EQ(testing::inputErrorOf([&] { readCheckpoint(dir); }),
            checkpoint +
                ": damaged checkpoint: generation: must be a whole number within [-2147483648, "
                "2147483647], got 1e+300");
  withGeneration("2.5", "10");
  EXPECT_EQ(testing::inputErrorOf([&] { readCheckpoint(dir); }),
            checkpoint +
                ": damaged checkpoint: generation: must be a whole number within [-2147483648, "
                "2147483647], got 2.5");
  withGeneration("3", "-1");
  EXPECT_EQ(testing::inputErrorOf([&] { readCheckpoint(dir); }),
            checkpoint +
                ": damaged checkpoint: generations.csv: must be a whole number within [0, "
                "18446744073709551615], got -1");

  io::Json config =
      io::readJsonFile(testing::repoPath("docs/results/tetra_l3j_angles_seed1/cmaes/config.json"));
  config["seed"] = -5;
  writeText(dir + "/" + run_files::kConfig, config.dump());
  EXPECT_EQ(testing::inputErrorOf([&] { readRunConfig(dir); }),
            dir +
                "/config.json: not a complete run configuration: seed: must be a whole number within [0, "
                "18446744073709551615], got -5");
}

}  // namespace
}  // namespace leggen

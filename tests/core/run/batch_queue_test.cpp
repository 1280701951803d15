// The batch scheduler in this process: one queue of walks (a SerialWalkPool, and a pool of worker
// processes walking for both experiments at once) gives the run folders of runBatch, which runs
// the runs one after another with an evaluator each.
#include "leggen/run/batch_queue.h"

#include <gtest/gtest.h>

#include "batch_folders.h"
#include "leggen/run/process_walk_pool.h"
#include "test_support.h"

namespace leggen {
namespace {

using testing::FreshDir;
using testing::freshDir;

struct TinyBatch {
  ExperimentSet set;
  std::vector<BatchRun> plan;
};

TinyBatch tinyBatch(const std::string& name, const std::string& dir) {
  TinyBatch b;
  b.set = loadExperimentSet(testing::writeTinyBatchSet(name, 2, 3));
  b.plan = planBatch(b.set, dir, {});
  return b;
}

std::string sequentialBatch(const std::string& name) {
  const std::string dir = freshDir(name, FreshDir::Absent);
  const TinyBatch b = tinyBatch(name, dir);
  EXPECT_EQ(runBatch(b.set, b.plan, dir,
                     [](const WalkSetup& setup) { return std::make_unique<SerialEvaluator>(setup); }),
            0);
  return dir;
}

TEST(BatchQueueTest, OneQueueInThisProcessGivesTheSequentialFolders) {
  const std::string expected = sequentialBatch("batchq_sequential");
  const std::string dir = freshDir("batchq_serial", FreshDir::Absent);
  const TinyBatch b = tinyBatch("batchq_serial", dir);
  SerialWalkPool pool;
  std::vector<std::size_t> started, ended;
  std::size_t walks = 0, generations = 0, checks = 0;
  BatchQueueProgress progress;
  progress.onRunStart = [&](std::size_t i, const BatchRun&, bool finished) {
    EXPECT_FALSE(finished);
    started.push_back(i);
  };
  progress.onRunEnd = [&](std::size_t i, const BatchRun&, const std::string& error) {
    EXPECT_EQ(error, "");
    ended.push_back(i);
  };
  progress.onWalk = [&](std::size_t, const WalkDone&) { ++walks; };
  progress.onGeneration = [&](std::size_t, const GenerationDone&) { ++generations; };
  progress.onReferenceCheckStart = [&](std::size_t, const std::vector<double>& steps) {
    EXPECT_EQ(steps.size(), 2u);
    ++checks;
  };
  EXPECT_EQ(runBatchQueued(b.set, b.plan, dir, pool, progress), 0);
  testing::expectSameBatchFolders(expected, dir);
  EXPECT_EQ(started, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5}));  // in the plan's order
  EXPECT_EQ(ended.size(), 6u);
  EXPECT_EQ(generations, 6u * 3u);
  std::size_t rows = 0;  // individuals.csv has a row per walk, and a header
  for (const BatchRun& run : b.plan) rows += testing::readCsvCells(run.dir + "/individuals.csv").size() - 1;
  EXPECT_EQ(walks, rows);
  EXPECT_EQ(checks, 6u);
  // Run again, it finds every run finished and walks nothing.
  walks = 0;
  started.clear();
  progress.onRunStart = [&](std::size_t i, const BatchRun&, bool finished) {
    EXPECT_TRUE(finished);
    started.push_back(i);
  };
  EXPECT_EQ(runBatchQueued(b.set, b.plan, dir, pool, progress), 0);
  EXPECT_EQ(walks, 0u);
  EXPECT_EQ(started.size(), 6u);
  testing::expectSameBatchFolders(expected, dir);
}

TEST(BatchQueueTest, WorkerProcessesWalkingForEveryRunGiveTheSequentialFolders) {
  const std::string expected = sequentialBatch("batchq_sequential_2");
  const std::string dir = freshDir("batchq_processes", FreshDir::Absent);
  const TinyBatch b = tinyBatch("batchq_processes", dir);
  ProcessWalkPool pool({LEG_CLI_PATH, "worker"}, 3);
  EXPECT_EQ(runBatchQueued(b.set, b.plan, dir, pool), 0);
  testing::expectSameBatchFolders(expected, dir);
  // Two experiments, each walked at its own step and at the two reference steps: six setups.
  EXPECT_EQ(pool.setupCount(), 6u);
}

TEST(BatchQueueTest, ARunThatCannotStartIsReportedAndTheOthersRun) {
  const std::string dir = freshDir("batchq_bad", FreshDir::Absent);
  TinyBatch b = tinyBatch("batchq_bad", dir);
  b.plan[1].error = "robots/x.json: no such file";
  SerialWalkPool pool;
  std::vector<std::string> errors(b.plan.size());
  BatchQueueProgress progress;
  progress.onRunEnd = [&](std::size_t i, const BatchRun&, const std::string& error) { errors[i] = error; };
  EXPECT_EQ(runBatchQueued(b.set, b.plan, dir, pool, progress), 1);
  EXPECT_EQ(errors[1], "robots/x.json: no such file");
  EXPECT_EQ(errors[0], "");
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(b.plan[5].dir) / "champion.json"));
  EXPECT_FALSE(std::filesystem::exists(b.plan[1].dir));
}

}  // namespace
}  // namespace leggen

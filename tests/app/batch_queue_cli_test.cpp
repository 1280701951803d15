// `leggen-cli batch` with its one queue of walks for the whole batch: the run folders are those
// of the batch that runs its runs one after another (--sequential), byte for byte, for any
// number of workers, and after the queued batch is killed and run again.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "batch_folders.h"
#include "shell_run.h"
#include "test_support.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::freshDir;

testing::ShellRun cli(const std::string& arguments) {
  return testing::runInShell(std::string(LEG_CLI_PATH) + " " + arguments);
}

// The batch of `set` run one run after another, in a folder of its own.
std::string sequentialBatch(const std::string& set, const std::string& name) {
  const std::string dir = freshDir(name, FreshDir::Absent);
  const testing::ShellRun batch =
      cli("batch " + set + " --out " + dir + " --workers 2 --sequential --no-report");
  EXPECT_EQ(batch.status, 0) << batch.output;
  return dir;
}

TEST(BatchQueueCliTest, QueuedBatchWritesTheSequentialFoldersForOneTwoAndThreeWorkers) {
  const std::string set = testing::writeTinyBatchSet("queue_set", 3);
  const std::string expected = sequentialBatch(set, "queue_sequential");
  for (const char* workers : {"1", "2", "3"}) {
    const std::string dir = freshDir(std::string("queue_workers_") + workers, FreshDir::Absent);
    const testing::ShellRun batch =
        cli("batch " + set + " --out " + dir + " --workers " + workers + " --no-report");
    ASSERT_EQ(batch.status, 0) << batch.output;
    SCOPED_TRACE(std::string(workers) + " workers");
    testing::expectSameBatchFolders(expected, dir);
  }
  // --walk-costs: a row per walk of every run (the runs' individuals.csv rows), each walk's CPU
  // time as its worker measured it.
  const std::string dir = freshDir("queue_costs", FreshDir::Absent);
  const std::string costs = dir + ".csv";
  const testing::ShellRun batch =
      cli("batch " + set + " --out " + dir + " --workers 2 --no-report --walk-costs " + costs);
  ASSERT_EQ(batch.status, 0) << batch.output;
  EXPECT_NE(batch.output.find("Coordinator: "), std::string::npos) << batch.output;
  const auto rows = testing::readCsvCells(costs);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"label", "seed", "generation", "index", "outcome",
                                               "simulated_s", "cpu_s"}));
  std::size_t walks = 0;
  for (const char* run : {"angles/seed-1", "angles/seed-2", "ellipse/seed-1", "ellipse/seed-2"})
    walks += testing::readCsvCells(dir + "/" + run + "/individuals.csv").size() - 1;
  EXPECT_EQ(rows.size() - 1, walks);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 7u);
    EXPECT_GE(std::stod(rows[i][6]), 0.0) << i;
  }
}

TEST(BatchQueueCliTest, KilledQueuedBatchRerunEndsWithTheSequentialFolders) {
  const std::string set = testing::writeTinyBatchSet("queue_kill_set", 12);
  const std::string expected = sequentialBatch(set, "queue_kill_sequential");
  const std::string killed = freshDir("queue_killed", FreshDir::Absent);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string command = std::string("exec ") + LEG_CLI_PATH + " batch " + set + " --out " + killed +
                                " --workers 2 --no-report > /dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
    ::_exit(127);
  }
  // Kill it (SIGKILL, as a time limit or a crash would) once some run is 5 generations in.
  for (int i = 0; i < 3000 && testing::mostGenerations(killed) < 6; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch ended before it could be killed";
  const testing::ShellRun rerun = cli("batch " + set + " --out " + killed + " --workers 3 --no-report");
  ASSERT_EQ(rerun.status, 0) << rerun.output;
  testing::expectSameBatchFolders(expected, killed);
}

// srun without an MPI plugin starts every task as a whole leggen-cli: refused at once, saying how.
TEST(BatchQueueCliTest, SrunTasksThatAreNotAnMpiJobAreRefused) {
  const std::string set = testing::writeTinyBatchSet("queue_srun_set", 1);
  const std::string dir = freshDir("queue_srun", FreshDir::Absent);
  const testing::ShellRun batch = testing::runInShell("SLURM_STEP_NUM_TASKS=4 " + std::string(LEG_CLI_PATH) +
                                                      " batch " + set + " --out " + dir);
  EXPECT_EQ(batch.status, 2) << batch.output;
  EXPECT_NE(batch.output.find("error: srun started this as one of 4 tasks, but not as an MPI job"),
            std::string::npos)
      << batch.output;
  EXPECT_FALSE(std::filesystem::exists(dir));
  // One task of a step is an ordinary run.
  const testing::ShellRun one =
      testing::runInShell("SLURM_STEP_NUM_TASKS=1 " + std::string(LEG_CLI_PATH) + " batch " + set +
                          " --out " + dir + " --workers 1 --no-report");
  EXPECT_EQ(one.status, 0) << one.output;
}

}  // namespace
}  // namespace leggen

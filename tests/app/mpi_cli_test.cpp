// leggen-cli under `mpirun -np 3` (rank 0 coordinates, ranks 1 and 2 walk): batch and evolve
// write the folders of one process, byte for byte; a walker rank killed in the middle ends the
// job with a message naming it and the walks in flight, and the same command run again resumes
// to the uninterrupted result. Built only where Open MPI was found.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "batch_folders.h"
#include "shell_run.h"
#include "test_support.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::freshDir;
using ::testing::HasSubstr;

// Flags that work as root on a machine of its own (shared memory and loopback only).
const std::string kMpirun = std::string(LEG_MPIEXEC) +
                            " --allow-run-as-root --oversubscribe --mca btl self,vader"
                            " --mca oob_tcp_if_include lo -np 3 ";

testing::ShellRun cli(const std::string& arguments) {
  return testing::runInShell(std::string(LEG_CLI_PATH) + " " + arguments);
}
testing::ShellRun mpi(const std::string& arguments) {
  return testing::runInShell(kMpirun + LEG_CLI_PATH + " " + arguments);
}

TEST(MpiCliTest, BatchOnThreeRanksWritesTheFoldersOfOneProcess) {
  const std::string set = testing::writeTinyBatchSet("mpi_set", 3);
  const std::string local = freshDir("mpi_batch_local", FreshDir::Absent);
  const std::string ranks = freshDir("mpi_batch_ranks", FreshDir::Absent);
  const testing::ShellRun one =
      cli("batch " + set + " --out " + local + " --workers 1 --sequential --no-report");
  ASSERT_EQ(one.status, 0) << one.output;
  const testing::ShellRun job = mpi("batch " + set + " --out " + ranks + " --no-report");
  ASSERT_EQ(job.status, 0) << job.output;
  EXPECT_THAT(job.output, HasSubstr("2 MPI walker ranks"));
  testing::expectSameBatchFolders(local, ranks);
}

// `evolve ARGS DIR` in one process and on the ranks, into `<name>_local` and `<name>_ranks`;
// whether both succeeded (a failure is reported with its output).
bool evolveHereAndOnRanks(const std::string& args, const std::string& name, std::string& local,
                          std::string& ranks) {
  local = freshDir(name + "_local", FreshDir::Absent);
  ranks = freshDir(name + "_ranks", FreshDir::Absent);
  const testing::ShellRun one = cli("evolve --workers 1" + args + local);
  EXPECT_EQ(one.status, 0) << one.output;
  const testing::ShellRun job = mpi("evolve" + args + ranks);
  EXPECT_EQ(job.status, 0) << job.output;
  EXPECT_THAT(job.output, HasSubstr("2 MPI walker ranks"));
  return one.status == 0 && job.status == 0;
}

TEST(MpiCliTest, EvolveAndResumeOnThreeRanksWriteTheFolderOfOneProcess) {
  const std::string args =
      " --robot " + testing::repoPath("robots/tetra_l2j.json") +
      " --seed 7 --walk-time 1 --set optimizer.kind=cmaes --set optimizer.max_evaluations=40"
      " --set verify.time_step=0.005 --set verify.steps=1 --out ";
  std::string local, ranks;
  ASSERT_TRUE(evolveHereAndOnRanks(args, "mpi_evolve", local, ranks));
  testing::expectSameBatchFolders(local, ranks);
  // resume on a finished run walks nothing and changes nothing.
  const testing::ShellRun again = mpi("resume " + ranks);
  ASSERT_EQ(again.status, 0) << again.output;
  testing::expectSameBatchFolders(local, ranks);
}

// A co-design run (design genes in front of the gait's) on the ranks: the folder of one process,
// champion_robot.json included.
TEST(MpiCliTest, ACodesignRunOnThreeRanksWritesTheFolderOfOneProcess) {
  const std::string args = " --robot " + testing::repoPath("robots/tetra_l3j_codesign.json") +
                           " --seed 5 --walk-time 1 --set ga.population=6 --set ga.generations=1"
                           " --set verify.time_step=0.005 --set verify.steps=1 --out ";
  std::string local, ranks;
  ASSERT_TRUE(evolveHereAndOnRanks(args, "mpi_codesign", local, ranks));
  ASSERT_TRUE(fs::exists(local + "/champion_robot.json"));
  testing::expectSameBatchFolders(local, ranks);  // every file, the champion's robot too
}

// The pid of the process of MPI rank `rank` running `leggen-cli batch ... --out <out>`, or −1.
pid_t rankProcess(const std::string& out, int rank) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = testing::readFile(entry.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.rfind(std::string(LEG_CLI_PATH) + " batch", 0) != 0 || cmdline.find(out) == std::string::npos)
      continue;
    std::string environ = testing::readFile(entry.path() / "environ");
    std::replace(environ.begin(), environ.end(), '\0', '\n');
    if (environ.find("\nOMPI_COMM_WORLD_RANK=" + std::to_string(rank) + "\n") != std::string::npos)
      return static_cast<pid_t>(std::stol(pid));
  }
  return -1;
}

TEST(MpiCliTest, AKilledRankEndsTheJobAndTheSameCommandResumesToTheUninterruptedResult) {
  const std::string set = testing::writeTinyBatchSet("mpi_kill_set", 12);
  const std::string local = freshDir("mpi_kill_local", FreshDir::Absent);
  const std::string ranks = freshDir("mpi_kill_ranks", FreshDir::Absent);
  const testing::ShellRun one = cli("batch " + set + " --out " + local + " --workers 2 --no-report");
  ASSERT_EQ(one.status, 0) << one.output;
  const std::string command = "batch " + set + " --out " + ranks + " --no-report";
  const fs::path log = fs::path(::testing::TempDir()) / "leggen_mpi_kill.log";
  const pid_t launcher = ::fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    const std::string line =
        "exec " + kMpirun + LEG_CLI_PATH + " " + command + " > " + log.string() + " 2>&1";
    ::execl("/bin/sh", "sh", "-c", line.c_str(), nullptr);
    ::_exit(127);
  }
  // Kill walker rank 2 (SIGKILL, as the machine or the kernel would) once a run is 4 generations
  // in: waited for by what the job has done, not by a time (a loaded machine starts ranks slowly).
  int status = 0;
  pid_t victim = -1;
  for (int i = 0; i < 60000 && victim <= 0; ++i) {
    if (::waitpid(launcher, &status, WNOHANG) == launcher)
      FAIL() << "the job ended before rank 2 could be killed:\n" << testing::readFile(log);
    if (testing::mostGenerations(ranks) >= 5) victim = rankProcess(ranks, 2);
    if (victim <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (victim <= 0) ::kill(launcher, SIGKILL), ::waitpid(launcher, &status, 0);
  ASSERT_GT(victim, 0) << "no rank 2 found in 5 minutes";
  ::kill(victim, SIGKILL);
  ::waitpid(launcher, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0) << "the job did not fail: " << status;
  const std::string said = testing::readFile(log);
  EXPECT_THAT(said, HasSubstr("rank 2 (pid " + std::to_string(victim) + ")")) << said;
  // The walk it was on (or that it was between two, when the kill came as rank 0 recorded).
  EXPECT_THAT(said,
              ::testing::ContainsRegex("rank 2 \\(pid [0-9]+\\):? (died )?(while walking )?"
                                       "([a-z]+/seed-[0-9] generation [0-9]+ genome [0-9]|between walks)"))
      << said;
  EXPECT_THAT(said, HasSubstr("Run the same command again")) << said;
  const testing::ShellRun rerun = mpi(command);
  ASSERT_EQ(rerun.status, 0) << rerun.output;
  testing::expectSameBatchFolders(local, ranks);
}

}  // namespace
}  // namespace leggen

#include "leggen/run/evaluator.h"

#include <gtest/gtest.h>

#include <signal.h>

#include <atomic>
#include <thread>

#include "leggen/control/genome_file.h"
#include "ode_message_guard.h"
#include "test_support.h"
#include "walk_checks.h"

namespace leggen {
namespace {

using testing::expectSameResults;

WalkSetup tinySetup(const char* robot) {
  WalkSetup setup;
  setup.robotSource = testing::repoPath(std::string("robots/") + robot + ".json");
  setup.robot = loadRobot(setup.robotSource).spec();
  setup.params = defaultParams();
  setup.params.walk.time = 3.0;
  return setup;
}

std::vector<std::vector<double>> genomes(const WalkSetup& setup, int count) {
  const RobotModel m = buildRobotModel(setup.robot, setup.robotSource);
  const GenomeLayout layout = genomeLayout(setup.method, setup.pattern, m, setup.params);
  Rng rng(2024);
  std::vector<std::vector<double>> out;
  for (int i = 0; i < count; ++i) out.push_back(randomGenome(layout, rng));
  return out;
}

const std::vector<std::string> kWorker = {LEG_CLI_PATH, "worker"};

// Results do not depend on where the walks run: in this process, in one worker, in three.
TEST(EvaluatorTest, WorkerProcessesGiveBitIdenticalResults) {
  const WalkSetup setup = tinySetup("hexa_l2j");
  const auto batch = genomes(setup, 7);
  SerialEvaluator serial(setup);
  const auto here = serial.evaluate(batch);
  ProcessPoolEvaluator one(setup, kWorker, 1);
  ProcessPoolEvaluator three(setup, kWorker, 3);
  // Progress reports every walk once, as it finishes, with the result it will return.
  std::size_t reported = 0;
  std::vector<WalkResult> seen(batch.size());
  std::vector<int> times(batch.size(), 0);
  const auto byThree =
      three.evaluate(batch, [&](std::size_t index, const WalkResult& r, std::size_t done, std::size_t total) {
        EXPECT_EQ(total, 7u);
        EXPECT_EQ(done, reported + 1);
        reported = done;
        ASSERT_LT(index, batch.size());
        seen[index] = r;
        ++times[index];
      });
  expectSameResults(here, one.evaluate(batch));
  expectSameResults(here, byThree);
  expectSameResults(here, seen);
  EXPECT_EQ(reported, 7u);
  for (int t : times) EXPECT_EQ(t, 1);
  EXPECT_EQ(three.parallelism(), 3);
}

// A worker that dies costs one walk: that walk is scored as crashed, with the failure fitness
// and the reason; the worker is restarted and every other walk is as it would have been.
TEST(EvaluatorTest, DeadWorkerCostsOneWalkAndIsRestarted) {
  const WalkSetup setup = tinySetup("tetra_l2j");
  const auto batch = genomes(setup, 5);
  SerialEvaluator serial(setup);
  const auto expected = serial.evaluate(batch);
  ProcessPoolEvaluator pool(setup, kWorker, 2);
  const pid_t victim = pool.workerPids()[0];
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  const auto results = pool.evaluate(batch);
  // Genome 0 went to the killed worker first.
  EXPECT_EQ(results[0].outcome, WalkOutcome::Crashed);
  EXPECT_EQ(results[0].fitness, setup.params.walk.failureFitness);
  EXPECT_NE(results[0].reason.find("the walk worker died (killed by signal"), std::string::npos)
      << results[0].reason;
  for (std::size_t i = 1; i < batch.size(); ++i) {
    EXPECT_EQ(results[i].fitness, expected[i].fitness) << i;
    EXPECT_EQ(results[i].distance, expected[i].distance) << i;
  }
  EXPECT_EQ(pool.restarts(), 1);
  EXPECT_NE(pool.workerPids()[0], victim);
  // The restarted worker walks normally.
  expectSameResults(pool.evaluate(batch), expected);
}

// A stopped worker (SIGSTOP) gets no CPU time: after the stall time the watchdog kills it, its
// walk is crashed with the reason, and the other walks are as they would have been.
TEST(EvaluatorTest, AStoppedWorkerIsKilledAfterTheStallTimeAndCostsOneWalk) {
  const WalkSetup setup = tinySetup("tetra_l2j");
  const auto batch = genomes(setup, 4);
  SerialEvaluator serial(setup);
  const auto expected = serial.evaluate(batch);
  WatchdogLimits limits;
  limits.stallSeconds = 1.0;
  ProcessPoolEvaluator pool(setup, kWorker, 2, limits);
  ASSERT_EQ(::kill(pool.workerPids()[0], SIGSTOP), 0);
  const auto results = pool.evaluate(batch);
  EXPECT_EQ(results[0].outcome, WalkOutcome::Crashed);
  EXPECT_EQ(
      results[0].reason,
      "the walk worker got no CPU time for 1 s (stopped or blocked); it was killed while walking genome 0");
  EXPECT_EQ(results[0].fitness, setup.params.walk.failureFitness);
  for (std::size_t i = 1; i < batch.size(); ++i) EXPECT_EQ(results[i].fitness, expected[i].fitness) << i;
  EXPECT_EQ(pool.restarts(), 1);
}

// The whole program stopped and continued (Ctrl+Z, then fg, some time later): nothing is hung, and
// every walk is as it would have been. A child process does what the terminal would: 0.2 s into
// the walks (both workers amid one) it stops this process and the workers, continues this process
// 6 s later, and the workers 0.3 s after that (as when the pool is scheduled before them).
TEST(EvaluatorTest, AProgramStoppedWithItsWorkersIsNotHungWhenContinued) {
  WalkSetup setup = tinySetup("hexa_l3j");
  setup.params.walk.time = 20.0;
  const auto batch = genomes(setup, 2);
  SerialEvaluator serial(setup);
  const auto expected = serial.evaluate(batch);
  WatchdogLimits limits;
  limits.stallSeconds = 1.0;
  ProcessPoolEvaluator pool(setup, kWorker, 2, limits);
  const pid_t self = ::getpid();
  const std::vector<pid_t> workers = pool.workerPids();
  const pid_t terminal = ::fork();
  ASSERT_GE(terminal, 0);
  if (terminal == 0) {
    ::usleep(200000);
    ::kill(self, SIGSTOP);
    for (pid_t pid : workers) ::kill(pid, SIGSTOP);
    ::sleep(6);
    ::kill(self, SIGCONT);
    ::usleep(300000);
    for (pid_t pid : workers) ::kill(pid, SIGCONT);
    ::_exit(0);
  }
  const auto results = pool.evaluate(batch);
  ::waitpid(terminal, nullptr, 0);
  expectSameResults(results, expected);
  EXPECT_EQ(pool.restarts(), 0);
}

// A worker that loops (here a shell that answers the setup, then spins) spends CPU time without
// answering: past its budget (0.5 + 1 × 0.1 × 3 = 0.8 CPU s) it is killed and its walk crashed.
TEST(EvaluatorTest, ALoopingWorkerIsKilledPastItsCpuBudget) {
  const WalkSetup setup = tinySetup("tetra_l2j");
  const auto batch = genomes(setup, 2);
  WatchdogLimits limits;
  limits.floorSeconds = 0.5;
  limits.costFactor = 1.0;
  const std::vector<std::string> spinner = {
      "/bin/sh", "-c", "read setup; echo '{\"ready\":true}'; read job; while :; do :; done"};
  ProcessPoolEvaluator pool(setup, spinner, 2, limits);
  const auto results = pool.evaluate(batch);
  for (std::size_t i = 0; i < batch.size(); ++i) {
    EXPECT_EQ(results[i].outcome, WalkOutcome::Crashed) << i;
    EXPECT_EQ(results[i].reason,
              "the walk used more than 0.8 s of CPU time, 1 × its expected cost plus 0.5 s "
              "(hung); it was killed while walking genome " +
                  std::to_string(i));
  }
  EXPECT_EQ(pool.restarts(), 2);
}

// A walk that ODE fails inside (tests/data/mass_ratio_robot.json: a 10 t paw on a 1 g shin) is
// scored as blown up by the worker, which stays up: no walk is crashed, no worker restarted, and
// the results are those of this process.
TEST(EvaluatorTest, AnOdeFailureInAWorkerIsABlownUpWalkNotACrash) {
  WalkSetup setup = tinySetup("tetra_l3j");
  setup.robotSource = testing::repoPath("tests/data/mass_ratio_robot.json");
  setup.robot = loadRobot(setup.robotSource).spec();
  const auto batch = genomes(setup, 6);
  const testing::OdeWarningsExpected warns;  // its solver warns before it fails
  SerialEvaluator serial(setup);
  const auto expected = serial.evaluate(batch);
  int odeFailures = 0;
  for (const WalkResult& r : expected) {
    EXPECT_EQ(r.outcome, WalkOutcome::BlewUp) << r.reason;
    if (r.reason.find("ODE error") != std::string::npos) ++odeFailures;
  }
  EXPECT_GT(odeFailures, 0);
  ProcessPoolEvaluator pool(setup, kWorker, 2);
  expectSameResults(pool.evaluate(batch), expected);
  EXPECT_EQ(pool.restarts(), 0);
}

// interrupt() reaches a waiting evaluate() at once: its handler runs in the evaluating thread
// before any walk has finished, and may throw to abandon them; a handler that returns changes
// nothing. Called from another thread, while the walks run.
TEST(EvaluatorTest, InterruptCallsTheHandlerWithoutWaitingForAWalk) {
  struct Abandon {};
  const WalkSetup setup = tinySetup("hexa_l3j");
  const auto batch = genomes(setup, 4);
  {
    ProcessPoolEvaluator pool(setup, kWorker, 2);
    std::size_t walksAtInterrupt = 99;
    std::size_t walks = 0;
    pool.setInterruptHandler([&] {
      walksAtInterrupt = walks;
      throw Abandon{};
    });
    pool.interrupt();  // before evaluate(): the first wait sees it
    EXPECT_THROW(
        pool.evaluate(batch, [&](std::size_t, const WalkResult&, std::size_t, std::size_t) { ++walks; }),
        Abandon);
    EXPECT_EQ(walksAtInterrupt, 0u);
    EXPECT_EQ(walks, 0u);
  }  // destroying the pool ends the abandoned walks
  SerialEvaluator serial(setup);
  const auto expected = serial.evaluate(batch);
  ProcessPoolEvaluator pool(setup, kWorker, 2);
  int handled = 0;
  pool.setInterruptHandler([&] { ++handled; });
  const auto results =
      pool.evaluate(batch, [&](std::size_t, const WalkResult&, std::size_t done, std::size_t) {
        if (done == 1) std::thread([&] { pool.interrupt(); }).join();  // 3 walks still to come
      });
  expectSameResults(results, expected);
  EXPECT_EQ(handled, 1);
}

// interrupt() from another thread while evaluate() waits for its workers (the window's Stop):
// the handler runs once, in the evaluating thread, and the walks end as without it.
TEST(EvaluatorTest, AnInterruptFromAnotherThreadDuringTheWaitIsHandledOnce) {
  const WalkSetup setup = tinySetup("tetra_l2j");
  const auto batch = genomes(setup, 8);
  SerialEvaluator serial(setup);
  const auto expected = serial.evaluate(batch);
  ProcessPoolEvaluator pool(setup, kWorker, 2);
  const std::thread::id evaluating = std::this_thread::get_id();
  int handled = 0;
  bool handledInTheEvaluatingThread = false;
  pool.setInterruptHandler([&] {
    ++handled;
    handledInTheEvaluatingThread = std::this_thread::get_id() == evaluating;
  });
  std::atomic<bool> interrupted{false};
  std::thread stopper;
  const auto results =
      pool.evaluate(batch, [&](std::size_t, const WalkResult&, std::size_t done, std::size_t) {
        // The first walk's end starts the other thread, which interrupts while evaluate() waits;
        // the second waits for it, so the interrupt comes with walks still to go.
        if (done == 1)
          stopper = std::thread([&] {
            pool.interrupt();
            interrupted = true;
          });
        if (done == 2)
          while (!interrupted) std::this_thread::yield();
      });
  stopper.join();
  expectSameResults(results, expected);
  EXPECT_EQ(handled, 1);
  EXPECT_TRUE(handledInTheEvaluatingThread);
}

TEST(EvaluatorTest, WorkerThatCannotStartIsReported) {
  const WalkSetup setup = tinySetup("tetra_l2j");
  EXPECT_THROW(ProcessPoolEvaluator(setup, {"/nonexistent/leggen-cli", "worker"}, 1), std::runtime_error);
}

}  // namespace
}  // namespace leggen

#include "run/walk_watchdog.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <ctime>

namespace leggen::run {
namespace {

double cpuSecondsOf(pid_t pid) {
  clockid_t clock;
  timespec ts{};
  if (clock_getcpuclockid(pid, &clock) != 0 || clock_gettime(clock, &ts) != 0) return -1.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// A child that sleeps: once it is asleep (its CPU time stands still for 0.1 s), it spends none.
pid_t sleepingChild() {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::pause();
    ::_exit(0);
  }
  for (double before = -1.0, now = cpuSecondsOf(pid); now != before; now = cpuSecondsOf(pid)) {
    before = now;
    ::usleep(100000);
  }
  return pid;
}

void endChild(pid_t pid) {
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

void burnCpu(double seconds) {
  const std::clock_t start = std::clock();
  volatile double x = 0.0;
  while (static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC < seconds) x = x + 1.0;
}

// The budget of a walk is the floor plus the factor times its expected cost: 10 + 20 × 0.1 × 3
// = 16 CPU seconds for a 3 s walk before anything was measured.
TEST(WalkWatchdogTest, BudgetIsTheFloorPlusTheFactorTimesTheExpectedCost) {
  WalkWatchdog dog(3.0);
  EXPECT_DOUBLE_EQ(dog.cpuBudget(), 16.0);
  WatchdogLimits limits;
  limits.floorSeconds = 1.0;
  limits.costFactor = 4.0;
  limits.assumedCostPerSimulatedSecond = 0.5;
  EXPECT_DOUBLE_EQ(WalkWatchdog(3.0, limits).cpuBudget(), 1.0 + 4.0 * 0.5 * 3.0);
}

// A walk measured dearer than the assumption raises the expected cost: this process spends at
// least 0.3 CPU s on a "walk" of 1 simulated second, so the cost is >= 0.3 and the budget of a
// 3 s walk >= 10 + 20 × 0.3 × 3 = 28; a cheaper walk afterwards does not lower it.
TEST(WalkWatchdogTest, ADearerWalkRaisesTheBudgetACheaperOneKeepsIt) {
  WalkWatchdog dog(3.0);
  dog.started(::getpid(), 0.0);
  burnCpu(0.3);
  dog.finished(1.0);
  const double raised = dog.cpuBudget();
  EXPECT_GE(raised, 28.0);
  dog.started(::getpid(), 0.0);
  dog.finished(1000.0);
  EXPECT_EQ(dog.cpuBudget(), raised);
}

// A worker with no CPU time for longer than the stall time is stalled, whatever the wall-clock
// time says otherwise; within it, nothing is wrong.
TEST(WalkWatchdogTest, AWorkerWithoutCpuTimeIsStalledAfterTheStallTime) {
  WatchdogLimits limits;
  limits.stallSeconds = 2.0;
  WalkWatchdog dog(3.0, limits);
  const pid_t child = sleepingChild();
  dog.started(child, 100.0);
  EXPECT_FALSE(dog.check(101.5));
  const auto why = dog.check(102.5);
  ASSERT_TRUE(why);
  EXPECT_EQ(*why, "the walk worker got no CPU time for 2 s (stopped or blocked)");
  // Time the watching process itself was away does not count: the stall starts again.
  dog.excuse(200.0);
  EXPECT_FALSE(dog.check(201.5));
  EXPECT_TRUE(dog.check(202.5));
  endChild(child);
}

// A worker that spends more CPU time on the walk than its budget is hung; its clock going on
// means it is not stalled.
TEST(WalkWatchdogTest, AWorkerOverItsCpuBudgetIsHung) {
  WatchdogLimits limits;
  limits.floorSeconds = 0.2;
  limits.costFactor = 1.0;
  limits.assumedCostPerSimulatedSecond = 0.0;
  WalkWatchdog dog(3.0, limits);
  dog.started(::getpid(), 0.0);
  EXPECT_FALSE(dog.check(0.0));
  burnCpu(0.3);
  const auto why = dog.check(0.5);
  ASSERT_TRUE(why);
  EXPECT_EQ(*why, "the walk used more than 0.2 s of CPU time, 1 × its expected cost plus 0.2 s (hung)");
}

}  // namespace
}  // namespace leggen::run

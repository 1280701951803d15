#include "run/walk_watchdog.h"

#include <time.h>

#include <algorithm>
#include <cmath>

#include "io/json_archive.h"

namespace leggen::run {

WalkWatchdog::WalkWatchdog(double walkTime, WatchdogLimits limits)
    : m_walkTime(walkTime),
      m_limits(limits),
      m_costPerSimulatedSecond(limits.assumedCostPerSimulatedSecond) {}

double WalkWatchdog::cpuSeconds() const {
  clockid_t clock;
  timespec ts{};
  if (m_pid <= 0 || clock_getcpuclockid(m_pid, &clock) != 0 || clock_gettime(clock, &ts) != 0) return -1.0;
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double WalkWatchdog::cpuBudget() const {
  return m_limits.floorSeconds + m_limits.costFactor * m_costPerSimulatedSecond * m_walkTime;
}

void WalkWatchdog::started(pid_t pid, double now) {
  m_pid = pid;
  m_cpuAtStart = m_lastCpu = std::max(0.0, cpuSeconds());
  m_lastProgress = now;
}

std::optional<std::string> WalkWatchdog::check(double now) {
  const double cpu = cpuSeconds();
  if (cpu < 0.0) return std::nullopt;  // gone: its pipe will say so
  if (cpu > m_lastCpu) {
    m_lastCpu = cpu;
    m_lastProgress = now;
  }
  if (now - m_lastProgress > m_limits.stallSeconds)
    return "the walk worker got no CPU time for " + io::formatNumber(m_limits.stallSeconds) +
           " s (stopped or blocked)";
  if (cpu - m_cpuAtStart > cpuBudget())
    return "the walk used more than " + io::formatNumber(std::round(cpuBudget() * 10.0) / 10.0) +
           " s of CPU time, " + io::formatNumber(m_limits.costFactor) + " × its expected cost plus " +
           io::formatNumber(m_limits.floorSeconds) + " s (hung)";
  return std::nullopt;
}

double WalkWatchdog::finished(double simulatedTime) {
  const double cpu = cpuSeconds();
  if (cpu >= 0.0 && simulatedTime > 0.0)
    m_costPerSimulatedSecond = std::max(m_costPerSimulatedSecond, (cpu - m_cpuAtStart) / simulatedTime);
  m_pid = -1;
  return cpu >= 0.0 ? cpu - m_cpuAtStart : -1.0;
}

}  // namespace leggen::run

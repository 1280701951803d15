#include "leggen/run/process_walk_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "io/json_archive.h"
#include "leggen/common/assert.h"
#include "leggen/common/error.h"
#include "run/line_io.h"
#include "run/walk_watchdog.h"
#include "run/worker_protocol.h"

namespace leggen {
namespace {

using run::readLine;
using run::readSome;
using run::takeLine;
using run::writeAll;

double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string describeExit(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return "it ended";
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  return "it ended";
}

constexpr int kWatchdogPollMs = 250;
constexpr double kAwaySeconds = 5.0;  // between two looks at the workers: this process was stopped

}  // namespace

ProcessWalkPool::ProcessWalkPool(std::vector<std::string> command, int workers, WatchdogLimits limits)
    : m_command(std::move(command)) {
  if (workers < 1) throw InputError("--workers: must be >= 1, got " + std::to_string(workers));
  m_watchdogs.assign(static_cast<std::size_t>(workers), run::WalkWatchdog(0.0, limits));
  // A worker that dies must not kill us when we write to its pipe.
  ::signal(SIGPIPE, SIG_IGN);
  m_interruptFd = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (m_interruptFd < 0)
    throw std::runtime_error(std::string("cannot create the walk pool's eventfd: ") + std::strerror(errno));
  m_workers.resize(static_cast<std::size_t>(workers));
  try {
    for (Worker& w : m_workers) start(w);
  } catch (...) {
    for (Worker& w : m_workers) stop(w);
    ::close(m_interruptFd);
    throw;
  }
  m_lastLook = monotonicSeconds();
}

ProcessWalkPool::~ProcessWalkPool() {
  for (Worker& w : m_workers) stop(w);
  ::close(m_interruptFd);
}

void ProcessWalkPool::interrupt() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(m_interruptFd, &one, sizeof one);  // cannot block: a counter
}

void ProcessWalkPool::start(Worker& w) {
  int in[2], out[2];
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe for a walk worker: ") + std::strerror(errno));
  std::vector<char*> argv;
  for (std::string& arg : m_command) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a walk worker: ") + std::strerror(errno));
  if (pid == 0) {
    ::dup2(in[0], STDIN_FILENO);
    ::dup2(out[1], STDOUT_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  w = Worker{pid, in[1], out[0], "", {}, std::nullopt};
}

void ProcessWalkPool::stop(Worker& w) {
  if (w.toWorker >= 0) ::close(w.toWorker);
  if (w.fromWorker >= 0) ::close(w.fromWorker);
  if (w.pid > 0) {
    // SIGKILL, not SIGTERM: a stopped worker would keep a SIGTERM pending and never end. A
    // worker holds nothing worth saving.
    ::kill(w.pid, SIGKILL);
    int status = 0;
    ::waitpid(w.pid, &status, 0);
  }
  w = Worker{};
}

// The hand-shake of a setup: the worker answers "ready" or the reason it cannot walk it. It
// takes a millisecond or so, once per worker and setup, so it is waited for.
void ProcessWalkPool::sendSetup(Worker& w, std::size_t id) {
  if (id < w.knows.size() && w.knows[id]) return;
  std::string line;
  if (!writeAll(w.toWorker, run::encodeSetup(setup(id), id)) || !readLine(w.fromWorker, w.pending, line)) {
    const std::string why = describeExit(w.pid);
    w.pid = -1;
    stop(w);
    throw std::runtime_error("walk worker '" + m_command[0] + "' did not start (" + why + ")");
  }
  const io::Json reply = io::Json::parse(line, nullptr, false);
  if (reply.is_object() && reply.contains("error") && reply["error"].is_string()) {
    stop(w);
    throw InputError(reply["error"].get<std::string>());
  }
  if (w.knows.size() <= id) w.knows.resize(id + 1, false);
  w.knows[id] = true;
}

void ProcessWalkPool::prepare(std::size_t id) {
  for (Worker& w : m_workers) sendSetup(w, id);
}

std::vector<pid_t> ProcessWalkPool::workerPids() const {
  std::vector<pid_t> pids;
  for (const Worker& w : m_workers) pids.push_back(w.pid);
  return pids;
}

void ProcessWalkPool::submit(QueuedWalk walk) {
  LEG_DEMAND(walk.setup < setupCount(), "a walk of a setup the pool does not know");
  m_queue.push_back(std::move(walk));
  ++m_unfinished;
}

void ProcessWalkPool::walkEnded(std::size_t w, WalkResult result, double cpuSeconds) {
  m_finished.push_back({m_workers[w].walk->ticket, std::move(result), cpuSeconds});
  m_workers[w].walk.reset();
}

// A worker died (or was killed as hung) during its walk: the walk is crashed, with the reason,
// and a new worker takes the place.
void ProcessWalkPool::workerEnded(std::size_t w, const std::string& reason) {
  const QueuedWalk walk = std::move(*m_workers[w].walk);
  m_workers[w].walk.reset();
  m_workers[w].pid = -1;
  stop(m_workers[w]);
  m_finished.push_back(
      {walk.ticket,
       run::crashedWalk(reason + " while walking " + walk.what, setup(walk.setup).params.walk.failureFitness),
       -1.0});
  start(m_workers[w]);
  ++m_restarts;
}

// Hands the next queued walk to worker `w` if it is idle.
void ProcessWalkPool::dispatch(std::size_t w) {
  Worker& worker = m_workers[w];
  while (!worker.walk && !m_queue.empty()) {
    worker.walk = std::move(m_queue.front());
    m_queue.pop_front();
    const QueuedWalk& walk = *worker.walk;
    sendSetup(worker, walk.setup);
    m_watchdogs[w].setWalkTime(setup(walk.setup).params.walk.time * walksPerGenome(setup(walk.setup)));
    m_watchdogs[w].started(worker.pid, monotonicSeconds());
    if (!writeAll(worker.toWorker, run::encodeJob(walk.genes, walk.setup)))
      workerEnded(w, "the walk worker died (" + describeExit(worker.pid) + ")");
  }
}

FinishedWalk ProcessWalkPool::next() {
  LEG_DEMAND(m_unfinished > 0, "next() with no walk submitted");
  while (m_finished.empty()) {
    for (std::size_t w = 0; w < m_workers.size(); ++w) dispatch(w);
    waitForWorkers();
  }
  FinishedWalk done = std::move(m_finished.front());
  m_finished.pop_front();
  --m_unfinished;
  return done;
}

// One look at the workers: their answers, the interrupt, and the watchdogs.
void ProcessWalkPool::waitForWorkers() {
  std::vector<pollfd> fds{{m_interruptFd, POLLIN, 0}};
  std::vector<std::size_t> owner{m_workers.size()};  // fds[0]: the interrupt, no worker
  for (std::size_t w = 0; w < m_workers.size(); ++w) {
    if (!m_workers[w].walk) continue;
    fds.push_back({m_workers[w].fromWorker, POLLIN, 0});
    owner.push_back(w);
  }
  // Wake up now and then to look for hung workers.
  if (::poll(fds.data(), fds.size(), kWatchdogPollMs) < 0) {
    if (errno == EINTR) return;
    throw std::runtime_error(std::string("waiting for walk workers failed: ") + std::strerror(errno));
  }
  if (fds[0].revents != 0) {
    std::uint64_t count = 0;
    [[maybe_unused]] const ssize_t n = ::read(m_interruptFd, &count, sizeof count);  // resets it
    if (m_onInterrupt) m_onInterrupt();
  }
  for (std::size_t k = 1; k < fds.size(); ++k) {
    if (fds[k].revents == 0) continue;
    const std::size_t w = owner[k];
    Worker& worker = m_workers[w];
    if (!readSome(worker.fromWorker, worker.pending)) {
      workerEnded(w, "the walk worker died (" + describeExit(worker.pid) + ")");
      continue;
    }
    std::string line;
    if (!takeLine(worker.pending, line)) continue;
    WalkResult result;
    try {
      result = run::decodeResult(line);
    } catch (const std::exception& e) {
      result = run::crashedWalk(std::string("the walk worker answered nonsense: ") + e.what(),
                                setup(worker.walk->setup).params.walk.failureFitness);
    }
    const double cpu = m_watchdogs[w].finished(result.simulatedTime);
    walkEnded(w, std::move(result), cpu);
  }
  const double now = monotonicSeconds();
  // A gap far beyond the poll's timeout means this process was not running: stopped with its
  // workers (Ctrl+Z, then fg) or the machine asleep. The workers may not have run again yet.
  const bool weWereAway = now - m_lastLook > kAwaySeconds;
  m_lastLook = now;
  for (std::size_t w = 0; w < m_workers.size(); ++w) {
    if (!m_workers[w].walk) continue;
    if (weWereAway) m_watchdogs[w].excuse(now);
    if (const auto why = m_watchdogs[w].check(now)) {
      ::kill(m_workers[w].pid, SIGKILL);
      describeExit(m_workers[w].pid);  // reaps it
      workerEnded(w, *why + "; it was killed");
    }
  }
}

}  // namespace leggen

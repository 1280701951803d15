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
#include "leggen/common/error.h"
#include "leggen/run/evaluator.h"
#include "run/walk_watchdog.h"
#include "run/worker_protocol.h"

namespace leggen {
namespace {

// Writes all of `text`; false if the reader has gone (EPIPE) or another error occurred.
bool writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Reads what is available into `pending`; false at end of file or on error.
bool readSome(int fd, std::string& pending) {
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    pending.append(buffer, static_cast<std::size_t>(n));
    return true;
  }
}

// Takes one whole line (without its newline) out of `pending`, if there is one.
bool takeLine(std::string& pending, std::string& line) {
  const auto newline = pending.find('\n');
  if (newline == std::string::npos) return false;
  line = pending.substr(0, newline);
  pending.erase(0, newline + 1);
  return true;
}

// Blocks until a whole line arrives; false at end of file.
bool readLine(int fd, std::string& pending, std::string& line) {
  while (!takeLine(pending, line))
    if (!readSome(fd, pending)) return false;
  return true;
}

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

ProcessPoolEvaluator::ProcessPoolEvaluator(const WalkSetup& setup, std::vector<std::string> command,
                                           int workers, WatchdogLimits limits)
    : m_setupLine(run::encodeSetup(setup)),
      m_command(std::move(command)),
      m_failureFitness(setup.params.walk.failureFitness) {
  if (workers < 1) throw InputError("--workers: must be >= 1, got " + std::to_string(workers));
  m_watchdogs.assign(static_cast<std::size_t>(workers), run::WalkWatchdog(setup.params.walk.time, limits));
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
}

ProcessPoolEvaluator::~ProcessPoolEvaluator() {
  for (Worker& w : m_workers) stop(w);
  ::close(m_interruptFd);
}

void ProcessPoolEvaluator::interrupt() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(m_interruptFd, &one, sizeof one);  // cannot block: a counter
}

void ProcessPoolEvaluator::start(Worker& w) {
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
  w = Worker{pid, in[1], out[0], ""};
  // Hand-shake: the worker answers the setup with "ready" or the reason it cannot walk.
  std::string line;
  if (!writeAll(w.toWorker, m_setupLine) || !readLine(w.fromWorker, w.pending, line)) {
    const std::string why = describeExit(w.pid);
    w.pid = -1;
    stop(w);
    throw std::runtime_error("walk worker '" + m_command[0] + "' did not start (" + why + ")");
  }
  const io::Json reply = io::Json::parse(line, nullptr, false);
  if (reply.is_object() && reply.contains("error")) {
    stop(w);
    throw InputError(reply["error"].get<std::string>());
  }
}

void ProcessPoolEvaluator::stop(Worker& w) {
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

std::vector<pid_t> ProcessPoolEvaluator::workerPids() const {
  std::vector<pid_t> pids;
  for (const Worker& w : m_workers) pids.push_back(w.pid);
  return pids;
}

std::vector<WalkResult> ProcessPoolEvaluator::evaluate(const std::vector<std::vector<double>>& genomes,
                                                       const WalkProgress& progress) {
  const std::size_t total = genomes.size();
  std::vector<WalkResult> results(total);
  std::vector<long> job(m_workers.size(), -1);  // genome each worker is walking, or −1
  std::size_t next = 0, done = 0;

  // A worker died (or was killed as hung) while walking genome `i`: score the walk as crashed
  // with the reason, start a new worker.
  auto workerEnded = [&](std::size_t w, const std::string& reason) {
    const long i = job[w];
    m_workers[w].pid = -1;
    stop(m_workers[w]);
    results[i] = run::crashedWalk(reason + " while walking genome " + std::to_string(i), m_failureFitness);
    job[w] = -1;
    ++done;
    if (progress) progress(static_cast<std::size_t>(i), results[i], done, total);
    start(m_workers[w]);
    ++m_restarts;
  };
  auto workerDied = [&](std::size_t w) {
    workerEnded(w, "the walk worker died (" + describeExit(m_workers[w].pid) + ")");
  };
  auto workerHung = [&](std::size_t w, const std::string& why) {
    ::kill(m_workers[w].pid, SIGKILL);
    describeExit(m_workers[w].pid);  // reaps it
    workerEnded(w, why + "; it was killed");
  };
  // Hands the next genome to an idle worker.
  auto dispatch = [&](std::size_t w) {
    while (job[w] < 0 && next < total) {
      job[w] = static_cast<long>(next++);
      m_watchdogs[w].started(m_workers[w].pid, monotonicSeconds());
      if (!writeAll(m_workers[w].toWorker, run::encodeJob(genomes[job[w]]))) workerDied(w);
    }
  };

  for (std::size_t w = 0; w < m_workers.size(); ++w) dispatch(w);
  double lastLook = monotonicSeconds();
  while (done < total) {
    std::vector<pollfd> fds{{m_interruptFd, POLLIN, 0}};
    std::vector<std::size_t> owner{m_workers.size()};  // fds[0]: the interrupt, no worker
    for (std::size_t w = 0; w < m_workers.size(); ++w) {
      if (job[w] < 0) continue;
      fds.push_back({m_workers[w].fromWorker, POLLIN, 0});
      owner.push_back(w);
    }
    // Wake up now and then to look for hung workers.
    if (::poll(fds.data(), fds.size(), kWatchdogPollMs) < 0) {
      if (errno == EINTR) continue;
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
        workerDied(w);
        dispatch(w);
        continue;
      }
      std::string line;
      if (!takeLine(worker.pending, line)) continue;
      try {
        results[job[w]] = run::decodeResult(line);
      } catch (const std::exception& e) {
        results[job[w]] =
            run::crashedWalk(std::string("the walk worker answered nonsense: ") + e.what(), m_failureFitness);
      }
      const std::size_t finished = static_cast<std::size_t>(job[w]);
      m_watchdogs[w].finished(results[finished].simulatedTime);
      job[w] = -1;
      ++done;
      if (progress) progress(finished, results[finished], done, total);
      dispatch(w);
    }
    const double now = monotonicSeconds();
    // A gap far beyond the poll's timeout means this process was not running: stopped with its
    // workers (Ctrl+Z, then fg) or the machine asleep. The workers may not have run again yet.
    const bool weWereAway = now - lastLook > kAwaySeconds;
    lastLook = now;
    for (std::size_t w = 0; w < m_workers.size(); ++w) {
      if (job[w] < 0) continue;
      if (weWereAway) m_watchdogs[w].excuse(now);
      if (const auto why = m_watchdogs[w].check(now)) {
        workerHung(w, *why);
        dispatch(w);
      }
    }
  }
  return results;
}

int runWorkerLoop(int inFd, int outFd) {
  std::string pending, line;
  if (!readLine(inFd, pending, line)) return 2;
  std::unique_ptr<WalkSetup> setup;
  std::unique_ptr<RobotModel> model;
  try {
    setup = std::make_unique<WalkSetup>(run::decodeSetup(line));
    model = std::make_unique<RobotModel>(buildRobotModel(setup->robot, setup->robotSource));
  } catch (const std::exception& e) {
    io::Json reply;
    reply["error"] = e.what();
    writeAll(outFd, reply.dump() + "\n");
    return 2;
  }
  if (!writeAll(outFd, "{\"ready\":true}\n")) return 1;
  while (readLine(inFd, pending, line)) {
    WalkResult result;
    try {
      result = runWalk(*model, setup->params, setup->method, setup->pattern, run::decodeJob(line));
    } catch (const std::exception& e) {
      result = run::crashedWalk(std::string("the walk could not run: ") + e.what(),
                                setup->params.walk.failureFitness);
    }
    if (!writeAll(outFd, run::encodeResult(result))) return 1;
  }
  return 0;
}

}  // namespace leggen

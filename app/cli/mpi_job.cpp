#include "cli/mpi_job.h"

#include <mpi.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>

#include "leggen/common/assert.h"
#include "leggen/run/walk_messages.h"

namespace leggen::cli {
namespace {

// Message tags between rank 0 and a walker rank.
enum Tag : int {
  kHello = 1,   // walker -> 0: its pid and host name, once
  kSetup = 2,   // 0 -> walker: u64 id, then the setup's text (worker protocol)
  kWalk = 3,    // 0 -> walker: a walk message
  kResult = 4,  // walker -> 0: a result message
  kStop = 5,    // 0 -> walker: no more walks
};

void send(const std::string& bytes, int rank, Tag tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD);
}

// Waits for a message (from `source`, any tag, or `tag` from any rank) without spinning: MPI's
// blocking receive polls at full speed, which would take a core from the walks. The sleep grows
// to 1 ms, small against a walk (0.1 to 1 s); `idle` runs between looks.
template <typename Idle>
MPI_Status waitForMessage(int source, int tag, Idle&& idle) {
  std::chrono::microseconds pause(20);
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived) return status;
    idle();
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(1000));
  }
}

std::string receive(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "?";
  return name;
}

// What rank 0's SIGTERM handler prints when the job is ended under it (a rank died elsewhere
// and mpirun or srun stops the others, or the job was cancelled): every walk in flight. Kept in
// fixed buffers, written with write(2), since a signal handler may do nothing else.
constexpr std::size_t kNoteSize = 200;
char* g_inFlight = nullptr;  // one note per walker rank
int g_walkers = 0;

void onTerminate(int signal) {
  constexpr char head[] =
      "\nleggen-cli: the MPI job is being ended (a rank died, or the job was cancelled or hit its "
      "time limit;\nthe launcher's message names the rank). The walkers' walks, by rank:\n";
  [[maybe_unused]] ssize_t n = ::write(STDERR_FILENO, head, sizeof head - 1);
  for (int r = 0; r < g_walkers; ++r) {
    const char* note = g_inFlight + static_cast<std::size_t>(r) * kNoteSize;
    if (note[0] != '\0') n = ::write(STDERR_FILENO, note, std::strlen(note));
  }
  constexpr char tail[] = "Run the same command again: every run resumes from its last checkpoint.\n";
  n = ::write(STDERR_FILENO, tail, sizeof tail - 1);
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

// Rank 0's walkers: the other ranks of the job.
class MpiWalkPool final : public WalkPool {
 public:
  explicit MpiWalkPool(int ranks) : m_walkers(static_cast<std::size_t>(ranks - 1)) {
    const std::string here = hostName();
    for (std::size_t w = 0; w < m_walkers.size(); ++w) {
      const int rank = static_cast<int>(w) + 1;
      const std::string hello = receive(waitForMessage(rank, kHello, [] {}));
      const auto space = hello.find(' ');
      m_walkers[w].pid = std::atol(hello.substr(0, space).c_str());
      m_walkers[w].local = space != std::string::npos && hello.substr(space + 1) == here;
    }
    m_notes.assign(m_walkers.size() * kNoteSize, '\0');
    for (std::size_t w = 0; w < m_walkers.size(); ++w) note(w);
    g_inFlight = m_notes.data();
    g_walkers = static_cast<int>(m_walkers.size());
    ::signal(SIGTERM, onTerminate);
  }
  ~MpiWalkPool() override {
    ::signal(SIGTERM, SIG_DFL);
    g_walkers = 0;
    for (std::size_t w = 0; w < m_walkers.size(); ++w) send("", static_cast<int>(w) + 1, kStop);
  }

  int parallelism() const override { return static_cast<int>(m_walkers.size()); }
  void submit(QueuedWalk walk) override {
    LEG_DEMAND(walk.setup < setupCount(), "a walk of a setup the pool does not know");
    m_queue.push_back(std::move(walk));
    ++m_unfinished;
  }
  std::size_t unfinished() const override { return m_unfinished; }
  std::size_t waiting() const override { return m_queue.size(); }

  FinishedWalk next() override {
    LEG_DEMAND(m_unfinished > 0, "next() with no walk submitted");
    for (std::size_t w = 0; w < m_walkers.size(); ++w) dispatch(w);
    auto lastLook = std::chrono::steady_clock::now();
    const MPI_Status status = waitForMessage(MPI_ANY_SOURCE, kResult, [&] {
      const auto now = std::chrono::steady_clock::now();
      if (now - lastLook < std::chrono::milliseconds(250)) return;
      lastLook = now;
      lookForDeadWalkers();
    });
    const std::size_t w = static_cast<std::size_t>(status.MPI_SOURCE - 1);
    const std::string bytes = receive(status);
    QueuedWalk walk = std::move(*m_walkers[w].walk);
    m_walkers[w].walk.reset();
    note(w);
    --m_unfinished;
    FinishedWalk done{walk.ticket, {}};
    try {
      done.result = decodeResultMessage(bytes);
    } catch (const std::exception& e) {
      done.result = crashedWalkResult(
          std::string("MPI rank ") + std::to_string(w + 1) + " answered nonsense: " + e.what(),
          setup(walk.setup).params.walk.failureFitness);
    }
    dispatch(w);
    return done;
  }

 private:
  struct Walker {
    long pid = 0;
    bool local = false;       // on this host: its death can be seen here
    std::vector<bool> knows;  // setup ids it has been sent
    std::optional<QueuedWalk> walk;
  };

  void dispatch(std::size_t w) {
    Walker& walker = m_walkers[w];
    if (walker.walk || m_queue.empty()) return;
    walker.walk = std::move(m_queue.front());
    m_queue.pop_front();
    const int rank = static_cast<int>(w) + 1;
    const std::size_t id = walker.walk->setup;
    if (walker.knows.size() <= id) walker.knows.resize(id + 1, false);
    if (!walker.knows[id]) {
      std::string message(8, '\0');
      const std::uint64_t id64 = id;
      std::memcpy(message.data(), &id64, 8);
      send(message + setupText(id), rank, kSetup);
      walker.knows[id] = true;
    }
    note(w);
    send(encodeWalkMessage(id, walker.walk->genes), rank, kWalk);
  }

  // What onTerminate says of walker `w`: its walk, or that it is between two.
  void note(std::size_t w) {
    const Walker& walker = m_walkers[w];
    std::snprintf(&m_notes[w * kNoteSize], kNoteSize, "  rank %zu (pid %ld): %s\n", w + 1, walker.pid,
                  walker.walk ? walker.walk->what.c_str() : "between walks");
  }

  // A walker rank on this host that has ended (gone, or a zombie its launcher has not reaped)
  // ends the job at once, naming it and its walk (if it was on one); a rank elsewhere is seen by mpirun or
  // srun, which ends the job (onTerminate then names the walks in flight).
  void lookForDeadWalkers() {
    for (std::size_t w = 0; w < m_walkers.size(); ++w) {
      const Walker& walker = m_walkers[w];
      if (!walker.local) continue;
      std::ifstream stat("/proc/" + std::to_string(walker.pid) + "/stat");
      std::string pid, name, state;
      const bool alive = static_cast<bool>(stat >> pid >> name >> state) && state != "Z" && state != "X";
      if (alive) continue;
      const std::string what = walker.walk ? "while walking " + walker.walk->what : "between walks";
      std::fprintf(stderr,
                   "\nerror: MPI rank %zu (pid %ld) died %s; the job stops. Run the same command again: "
                   "every run resumes from its last checkpoint.\n",
                   w + 1, walker.pid, what.c_str());
      std::fflush(stderr);
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }

  std::vector<Walker> m_walkers;  // rank w + 1
  std::deque<QueuedWalk> m_queue;
  std::size_t m_unfinished = 0;
  std::vector<char> m_notes;  // g_inFlight
};

struct KnownSetup {
  WalkSetup setup;
  RobotModel model;
};

}  // namespace

bool MpiJob::wanted(const std::string& command) {
  if (command != "batch" && command != "evolve" && command != "resume") return false;
  // mpirun sets OMPI_COMM_WORLD_SIZE; srun --mpi=pmix sets PMIX_RANK.
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

MpiJob::MpiJob(int& argc, char**& argv) {
  if (MPI_Init(&argc, &argv) != MPI_SUCCESS) throw std::runtime_error("MPI_Init failed");
  MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &m_size);
  if (m_rank > 0) {
    send(std::to_string(::getpid()) + " " + hostName(), 0, kHello);
  } else if (m_size > 1) {
    m_pool = std::make_unique<MpiWalkPool>(m_size);
  }
}

MpiJob::~MpiJob() {
  m_pool.reset();  // tells the walkers to stop
  MPI_Finalize();
}

int MpiJob::serveWalks() {
  std::map<std::uint64_t, std::unique_ptr<KnownSetup>> setups;  // a few KB each, one per experiment
  std::vector<double> genes;
  for (;;) {
    const MPI_Status status = waitForMessage(0, MPI_ANY_TAG, [] {});
    const std::string bytes = receive(status);
    if (status.MPI_TAG == kStop) return 0;
    if (status.MPI_TAG == kSetup) {
      std::uint64_t id = 0;
      std::memcpy(&id, bytes.data(), 8);
      try {
        WalkSetup setup = decodeSetupMessage(bytes.substr(8));
        RobotModel model = buildRobotModel(setup.robot, setup.robotSource);
        setups[id] = std::make_unique<KnownSetup>(KnownSetup{std::move(setup), std::move(model)});
      } catch (const std::exception& e) {
        setups.erase(id);  // its walks are answered as crashed, with the reason below
        std::fprintf(stderr, "MPI rank %d: setup %llu refused: %s\n", m_rank,
                     static_cast<unsigned long long>(id), e.what());
      }
      continue;
    }
    WalkResult result;
    std::uint64_t id = 0;
    try {
      decodeWalkMessage(bytes, id, genes);
      const auto known = setups.find(id);
      if (known == setups.end()) throw std::runtime_error("setup " + std::to_string(id) + " is unknown here");
      const KnownSetup& s = *known->second;
      result = scoreWalk(s.model, s.setup, genes);
    } catch (const std::exception& e) {
      const auto known = setups.find(id);
      result =
          crashedWalkResult("MPI rank " + std::to_string(m_rank) + ": the walk could not run: " + e.what(),
                            known == setups.end() ? 0.0 : known->second->setup.params.walk.failureFitness);
    }
    send(encodeResultMessage(result), 0, kResult);
  }
}

}  // namespace leggen::cli

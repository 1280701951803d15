// leggen-workbench-bench: walks per second of an evolution in the workbench window against the
// same evolution headless (`leggen-cli evolve`), in one program and alternating, so both arms
// see the same machine. It also says where the window's process spends its CPU (per thread) and
// how often its event loop turned. The target: the window within 10 % of headless.
//
//   leggen-workbench-bench [--robot FILE] [--set KEY=VALUE]... [--method M] [--pattern P]
//                          [--seed N] [--workers N] [--repeats N] [--probe-ms N] [--no-follow] [--keep DIR]
//
// Under Xvfb (xvfb-run) the window has its OpenGL viewport and follows the champion; without a
// display it runs offscreen with the viewport's placeholder.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "leggen/common/error.h"
#include "leggen/control/gait.h"
#include "leggen/robot/params.h"
#include "viewport/replay_bar.h"
#include "viewport/viewport_panel.h"
#include "workbench/evolution_panel.h"
#include "workbench/main_window.h"

extern char** environ;

namespace {

struct Options {
  std::string robot = "robots/tetra_l3j.json";
  std::vector<std::string> sets;
  std::string method = "angles";
  std::string pattern = "trot";
  unsigned long long seed = 7;
  int workers = 2;
  int repeats = 3;
  int probeMs = 100;
  bool follow = true;
  std::string keep;
};

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(
      stderr,
      "leggen-workbench-bench: %s\n"
      "usage: leggen-workbench-bench [--robot FILE] [--set KEY=VALUE]... [--method M] [--pattern P]\n"
      "                              [--seed N] [--workers N] [--repeats N] [--probe-ms N] [--no-follow] "
      "[--keep DIR]\n",
      problem.c_str());
  std::exit(2);
}

long long positive(const std::string& flag, const std::string& text) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(text, &used);
    if (used == text.size() && v > 0) return v;
  } catch (const std::exception&) {
  }
  usage(flag + ": expected a whole number > 0, got '" + text + "'");
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--no-follow") {
      o.follow = false;
      continue;
    }
    if (a == "--help" || a == "-h") usage("the window's walks/s against leggen-cli evolve's");
    if (i + 1 >= argc) usage(a + ": missing value (or unknown option)");
    const std::string v = argv[++i];
    if (a == "--robot")
      o.robot = v;
    else if (a == "--set")
      o.sets.push_back(v);
    else if (a == "--method")
      o.method = v;
    else if (a == "--pattern")
      o.pattern = v;
    else if (a == "--seed")
      o.seed = static_cast<unsigned long long>(positive(a, v));
    else if (a == "--workers")
      o.workers = static_cast<int>(positive(a, v));
    else if (a == "--repeats")
      o.repeats = static_cast<int>(positive(a, v));
    else if (a == "--probe-ms")
      o.probeMs = static_cast<int>(positive(a, v));
    else if (a == "--keep")
      o.keep = v;
    else
      usage("unknown option " + a);
  }
  return o;
}

std::string readBytes(const QString& path) {
  std::ifstream in(path.toStdString(), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Walks of a run folder: individuals.csv has a header and one row per walk.
long walksOf(const QString& dir) {
  const std::string text = readBytes(dir + "/individuals.csv");
  return static_cast<long>(std::count(text.begin(), text.end(), '\n')) - 1;
}

double cpuSeconds(const rusage& r) {
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec) * 1e-6;
}

double cpuOf(int who) {
  rusage r{};
  ::getrusage(who, &r);
  return cpuSeconds(r);
}

// The name and CPU seconds (user + system: stat fields 14 and 15) of a /proc/.../stat text.
bool parseStat(const std::string& stat, std::string& name, double& cpu) {
  const auto open = stat.find('('), close = stat.rfind(')');
  if (open == std::string::npos || close == std::string::npos) return false;
  std::istringstream rest(stat.substr(close + 2));
  const std::vector<std::string> fields{std::istream_iterator<std::string>(rest), {}};
  if (fields.size() < 13) return false;
  name = stat.substr(open + 1, close - open - 1);
  cpu = (std::stod(fields[11]) + std::stod(fields[12])) / static_cast<double>(::sysconf(_SC_CLK_TCK));
  return true;
}

// CPU seconds of each live thread of this process, by thread name.
std::map<std::string, double> threadCpu() {
  std::map<std::string, double> out;
  std::string name;
  double cpu = 0;
  for (const QString& tid : QDir("/proc/self/task").entryList(QDir::Dirs | QDir::NoDotAndDotDot))
    if (parseStat(readBytes("/proc/self/task/" + tid + "/stat"), name, cpu)) out[name] += cpu;
  return out;
}

// CPU seconds of the display server (Xvfb, Xorg, Xwayland), which puts the window's pictures on
// the screen; -1 if there is none this user can see.
double displayServerCpu() {
  double total = -1;
  std::string name;
  double cpu = 0;
  for (const QString& pid : QDir("/proc").entryList(QDir::Dirs | QDir::NoDotAndDotDot))
    if (parseStat(readBytes("/proc/" + pid + "/stat"), name, cpu) &&
        (name == "Xvfb" || name == "Xorg" || name == "Xwayland"))
      total = std::max(total, 0.0) + cpu;
  return total;
}

struct Arm {
  double seconds = 0;
  long walks = 0;
  double ownCpu = 0;      // the leggen-cli evolve process, or the window's process
  double workersCpu = 0;  // the walk worker processes
  std::string walkRows;   // individuals.csv: the same run must give the same bytes
  double walksPerSecond() const { return walks / seconds; }
};

Arm runHeadless(const Options& o, const std::string& cli, const QString& dir) {
  std::vector<std::string> args{cli,         "evolve",
                                "--robot",   o.robot,
                                "--method",  o.method,
                                "--pattern", o.pattern,
                                "--seed",    std::to_string(o.seed),
                                "--workers", std::to_string(o.workers),
                                "--out",     dir.toStdString()};
  for (const std::string& s : o.sets) args.insert(args.end(), {"--set", s});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  QElapsedTimer clock;
  clock.start();
  pid_t pid = 0;
  if (posix_spawn(&pid, cli.c_str(), &actions, nullptr, argv.data(), environ) != 0)
    usage("cannot start " + cli);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  rusage usage_{};
  ::wait4(pid, &status, 0, &usage_);  // the CLI's CPU with its (reaped) workers'
  Arm arm;
  arm.seconds = clock.elapsed() / 1000.0;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr,
                 "leggen-workbench-bench: `%s evolve ...` failed (exit %d); run it by hand to see why\n",
                 cli.c_str(), WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    std::exit(1);
  }
  arm.walks = walksOf(dir);
  arm.workersCpu = cpuSeconds(usage_);  // with leggen-cli evolve's own (small, not separable)
  arm.walkRows = readBytes(dir + "/individuals.csv");
  return arm;
}

struct WindowArm : Arm {
  std::map<std::string, double> threads;  // CPU seconds by thread name during the run
  double exitedThreadsCpu = 0;            // of threads that ended during the run
  std::vector<double> lateMs;             // how late each tick of the probe timer came
  int replays = 0;                        // champion replays the viewport followed
  double displayCpu = -1;                 // the display server's, during the run (-1: none)
};

WindowArm runWindow(const Options& o, const std::string& cli, const QString& runsDir) {
  leggen::ui::MainWindow window;
  window.setAskOnClose(false);
  window.setRunsDirectory(runsDir);
  window.controller()->setWorkerProgram(QString::fromStdString(cli));
  if (!window.openRobot(QString::fromStdString(o.robot))) usage("cannot open robot " + o.robot);
  leggen::Params params = leggen::defaultParams();
  for (const std::string& s : o.sets) leggen::applyOverride(params, s);
  window.evolutionPanel()->setSettings(params, leggen::parseGaitMethod(o.method),
                                       leggen::parseGaitPattern(o.pattern), o.seed);
  window.evolutionPanel()->setWorkers(o.workers);
  window.viewportPanel()->bar()->followChampionBox()->setChecked(o.follow);
  window.resize(1280, 800);
  window.show();
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 500) QCoreApplication::processEvents(QEventLoop::AllEvents, 50);

  WindowArm arm;
  QObject::connect(window.viewportPanel(), &leggen::ui::ViewportPanel::replayStarted, [&] { ++arm.replays; });
  // The event loop's responsiveness: how late a timer in the GUI thread fires. Its wake-ups cost
  // the walks too (each one is a switch on a busy core): a slow probe measures, a fast one adds.
  QTimer timer;
  timer.setTimerType(Qt::PreciseTimer);
  timer.setInterval(o.probeMs);
  QElapsedTimer sinceTick;
  QObject::connect(&timer, &QTimer::timeout, [&] {
    arm.lateMs.push_back(std::max(0.0, sinceTick.nsecsElapsed() * 1e-6 - o.probeMs));
    sinceTick.restart();
  });
  QEventLoop loop;
  QObject::connect(window.controller(), &leggen::ui::EvolutionController::ended, &loop, &QEventLoop::quit);
  QObject::connect(window.controller(), &leggen::ui::EvolutionController::failed, [&](const QString& m) {
    std::fprintf(stderr, "leggen-workbench-bench: the window's run failed: %s\n", qPrintable(m));
    std::exit(1);
  });
  const double selfBefore = cpuOf(RUSAGE_SELF), childrenBefore = cpuOf(RUSAGE_CHILDREN);
  const std::map<std::string, double> threadsBefore = threadCpu();
  const double displayBefore = displayServerCpu();
  QElapsedTimer clock;
  clock.start();
  sinceTick.start();
  timer.start();
  if (!window.startRun()) usage("the window refused to start: " + window.lastMessage().toStdString());
  loop.exec();
  timer.stop();
  arm.seconds = clock.elapsed() / 1000.0;
  arm.ownCpu = cpuOf(RUSAGE_SELF) - selfBefore;
  arm.workersCpu = cpuOf(RUSAGE_CHILDREN) - childrenBefore;
  if (displayBefore >= 0) arm.displayCpu = displayServerCpu() - displayBefore;
  double listed = 0;
  for (const auto& [name, cpu] : threadCpu()) {
    const auto before = threadsBefore.find(name);
    const double used = cpu - (before == threadsBefore.end() ? 0.0 : before->second);
    arm.threads[name] = used;
    listed += used;
  }
  arm.exitedThreadsCpu = std::max(0.0, arm.ownCpu - listed);
  arm.walks = walksOf(window.currentRunDir());
  arm.walkRows = readBytes(window.currentRunDir() + "/individuals.csv");
  window.viewportPanel()->waitForReplay();
  return arm;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);  // the window's settings away from the user's
  QApplication app(argc, argv);
  QApplication::setOrganizationName("LegGenBench");
  QApplication::setApplicationName("workbench_bench");
  const Options o = parse(argc, argv);
  try {
    leggen::Params check = leggen::defaultParams();
    for (const std::string& s : o.sets) leggen::applyOverride(check, s);
    leggen::parseGaitMethod(o.method);
    leggen::parseGaitPattern(o.pattern);
  } catch (const std::exception& e) {
    usage(e.what());
  }
  const std::string cli = LEG_CLI_PATH;
  QTemporaryDir tmp;
  const QString root = o.keep.empty() ? tmp.path() : QString::fromStdString(o.keep);
  if (!QDir().mkpath(root)) usage("cannot make " + root.toStdString());

  std::printf("Workbench throughput: %s, %s %s, seed %llu, %d workers, platform %s, viewport %s\n",
              o.robot.c_str(), o.method.c_str(), o.pattern.c_str(), o.seed, o.workers,
              qPrintable(QGuiApplication::platformName()),
              QGuiApplication::platformName() == "offscreen"
                  ? "placeholder (no OpenGL)"
                  : (o.follow ? "OpenGL, following the champion" : "OpenGL, idle"));
  for (const std::string& s : o.sets) std::printf("  --set %s\n", s.c_str());
  std::printf("%-6s %-9s %7s %9s %8s %11s %12s\n", "repeat", "arm", "walks", "seconds", "walks/s",
              "own CPU s", "workers CPU s");
  std::vector<double> ratios;
  bool sameRuns = true;
  for (int r = 0; r < o.repeats; ++r) {
    // Alternate which arm goes first, so a drift of the machine's speed does not favour one.
    Arm headless;
    WindowArm window;
    const QString dir = QDir(root).filePath(QString("r%1").arg(r + 1));
    const auto doHeadless = [&] { headless = runHeadless(o, cli, dir + "-headless"); };
    const auto doWindow = [&] { window = runWindow(o, cli, dir + "-window"); };
    if (r % 2 == 0)
      doHeadless(), doWindow();
    else
      doWindow(), doHeadless();
    std::printf("%-6d %-9s %7ld %9.2f %8.3f %11s %12.1f\n", r + 1, "headless", headless.walks,
                headless.seconds, headless.walksPerSecond(), "-", headless.workersCpu);
    std::printf("%-6d %-9s %7ld %9.2f %8.3f %11.2f %12.1f\n", r + 1, "window", window.walks, window.seconds,
                window.walksPerSecond(), window.ownCpu, window.workersCpu);
    std::printf("       window process CPU by thread:");
    for (const auto& [name, cpu] : window.threads)
      if (cpu >= 0.005) std::printf(" %s %.2f s,", name.c_str(), cpu);
    std::printf(" threads that ended %.2f s\n", window.exitedThreadsCpu);
    if (window.displayCpu >= 0)
      std::printf("       display server CPU during the run: %.2f s\n", window.displayCpu);
    std::vector<double> late = window.lateMs;
    std::sort(late.begin(), late.end());
    const auto over50 = late.end() - std::lower_bound(late.begin(), late.end(), 50.0);
    std::printf(
        "       event loop: a %d ms timer, %zu ticks, late by %.1f ms at the median, %.1f ms at the 99th "
        "percentile, %.0f ms at most (%td ticks 50 ms late or more); %d champion replays\n",
        o.probeMs, late.size(), late.empty() ? 0.0 : late[late.size() / 2],
        late.empty() ? 0.0 : late[late.size() * 99 / 100], late.empty() ? 0.0 : late.back(), over50,
        window.replays);
    std::printf("       workers' CPU per walk, window / headless: %.3f\n",
                (window.workersCpu / window.walks) / (headless.workersCpu / headless.walks));
    sameRuns = sameRuns && headless.walkRows == window.walkRows;
    ratios.push_back(window.walksPerSecond() / headless.walksPerSecond());
    std::printf("       ratio window / headless %.3f\n", ratios.back());
    std::fflush(stdout);
  }
  std::printf("Median ratio window / headless over %d repeats: %.3f (min %.3f, max %.3f); target >= 0.90\n",
              o.repeats, median(ratios), *std::min_element(ratios.begin(), ratios.end()),
              *std::max_element(ratios.begin(), ratios.end()));
  std::printf("Both arms evolved the same run (individuals.csv identical): %s\n", sameRuns ? "yes" : "NO");
  return sameRuns ? 0 : 1;
}

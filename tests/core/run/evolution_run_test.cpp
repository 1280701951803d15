#include "leggen/run/evolution_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "leggen/run/batch_report.h"
#include "leggen/run/champion_file.h"
#include "shell_run.h"
#include "test_support.h"
#include "tiny_run.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;
using testing::FreshDir;
using testing::freshDir;
using testing::generationsWithoutTime;
using testing::readFile;

// A tiny run: 6 individuals, 4 generations after the first, 2 s walks.
RunConfig tinyConfig(std::uint64_t seed = 3) {
  return testing::tinyRunConfig("robots/tetra_l2j.json", 6, 4, seed);
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) { return testing::readCsvCells(path); }

std::string optimizerState(const std::string& dir) {
  return nlohmann::json::parse(readFile(dir + "/checkpoint.json")).at("optimizer").dump();
}

void expectSameRun(const std::string& a, const std::string& b) {
  EXPECT_EQ(readFile(a + "/individuals.csv"), readFile(b + "/individuals.csv"));
  EXPECT_EQ(generationsWithoutTime(a), generationsWithoutTime(b));
  EXPECT_EQ(readFile(a + "/champion.json"), readFile(b + "/champion.json"));
  EXPECT_EQ(optimizerState(a), optimizerState(b));
}

TEST(EvolutionRunTest, TinyRunWritesEveryFileAndBestNeverDecreases) {
  const std::string dir = freshDir("run_tiny", FreshDir::Absent);
  const RunConfig config = tinyConfig();
  auto run = EvolutionRun::create(dir, config);
  SerialEvaluator evaluator(config.setup);
  std::vector<GenerationStats> log;
  std::vector<std::vector<double>> reported;  // generation, index, F, D, G, B of every walk
  RunProgress progress;
  progress.onWalk = [&](const WalkDone& w) {
    reported.push_back({double(w.generation), double(w.index), w.walk.fitness, w.walk.distance,
                        w.walk.instability, w.walk.contacts});
  };
  std::vector<WalkRow> rows;
  progress.onGeneration = [&](const GenerationDone& g) {
    log.push_back(g.stats);
    EXPECT_EQ(g.champion.walk.fitness, g.stats.best);  // the champion is the best so far
    rows.insert(rows.end(), g.walks.begin(), g.walks.end());
  };
  run->run(evaluator, progress);
  ASSERT_TRUE(run->finished());
  ASSERT_EQ(log.size(), 5u);  // the initial generation and 4 bred ones
  for (std::size_t g = 1; g < log.size(); ++g) EXPECT_GE(log[g].best, log[g - 1].best);

  // generations.csv: a header and one row per generation, matching the log.
  const auto generations = readCsv(dir + "/generations.csv");
  ASSERT_EQ(generations.size(), 6u);
  EXPECT_EQ(generations[0][0], "generation");
  EXPECT_EQ(generations[0].back(), "elapsed_s");
  for (std::size_t g = 0; g < log.size(); ++g) {
    EXPECT_EQ(std::stoi(generations[g + 1][0]), log[g].generation);
    EXPECT_EQ(std::stod(generations[g + 1][2]), log[g].best);
    EXPECT_EQ(std::stod(generations[g + 1][3]), log[g].mean);
  }
  // individuals.csv: one row per walk (copies that kept their parent's score were not walked),
  // with 8 fixed columns and 18 genes.
  const auto individuals = readCsv(dir + "/individuals.csv");
  EXPECT_EQ(individuals.size() - 1, log.back().evaluations);
  EXPECT_EQ(individuals[0].size(), 8u + 18u);
  EXPECT_EQ(individuals[0][8], "s0.FL.hip");
  double best = -1e300;
  for (std::size_t i = 1; i < individuals.size(); ++i) best = std::max(best, std::stod(individuals[i][2]));
  // Each walk was reported as it finished with exactly the figures recorded for it (the CSV
  // writes round-trip precision; a serial evaluator finishes walks in row order).
  ASSERT_EQ(reported.size(), individuals.size() - 1);
  for (std::size_t i = 0; i < reported.size(); ++i)
    for (std::size_t c = 0; c < 6; ++c)
      EXPECT_EQ(reported[i][c], std::stod(individuals[i + 1][c])) << "row " << i + 1 << " column " << c;
  EXPECT_EQ(best, log.back().best);
  // Each generation handed over its rows of individuals.csv: the same walks, figures and genes.
  ASSERT_EQ(rows.size(), individuals.size() - 1);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::vector<std::string>& cells = individuals[i + 1];
    EXPECT_EQ(rows[i].generation, std::stoi(cells[0]));
    EXPECT_EQ(rows[i].index, std::stoul(cells[1]));
    EXPECT_EQ(rows[i].walk.fitness, std::stod(cells[2]));
    EXPECT_EQ(rows[i].walk.distance, std::stod(cells[3]));
    EXPECT_EQ(toString(rows[i].walk.outcome), cells[7]);
    ASSERT_EQ(rows[i].genes.size(), 18u);
    EXPECT_EQ(rows[i].genes[17], std::stod(cells[8 + 17]));
  }
  // config.json records the inputs; champion.json replays to its own figures.
  const auto config_ = nlohmann::json::parse(readFile(dir + "/config.json"));
  EXPECT_EQ(config_["seed"], 3);
  EXPECT_EQ(config_["optimizer"], "ga");
  EXPECT_EQ(config_["scaling"], "shift");
  EXPECT_EQ(config_["params"]["ga"]["population"], 6);
  const ChampionFile champion = readChampionFile(dir + "/champion.json");
  EXPECT_EQ(champion.figures.fitness, log.back().best);
  const RobotModel model = buildRobotModel(champion.setup.robot, champion.setup.robotSource);
  const WalkResult again =
      runWalk(model, champion.setup.params, champion.setup.method, champion.setup.pattern, champion.genes);
  EXPECT_EQ(again.fitness, champion.figures.fitness);
  EXPECT_EQ(again.distance, champion.figures.distance);
  EXPECT_EQ(again.instability, champion.figures.instability);
  EXPECT_EQ(again.contacts, champion.figures.contacts);
}

TEST(EvolutionRunTest, OneAndTwoWorkersGiveTheSameRun) {
  const RunConfig config = tinyConfig(5);
  const std::string one = freshDir("run_one_worker", FreshDir::Absent);
  const std::string two = freshDir("run_two_workers", FreshDir::Absent);
  {
    ProcessPoolEvaluator evaluator(config.setup, {LEG_CLI_PATH, "worker"}, 1);
    EvolutionRun::create(one, config)->run(evaluator);
  }
  {
    ProcessPoolEvaluator evaluator(config.setup, {LEG_CLI_PATH, "worker"}, 2);
    EvolutionRun::create(two, config)->run(evaluator);
  }
  expectSameRun(one, two);
}

// Interrupted after two generations, with a half-written row left in each CSV (as a kill in the
// middle of a write leaves it): the resumed run ends exactly as the uninterrupted one.
TEST(EvolutionRunTest, ResumedRunEqualsUninterruptedRun) {
  const RunConfig config = tinyConfig(7);
  SerialEvaluator evaluator(config.setup);
  const std::string whole = freshDir("run_whole", FreshDir::Absent);
  const std::string cut = freshDir("run_cut", FreshDir::Absent);
  EvolutionRun::create(whole, config)->run(evaluator);
  {
    auto run = EvolutionRun::create(cut, config);
    run->step(evaluator);
    run->step(evaluator);
  }
  std::ofstream(cut + "/individuals.csv", std::ios::app) << "2,0,0.123,0.4";
  std::ofstream(cut + "/generations.csv", std::ios::app) << "2,18,0.5";
  auto resumed = EvolutionRun::open(cut);
  EXPECT_FALSE(resumed->finished());
  EXPECT_EQ(resumed->generation(), 2);
  resumed->run(evaluator);
  EXPECT_TRUE(resumed->finished());
  expectSameRun(whole, cut);
  // Opening a finished run (once this one has let go of the folder) leaves it finished.
  resumed.reset();
  EXPECT_TRUE(EvolutionRun::open(cut)->finished());
}

// The real thing: `leggen-cli evolve` killed with SIGKILL at some moment, then
// `leggen-cli resume`, against an uninterrupted `leggen-cli evolve`.
TEST(EvolutionRunTest, KilledProcessResumesToTheSameResult) {
  const std::string whole = freshDir("run_cli_whole", FreshDir::Absent);
  const std::string killed = freshDir("run_cli_killed", FreshDir::Absent);
  const std::string args = std::string(" evolve --robot ") + testing::repoPath("robots/tetra_l2j.json") +
                           " --seed 11 --workers 2 --walk-time 2 --set ga.population=8"
                           " --set ga.generations=30 --out ";
  const testing::ShellRun uninterrupted = testing::runInShell(LEG_CLI_PATH + args + whole);
  ASSERT_EQ(uninterrupted.status, 0) << uninterrupted.output;
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c",
            (std::string("exec ") + LEG_CLI_PATH + args + killed + " > /dev/null 2>&1").c_str(), nullptr);
    ::_exit(127);
  }
  // Kill it once a few generations are on disk.
  for (int i = 0; i < 400; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (readCsv(killed + "/generations.csv").size() >= 4) break;
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  const testing::ShellRun resume =
      testing::runInShell(std::string(LEG_CLI_PATH) + " resume " + killed + " --workers 1");
  ASSERT_EQ(resume.status, 0) << resume.output;
  expectSameRun(whole, killed);
}

// A small tmpfs as the output disk (needs the right to mount, as root has on the test machines;
// elsewhere the test is skipped, saying why).
class SmallDisk {
 public:
  SmallDisk(const std::string& dir, const char* size) : m_dir(dir) {
    fs::create_directories(dir);
    m_mounted =
        testing::runInShell("mount -t tmpfs -o size=" + std::string(size) + " tmpfs " + dir).status == 0;
  }
  ~SmallDisk() {
    if (m_mounted) testing::runInShell("umount " + m_dir);
  }
  bool mounted() const { return m_mounted; }
  bool grow(const char* size) {
    return testing::runInShell("mount -o remount,size=" + std::string(size) + " " + m_dir).status == 0;
  }

 private:
  std::string m_dir;
  bool m_mounted = false;
};

// A disk that fills up during a run: `evolve` stops with exit status 1 (the machine failed, not
// the input) naming the file and "No space left on device"; the last checkpoint is intact, so
// once there is room `resume` finishes the run exactly as a run that never met a full disk.
TEST(EvolutionRunTest, AFullDiskStopsTheRunAndResumeAfterwardsEqualsAnUninterruptedRun) {
  const std::string whole = freshDir("run_disk_whole", FreshDir::Absent);
  const std::string mountPoint = freshDir("run_disk_small", FreshDir::Empty);
  SmallDisk disk(mountPoint, "48k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  const std::string full = mountPoint + "/run";
  const std::string args = std::string(" evolve --robot ") + testing::repoPath("robots/tetra_l2j.json") +
                           " --seed 5 --workers 1 --walk-time 1 --set ga.population=10"
                           " --set ga.generations=30 --set verify.time_step=0 --out ";
  const testing::ShellRun uninterrupted = testing::runInShell(LEG_CLI_PATH + args + whole);
  ASSERT_EQ(uninterrupted.status, 0) << uninterrupted.output;
  const testing::ShellRun filled = testing::runInShell(LEG_CLI_PATH + args + full);
  EXPECT_EQ(filled.status, 1) << filled.output;
  EXPECT_THAT(filled.output, ::testing::HasSubstr("No space left on device"));
  auto cut = EvolutionRun::open(full);  // the checkpoint reads and vouches for the folder
  EXPECT_FALSE(cut->finished());
  EXPECT_GT(cut->generation(), 0);
  cut.reset();
  ASSERT_TRUE(disk.grow("16m"));
  const testing::ShellRun resume = testing::runInShell(std::string(LEG_CLI_PATH) + " resume " + full);
  ASSERT_EQ(resume.status, 0) << resume.output;
  expectSameRun(whole, full);
}

// A disk too small for even the new run's files: nothing of a run is left behind (no folder
// that `resume` would call "no run" while evolve refuses it), exit status 1.
TEST(EvolutionRunTest, ARunThatCannotBeCreatedLeavesNothingBehind) {
  const std::string mountPoint = freshDir("run_disk_tiny", FreshDir::Empty);
  SmallDisk disk(mountPoint, "8k");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  const testing::ShellRun r = testing::runInShell(std::string(LEG_CLI_PATH) + " evolve --robot " +
                                                  testing::repoPath("robots/tetra_l2j.json") + " --out " +
                                                  mountPoint + "/run --walk-time 1");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr("No space left on device"));
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(mountPoint + "/run"))
    left.push_back(entry.path().filename());
  EXPECT_THAT(left, ::testing::IsEmpty());
}

TEST(EvolutionRunTest, BadFoldersAreReported) {
  const RunConfig config = tinyConfig();
  const std::string dir = freshDir("run_occupied", FreshDir::Absent);
  EvolutionRun::create(dir, config);
  EXPECT_NE(testing::inputErrorOf([&] { EvolutionRun::create(dir, config); }).find("already holds a run"),
            std::string::npos);
  const std::string absent = freshDir("run_empty", FreshDir::Absent);
  EXPECT_NE(testing::inputErrorOf([&] { EvolutionRun::open(absent); }).find("holds no run"),
            std::string::npos);
  // A CSV shorter than its checkpoint says is damage, not something to paper over.
  fs::resize_file(dir + "/individuals.csv", 10);
  EXPECT_NE(testing::inputErrorOf([&] { EvolutionRun::open(dir); }).find("damaged"), std::string::npos);
}

// A copy of the finished run `source` in a fresh folder named `name`.
std::string copyOf(const std::string& source, const std::string& name) {
  const std::string dir = freshDir("run_" + name, FreshDir::Absent);
  fs::copy(source, dir, fs::copy_options::recursive);
  return dir;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The checkpoint vouches for config.json and the logs (SHA-256 of each, as far as it saw them)
// and its generation must agree with generations.csv: any other change is named as damage, and
// the folder is left as it was.
TEST(EvolutionRunTest, ATamperedFolderIsNamedAsDamaged) {
  const RunConfig config = tinyConfig(13);
  SerialEvaluator evaluator(config.setup);
  const std::string finished = freshDir("run_vouched_finished", FreshDir::Absent);
  const std::string unfinished = freshDir("run_vouched_unfinished", FreshDir::Absent);
  EvolutionRun::create(finished, config)->run(evaluator);
  {
    auto run = EvolutionRun::create(unfinished, config);
    run->step(evaluator);
    run->step(evaluator);
  }
  const nlohmann::json checkpoint = nlohmann::json::parse(readFile(finished + "/checkpoint.json"));
  ASSERT_TRUE(checkpoint.contains("sha256"));
  EXPECT_EQ(checkpoint["sha256"]["config.json"].get<std::string>().size(), 64u);

  const auto damage = [](const std::string& dir) {
    return testing::inputErrorOf([&] { EvolutionRun::open(dir); });
  };
  for (const std::string& source : {finished, unfinished}) {
    const bool done = source == finished;
    const std::string tag = done ? "f" : "u";
    // The generation of the checkpoint edited, far out and negative.
    for (int generation : {999, -5}) {
      const std::string dir = copyOf(source, "gen" + std::to_string(generation) + tag);
      nlohmann::json edited = nlohmann::json::parse(readFile(dir + "/checkpoint.json"));
      edited["generation"] = generation;
      writeText(dir + "/checkpoint.json", edited.dump());
      EXPECT_EQ(damage(dir), dir + ": the run folder is damaged: its checkpoint is at generation " +
                                 std::to_string(generation) + (done ? " (finished)" : "") +
                                 ", its optimizer at " + (done ? "4" : "2") +
                                 ", and generations.csv ends at generation " + (done ? "4" : "1"));
    }
    // The seed in config.json edited.
    {
      const std::string dir = copyOf(source, "seed" + tag);
      std::string text = readFile(dir + "/config.json");
      const std::size_t at = text.find("\"seed\": 13");
      ASSERT_NE(at, std::string::npos);
      text.replace(at, 10, "\"seed\": 14");
      writeText(dir + "/config.json", text);
      EXPECT_EQ(damage(dir), dir +
                                 ": the run folder is damaged: config.json is not the one its "
                                 "checkpoint vouches for (edited?)");
    }
    // One digit of a recorded walk edited (the same length).
    {
      const std::string dir = copyOf(source, "row" + tag);
      std::string text = readFile(dir + "/individuals.csv");
      const std::size_t row = text.find('\n') + 1;
      const std::size_t digit = text.find_first_of("123456789", text.find(',', text.find(',', row) + 1));
      text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
      writeText(dir + "/individuals.csv", text);
      const std::string before = readFile(dir + "/individuals.csv");
      EXPECT_THAT(damage(dir),
                  ::testing::StartsWith(dir + ": the run folder is damaged: individuals.csv: its first "));
      EXPECT_EQ(readFile(dir + "/individuals.csv"), before);  // nothing cut or rewritten
    }
  }
  // An unfinished run whose champion.json was deleted gets it back from its checkpoint, and ends
  // as the uninterrupted run.
  {
    const std::string dir = copyOf(unfinished, "no_champion");
    fs::remove(dir + "/champion.json");
    EvolutionRun::open(dir)->run(evaluator);
    expectSameRun(finished, dir);
  }
  // A checkpoint written before checksums existed still opens (nothing to vouch with).
  {
    const std::string dir = copyOf(unfinished, "old_checkpoint");
    nlohmann::json old = nlohmann::json::parse(readFile(dir + "/checkpoint.json"));
    old.erase("sha256");
    writeText(dir + "/checkpoint.json", old.dump());
    EvolutionRun::open(dir)->run(evaluator);
    expectSameRun(finished, dir);
  }
}

}  // namespace
}  // namespace leggen

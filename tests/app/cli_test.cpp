// leggen-cli as a user runs it: exit statuses, messages and outputs, in real processes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "leggen/robot/robot_model.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/evolution_run.h"
#include "leggen/run/folder_lock.h"
#include "leggen/sim/walk.h"
#include "shell_run.h"
#include "test_support.h"
#include "tiny_run.h"

namespace leggen {
namespace {

using ::testing::HasSubstr;
using testing::repoPath;

using CliRun = testing::ShellRun;

CliRun cli(const std::string& arguments) {
  return testing::runInShell(std::string(LEG_CLI_PATH) + " " + arguments);
}

TEST(CliTest, VersionAndHelp) {
  const CliRun version = cli("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_THAT(version.output, HasSubstr("leggen-cli 0."));
  const CliRun help = cli("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.output, HasSubstr("simulate"));
  EXPECT_THAT(help.output, HasSubstr("validate"));
  // Every command the list names has its own help; a repeatable option says so once.
  for (const char* command : {"simulate", "validate", "params", "genome", "evolve", "resume", "batch",
                              "report", "verify", "replay", "export", "bench", "soak", "worker"}) {
    EXPECT_THAT(help.output, HasSubstr(std::string("\n  ") + command + " ")) << command;
    const CliRun h = cli(std::string(command) + " --help");
    EXPECT_EQ(h.status, 0) << command;
    EXPECT_THAT(h.output, HasSubstr(std::string("Usage: leggen-cli ") + command));
    EXPECT_THAT(h.output, ::testing::Not(HasSubstr("(repeatable) (repeatable)"))) << command;
  }
}

// The command line, and so every walk worker, loads no Qt library: the dynamic loader lists
// what the program needs.
TEST(CliTest, TheCommandLineLoadsNoQt) {
  const CliRun libraries = testing::runInShell("ldd " + std::string(LEG_CLI_PATH));
  ASSERT_EQ(libraries.status, 0);
  EXPECT_THAT(libraries.output, HasSubstr("libode"));
  EXPECT_THAT(libraries.output, ::testing::Not(HasSubstr("libQt")));
}

// Without the Qt part a video is refused before anything is walked, saying why; with it,
// leggen-render draws it (tests/ui/viewport/video_cli_test.cpp).
TEST(CliTest, AVideoWithoutTheQtPartIsRefusedWithTheReason) {
  if (LEG_HAS_UI) GTEST_SKIP() << "this build has leggen-render";
  const std::string dir = testing::freshDir("cli_video_headless", testing::FreshDir::Absent);
  const CliRun r = cli("replay " + repoPath("docs/results/tetra_l3j_angles_seed1/ga/champion.json") +
                       " --video " + dir + "/walk.mp4");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("--video needs leggen-render (the Qt part of leggen-cli)"));
  EXPECT_THAT(r.output, HasSubstr("-DLEG_BUILD_UI=OFF"));
  EXPECT_FALSE(std::filesystem::exists(dir));
}

// Files that are not what they should be are bad input (exit 2) named as what they are.
TEST(CliTest, BrokenFilesAreNamedAsWhatTheyAre) {
  const std::string dir = testing::freshDir("cli_broken_files", testing::FreshDir::Empty);
  nlohmann::json champion =
      nlohmann::json::parse(std::ifstream(repoPath("docs/results/tetra_l3j_angles_seed1/ga/champion.json")));
  champion.erase("genes");
  std::ofstream(dir + "/no_genes.json") << champion.dump();
  champion.erase("robot");
  std::ofstream(dir + "/no_robot.json") << champion.dump();
  std::ofstream(dir + "/cut.json") << champion.dump().substr(0, 100);
  const struct {
    std::string command, message;
  } cases[] = {
      {"replay " + dir + "/no_genes.json", dir + "/no_genes.json: genes: missing"},
      {"replay " + dir + "/no_robot.json",
       dir + "/no_robot.json: not a complete champion file: no key 'robot'"},
      {"replay " + dir, dir + ": a folder, not a file"},
      {"validate " + dir, dir + ": a folder, not a file"},
      {"replay " + dir + "/none.json", dir + "/none.json: cannot open the file for reading"},
      {"replay " + dir + "/cut.json", dir + "/cut.json: not valid JSON"},
  };
  for (const auto& c : cases) {
    const CliRun r = cli(c.command);
    EXPECT_EQ(r.status, 2) << c.command << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(c.message)) << c.command;
    EXPECT_THAT(r.output, ::testing::Not(HasSubstr("json.exception"))) << c.command;
  }
}

TEST(CliTest, BadFlagsExitWithTwo) {
  EXPECT_EQ(cli("").status, 2);
  CliRun r = cli("dance");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("unknown command 'dance'"));
  r = cli("simulate --robot " + repoPath("robots/tetra_l3j.json") + " --random-genome --sed 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("unknown option --sed"));
  r = cli("simulate --robot " + repoPath("robots/tetra_l3j.json") + " --random-genome --walk-time -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("--walk-time: must be > 0 s"));
  r = cli("simulate --robot " + repoPath("robots/tetra_l3j.json") +
          " --random-genome --set walk.failure_fitness=-1e308");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("walk.failure_fitness: must be"));
  r = cli("worker --nice 20 < /dev/null");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("--nice: must be 0 to 19, got 20"));
  r = cli("simulate --robot " + repoPath("robots/tetra_l3j.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("give exactly one of --genome FILE or --random-genome"));
  r = cli("simulate --robot " + repoPath("robots/tetra_l3j.json") + " --random-genome --pattern walk");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("use --pattern trot"));
}

// The benchmark's JSON (docs/benchmark.md): every key the issue names, and its derived figures
// agree with the measured ones (no timing assertions: only how the figures relate).
// replay writes the walked gait: the genome file holds the champion's genes by name, the CSV a
// row per control period of the walk (60 s / 0.01 s) under its header; the figures still match.
TEST(CliTest, ReplayWritesTheChampionsGenomeAndTrajectory) {
  const std::string champion = repoPath("docs/results/tetra_l3j_angles_seed1/ga/champion.json");
  const std::string dir = ::testing::TempDir() + "/leggen_cli_replay_export";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const CliRun r = cli("replay " + champion + " --save-genome " + dir + "/gait.json --csv " + dir +
                       "/gait.csv --joint-trajectory " + dir + "/schedule.json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("The figures equal the recorded ones exactly."));
  EXPECT_THAT(r.output, HasSubstr("trajectory: " + dir + "/gait.csv (6000 rows)"));
  EXPECT_THAT(r.output, HasSubstr("joint trajectory: " + dir + "/schedule.json (6000 points)"));
  std::ifstream championIn(champion), genomeIn(dir + "/gait.json");
  const auto want = nlohmann::ordered_json::parse(championIn);
  const auto genome = nlohmann::ordered_json::parse(genomeIn);
  EXPECT_EQ(genome["schema"], "leggen.genome/1");
  EXPECT_EQ(genome["method"], want["method"]);
  EXPECT_EQ(genome["genes"], want["genes"]);
  const std::vector<std::vector<std::string>> csv = testing::readCsvCells(dir + "/gait.csv");
  EXPECT_EQ(csv.size(), 6001u);
  // The joint schedule holds the CSV's joint angles, point for row, under the exports' names.
  std::ifstream scheduleIn(dir + "/schedule.json");
  const auto schedule = nlohmann::json::parse(scheduleIn);
  ASSERT_EQ(schedule["points"].size(), 6000u);
  EXPECT_EQ(schedule["joint_names"][4], "FR_knee");
  const auto hipColumn = std::find(csv[0].begin(), csv[0].end(), "FR.knee_rad") - csv[0].begin();
  for (const std::size_t row : {1u, 2500u, 6000u}) {
    EXPECT_EQ(schedule["points"][row - 1]["positions"][4].get<double>(),
              std::stod(csv[row][static_cast<std::size_t>(hipColumn)]));
    EXPECT_EQ(schedule["points"][row - 1]["time_s"].get<double>(), std::stod(csv[row][0]));
  }
}

// export writes a robot for other tools (the files themselves are checked by check_urdf,
// libsdformat and MuJoCo in tests/export and tests/bench); bad flags say what is wrong.
TEST(CliTest, ExportWritesTheRobotInTheFormatAsked) {
  const std::string dir = testing::freshDir("cli_export", testing::FreshDir::Empty);
  const CliRun urdf = cli("export --robot tetra_l3j --format urdf --out " + dir + "/t.urdf");
  ASSERT_EQ(urdf.status, 0) << urdf.output;
  EXPECT_THAT(urdf.output, HasSubstr(dir + "/t.urdf: urdf of TetraL3J (13 links, 12 joints)"));
  EXPECT_THAT(testing::readFile(dir + "/t.urdf"), HasSubstr("<robot name=\"TetraL3J\">"));
  const CliRun mjcf =
      cli("export --robot " + repoPath("robots/hexa_l2j.json") + " --format mjcf --servo-kp 90");
  ASSERT_EQ(mjcf.status, 0) << mjcf.output;
  EXPECT_THAT(mjcf.output, HasSubstr("<mujoco model=\"HexaL2J\">"));
  EXPECT_THAT(mjcf.output, HasSubstr("gainprm=\"90\""));
  const std::pair<std::string, std::string> bad[] = {
      {"export --robot tetra_l3j --format stl", "unknown robot format 'stl' (use urdf, sdf or mjcf)"},
      {"export --format urdf", "--robot: required"},
      {"export --robot tetra_l3j", "--format: required"},
      {"export --robot tetra_l3j --format mjcf --time-step 0", "--time-step: must be > 0, got 0"},
      {"export --robot tetrapod --format urdf", "tetrapod"}};
  for (const auto& [command, message] : bad) {
    const CliRun r = cli(command);
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_THAT(r.output, HasSubstr(message)) << command;
  }
}

// `params` lists the catalog with the values a file and overrides give: here walk.time from
// --set and ga.population from a file, the rest at their defaults.
TEST(CliTest, ParamsListsEveryParameterWithItsValueAndDefault) {
  const std::string file = ::testing::TempDir() + "/params_cli.json";
  { std::ofstream(file) << R"({"ga": {"population": 12}})"; }
  const CliRun r = cli("params --params " + file + " --set walk.time=10 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto list = nlohmann::json::parse(r.output);
  std::map<std::string, nlohmann::json> byKey;
  for (const auto& p : list) byKey[p["key"]] = p;
  EXPECT_EQ(byKey.size(), list.size());
  EXPECT_EQ(byKey["walk.time"]["value"], 10.0);
  EXPECT_EQ(byKey["walk.time"]["default"], 60.0);
  EXPECT_EQ(byKey["walk.time"]["unit"], "s");
  EXPECT_EQ(byKey["ga.population"]["value"], 12);
  EXPECT_EQ(byKey["ga.population"]["default"], 50);
  EXPECT_EQ(byKey["gait.speed_rule"]["value"], "paper");
  EXPECT_EQ(byKey["gait.speed_rule"]["choices"], nlohmann::json::array({"paper", "servo_fraction"}));
  const CliRun table = cli("params --set ga.crossover=0.5");
  ASSERT_EQ(table.status, 0) << table.output;
  EXPECT_THAT(table.output, ::testing::ContainsRegex("ga\\.crossover +0\\.5 +0\\.6 +within \\[0, 1\\]"));
  const CliRun typo = cli("params --set walk.tme=10");
  EXPECT_EQ(typo.status, 2);
  EXPECT_THAT(typo.output, HasSubstr("walk.tme: unknown parameter; did you mean walk.time?"));
}

TEST(CliTest, BenchJsonHoldsConsistentFigures) {
  const CliRun r = cli("bench --robot " + repoPath("robots/tetra_l2j.json") +
                       " --method angles --method locus --walk-time 1 --walks 2 --repeats 1"
                       " --workers 2 --parallel-walks 4 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["configurations"].size(), 2u);
  for (const auto& c : j["configurations"]) {
    EXPECT_EQ(c["robot"], "TetraL2J");
    EXPECT_EQ(c["workers"], 2);
    const double cpu = c["cpu_seconds_per_walk"], bare = c["bare_ode_cpu_seconds_per_walk"];
    ASSERT_GT(cpu, 0.0);
    ASSERT_GT(bare, 0.0);
    EXPECT_DOUBLE_EQ(c["walks_per_second"].get<double>(), 1.0 / cpu);
    EXPECT_DOUBLE_EQ(c["realtime_factor"].get<double>(), 1.0 / cpu);  // 1 s walks
    EXPECT_DOUBLE_EQ(c["overhead_vs_bare_ode"].get<double>(), cpu / bare);
    const double one = c["walks_per_second_one_worker"], all = c["walks_per_second_all_workers"];
    EXPECT_DOUBLE_EQ(c["parallel_efficiency"].get<double>(), all / (2 * one));
    EXPECT_GT(c["ga_seconds_per_generation"].get<double>(), 0.0);
  }
  EXPECT_FALSE(j["configurations"][0].contains("ik_solves_per_second"));  // Angles uses no IK
  EXPECT_GT(j["configurations"][1]["ik_solves_per_second"].get<double>(), 0.0);
  const CliRun bad = cli("bench --repeats 0");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("--repeats: must be >= 1"));
}

TEST(CliTest, ValidateReportsEachKindOfFile) {
  CliRun r = cli("validate " + repoPath("robots/hexa_l3j.json"));
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("valid robot file (HexaL3J, 6 legs, 3 joints per leg"));
  r = cli("validate " + repoPath("resources/params/paper.json"));
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("valid parameter file"));
  r = cli("validate " + repoPath("tests/data/bad_robot.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(
      r.output,
      HasSubstr("tests/data/bad_robot.json: legs.thigh.size[1]: must be within [0.001, 10] m, got -0.12"));
  EXPECT_THAT(r.output, HasSubstr("tests/data/bad_robot.json: legs.femur_lenght: unknown field"));
  // The list on line 3 is cut short by the "}" that opens line 4.
  r = cli("validate " + repoPath("tests/data/not_json.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("not valid JSON: parse error at line 4, column 1"));
  r = cli("validate " + repoPath("tests/data/bad_params.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("tests/data/bad_params.json: ga.mutation: must be within [0, 1], got 2"));
}

// A genome saved by one run walks to the same figures when read back, and its file validates
// against the robot; the trajectory CSV has one row per sample and named columns.
TEST(CliTest, SavedGenomeReplaysExactlyAndTrajectoryIsWritten) {
  const std::string dir = ::testing::TempDir() + "/leggen_cli_test";
  std::filesystem::create_directories(dir);
  const std::string robot = repoPath("robots/tetra_l2j.json");
  CliRun first = cli("simulate --robot " + robot +
                     " --random-genome --seed 3 --walk-time 5 --json"
                     " --save-genome " +
                     dir + "/g.json --trajectory " + dir + "/t.csv");
  ASSERT_EQ(first.status, 0) << first.output;
  CliRun second = cli("simulate --robot " + robot + " --genome " + dir + "/g.json --walk-time 5 --json");
  ASSERT_EQ(second.status, 0) << second.output;
  const auto a = nlohmann::ordered_json::parse(first.output);
  const auto b = nlohmann::ordered_json::parse(second.output);
  for (const char* key : {"distance", "instability", "contacts", "fitness", "simulated_time", "fell"})
    EXPECT_EQ(a[key], b[key]) << key;
  EXPECT_EQ(a["simulated_time"].get<double>(), 5.0);
  EXPECT_EQ(cli("validate " + dir + "/g.json --robot " + robot).status, 0);
  EXPECT_EQ(cli("validate " + dir + "/g.json --robot " + repoPath("robots/hexa_l2j.json")).status, 2);

  std::ifstream csv(dir + "/t.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_THAT(header, HasSubstr("time_s,body_x_m,body_y_m,body_z_m"));
  EXPECT_THAT(header, HasSubstr("FL.hip_rad,FL.knee_rad,FR.hip_rad"));
  EXPECT_THAT(header, HasSubstr("BR.contact"));
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 500);  // 5 s at the 0.01 s control period
  std::filesystem::remove_all(dir);
}

// A robot far beyond a real one (a body of 1e300 kg) is refused at its field, exit 2; one within
// every range that ODE's solver fails on walks to a blown-up end with ODE's message, exit 1
// (a walk that blew up), instead of the process dying inside ODE.
TEST(CliTest, SimulateRefusesAbsurdRobotsAndSurvivesOdeFailures) {
  const std::string dir = testing::freshDir("cli_absurd_robot", testing::FreshDir::Empty);
  auto robot = nlohmann::ordered_json::parse(testing::readFile(repoPath("robots/tetra_l3j.json")));
  robot["body"]["mass"] = 1e300;
  std::ofstream(dir + "/heavy.json") << robot.dump(2);
  CliRun r = cli("simulate --robot " + dir + "/heavy.json --random-genome --seed 7");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("heavy.json: body.mass: must be within [0.001, 10000] kg, got 1e+300"));
  r = cli("simulate --robot " + repoPath("tests/data/mass_ratio_robot.json") +
          " --random-genome --seed 3 --walk-time 1 --json");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("physics blew up at t = 0 s: ODE error 1: assertion"));
  std::filesystem::remove_all(dir);
}

// --seed takes what an experiment set takes, [0, 2^63 − 1], and says so beyond either end.
TEST(CliTest, SeedsOutsideTheRunSeedRangeAreNamed) {
  const std::string robot = repoPath("robots/tetra_l2j.json");
  for (const char* seed : {"18446744073709551615", "-1"}) {
    const CliRun r = cli("evolve --robot " + robot + " --out /nonexistent/x --seed " + seed);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_THAT(
        r.output,
        HasSubstr(std::string("--seed: must be a whole number within [0, 9223372036854775807], got ") +
                  seed));
  }
}

// Every method and the patterns the paper used run from the command line (docs/method.md).
TEST(CliTest, SimulateRunsEveryMethodAndPattern) {
  const std::string robot = repoPath("robots/tetra_l3j.json");
  for (const char* gait : {"--method angles --pattern trot", "--method locus --pattern trot",
                           "--method ellipse --pattern trot", "--method ellipse --pattern walk"}) {
    const CliRun r = cli("simulate --robot " + robot + " " + gait + " --random-genome --walk-time 3 --json");
    ASSERT_EQ(r.status, 0) << gait << ": " << r.output;
    const auto j = nlohmann::ordered_json::parse(r.output);
    EXPECT_EQ(j["simulated_time"].get<double>(), 3.0) << gait;
  }
}

// The genome command prints every gene with its bounds: 3 pairs × 4 + 2 = 14 for a hexapod's
// ellipse, and each gene's bounds as the layout gives them.
TEST(CliTest, GenomeCommandPrintsTheLayout) {
  CliRun r =
      cli("genome --robot " + repoPath("robots/hexa_l2j.json") + " --method ellipse --pattern walk --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::ordered_json::parse(r.output);
  ASSERT_EQ(j.size(), 14u);
  EXPECT_EQ(j[0]["name"], "F.cx");
  EXPECT_EQ(j[13]["name"], "stance");
  EXPECT_EQ(j[12]["unit"], "s");
  for (const auto& gene : j) EXPECT_LE(gene["lo"].get<double>(), gene["hi"].get<double>());
  r = cli("genome --robot " + repoPath("robots/hexa_l3j.json") + " --method angles");
  EXPECT_EQ(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("HexaL3J, angles trot: 26 genes"));
  EXPECT_THAT(r.output, HasSubstr("s1.BR.knee"));
}

// `verify` walks a champion that has no check (a run whose parameters asked for none) at the
// steps asked for, records what runWalk gives at each with slip-aligned friction, does nothing the
// second time, and the same again with --force.
TEST(CliTest, VerifyRecordsTheChampionsReferenceWalks) {
  const std::string dir = testing::freshDir("cli_verify", testing::FreshDir::Absent);
  const CliRun evolve = cli("evolve --robot " + repoPath("robots/tetra_l2j.json") + " --out " + dir +
                            " --workers 1 --set ga.population=4 --set ga.generations=1 "
                            "--set walk.time=2 --set verify.time_step=0");
  ASSERT_EQ(evolve.status, 0) << evolve.output;
  const std::string file = dir + "/champion.json";
  ASSERT_FALSE(readChampionFile(file).reference.has_value());
  const CliRun verify = cli("verify " + dir + " --time-step 0.005 --steps 2 --threads 2");
  ASSERT_EQ(verify.status, 0) << verify.output;
  const ChampionFile c = readChampionFile(file);
  ASSERT_TRUE(c.reference.has_value());
  ASSERT_EQ(c.reference->walks.size(), 2u);
  const RobotModel m = buildRobotModel(c.setup.robot, file);
  double distances[2];
  for (int i = 0; i < 2; ++i) {
    Params p = c.setup.params;
    p.physics.timeStep = i == 0 ? 0.005 : 0.0025;
    p.physics.frictionDirections = FrictionDirections::Slip;
    const WalkResult alone = runWalk(m, p, c.setup.method, c.setup.pattern, c.genes);
    EXPECT_EQ(c.reference->walks[i].timeStep, p.physics.timeStep);
    EXPECT_EQ(c.reference->walks[i].result.distance, alone.distance);
    distances[i] = alone.distance;
  }
  EXPECT_EQ(c.reference->reference().result.distance, std::min(distances[0], distances[1]));
  const double gap = std::abs(std::min(distances[0], distances[1]) / c.figures.distance - 1);
  char expected[32];
  std::snprintf(expected, sizeof expected, "%.1f%%", 100 * gap);
  EXPECT_THAT(verify.output, HasSubstr(expected));
  const std::string checked = testing::readFile(file);
  EXPECT_EQ(cli("verify " + dir + " --time-step 0.005 --steps 2").status, 0);
  EXPECT_EQ(testing::readFile(file), checked);
  EXPECT_EQ(cli("verify " + dir + " --time-step 0.005 --steps 2 --force").status, 0);
  EXPECT_EQ(testing::readFile(file), checked);
  // Bad input: exit status 2 and what is wrong.
  CliRun bad = cli("verify " + dir + " --steps 9");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("--steps: must be within [1, 8], got 9"));
  const std::string empty = ::testing::TempDir() + "/leggen_cli_verify_empty";
  std::filesystem::create_directories(empty);
  bad = cli("verify " + empty);
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("holds no champion.json"));
  bad = cli("verify " + dir + " --time-step 0.003");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("must divide physics.control_period"));
  EXPECT_EQ(testing::readFile(file), checked);
}

// The walk workers of a killed program end with it, even in the middle of a long walk.
// A run folder that another process writes is refused by resume, evolve and verify (exit 2,
// the holder named), and none of them touches it.
TEST(CliTest, AFolderInUseIsRefusedByEveryWriter) {
  const std::string dir = testing::freshDir("cli_in_use", testing::FreshDir::Absent);
  {
    SerialEvaluator evaluator(testing::tinyRunConfig("robots/tetra_l2j.json", 4, 1, 3).setup);
    EvolutionRun::create(dir, testing::tinyRunConfig("robots/tetra_l2j.json", 4, 2, 3))->step(evaluator);
  }
  const std::string checkpoint = dir + "/checkpoint.json";
  const auto before = std::filesystem::last_write_time(checkpoint);
  const FolderLock held(dir);
  const std::string holder = "in use by process " + std::to_string(getpid());
  for (const std::string& command :
       {"resume " + dir, "evolve --robot " + repoPath("robots/tetra_l2j.json") + " --out " + dir,
        "verify " + dir + " --force --steps 1"}) {
    const CliRun r = cli(command);
    EXPECT_EQ(r.status, 2) << command << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(holder)) << command;
  }
  EXPECT_EQ(std::filesystem::last_write_time(checkpoint), before);
}

TEST(CliTest, WorkersEndWithTheProgramThatStartedThem) {
  const std::string dir = testing::freshDir("cli_orphans", testing::FreshDir::Absent);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string command = std::string("exec ") + LEG_CLI_PATH + " evolve --robot " +
                                repoPath("robots/hexa_l3j.json") + " --out " + dir +
                                " --workers 2 --set walk.time=3600 > /dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), nullptr);
    ::_exit(127);
  }
  // The workers: processes whose parent is the program.
  auto children = [](pid_t parent) {
    std::vector<pid_t> found;
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
      const std::string name = entry.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      std::ifstream stat(entry.path() / "stat");
      std::string line;
      std::getline(stat, line);
      const auto close = line.rfind(')');
      if (close == std::string::npos) continue;
      std::istringstream rest(line.substr(close + 2));
      char state;
      pid_t ppid = 0;
      rest >> state >> ppid;
      if (ppid == parent) found.push_back(static_cast<pid_t>(std::stol(name)));
    }
    return found;
  };
  std::vector<pid_t> workers;
  for (int i = 0; i < 200 && workers.size() < 2; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    workers = children(pid);
  }
  ASSERT_EQ(workers.size(), 2u);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  auto alive = [](pid_t p) { return std::filesystem::exists("/proc/" + std::to_string(p)); };
  for (int i = 0; i < 100 && std::any_of(workers.begin(), workers.end(), alive); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  for (pid_t w : workers) EXPECT_FALSE(alive(w)) << "worker " << w << " outlived the program";
}

// --robot takes the name of a robot that comes with the program, from any working folder: it is
// the robot of robots/<name>.json (the same walk to the last digit); a name that is none says
// which there are.
TEST(CliTest, ARobotByNameIsTheOneThatComesWithTheProgram) {
  const std::string walk = " --random-genome --seed 3 --walk-time 1 --json";
  const CliRun byName =
      testing::runInShell("cd / && " + std::string(LEG_CLI_PATH) + " simulate --robot tetra_l3j" + walk);
  const CliRun byPath = cli("simulate --robot " + repoPath("robots/tetra_l3j.json") + walk);
  ASSERT_EQ(byName.status, 0) << byName.output;
  ASSERT_EQ(byPath.status, 0) << byPath.output;
  const auto figures = [](const std::string& out) {
    const nlohmann::json j = nlohmann::json::parse(out.substr(out.find('{')));
    return std::vector<double>{j.at("distance"), j.at("instability"), j.at("contacts"), j.at("fitness")};
  };
  EXPECT_EQ(figures(byName.output), figures(byPath.output));
  const CliRun unknown = cli("simulate --robot tetra_x" + walk);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_THAT(unknown.output,
              HasSubstr("--robot tetra_x: no such file, and no robot of that name comes with the "
                        "program (hexa_l2j, hexa_l3j, tetra_l2j, tetra_l3j, tetra_l3j_codesign)"));
}

}  // namespace
}  // namespace leggen

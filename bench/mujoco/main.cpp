// leggen-mujoco-bench: our ODE walk against MuJoCo 2.2 walking the same robot with the same motor
// commands (docs/benchmark.md, "MuJoCo yardstick").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "leggen/common/error.h"
#include "leggen/common/rng.h"
#include "leggen/control/genome_file.h"
#include "leggen/sim/bench.h"
#include "leggen/sim/walk.h"
#include "mujoco_walk.h"

namespace leggen::mujoco_bench {
namespace {

struct Options {
  std::vector<std::string> robots;
  int genomes = 3;
  double walkTime = 60.0;
  int repeats = 3;
  double accuracyTime = 10.0;
  bool accuracy = true;
  bool json = false;
  MujocoSettings mujoco;
};

const char* const kUsage =
    "usage: leggen-mujoco-bench [--robot FILE ...] [--genomes N] [--walk-time S] [--repeats N]\n"
    "                           [--dt S] [--kv KV] [--euler] [--bounded-servo]\n"
    "                           [--impratio R] [--elliptic] [--accuracy-time S] [--no-accuracy]\n"
    "                           [--json]\n"
    "For each robot (default: the four in robots/) and N random Angles genomes (seeds 1..N,\n"
    "default 3), plus the hand-written tripod trot on the hexapods: CPU seconds of our ODE walk,\n"
    "of the bare ODE loop replaying its motor commands, and of MuJoCo replaying the same commands\n"
    "(fastest of --repeats, default 3), with the distance each walked. Then the accuracy check:\n"
    "the tripod trot (--accuracy-time s, default 10) in ODE at dt 0.01 and 0.001 and in MuJoCo\n"
    "closed-loop at dt 0.01 and 0.001, with the standing feet's sliding speed.\n"
    "MuJoCo: --dt (default 0.01); velocity actuator gain --kv (default 100 N m s/rad), clamped\n"
    "to the maximum torque; implicit integrator (--euler: MuJoCo's default Euler); solver,\n"
    "contacts and the rest MuJoCo's defaults. --bounded-servo: the step-wise bounded servo tried\n"
    "instead (see mujoco_walk.h). For diagnosis only: --impratio R, --elliptic (friction cone).\n"
    "Run it on free cores.\n";

Options parseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(a + ": needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (a == "--robot")
      o.robots.push_back(value());
    else if (a == "--genomes")
      o.genomes = std::stoi(value());
    else if (a == "--walk-time")
      o.walkTime = std::stod(value());
    else if (a == "--repeats")
      o.repeats = std::stoi(value());
    else if (a == "--dt")
      o.mujoco.timeStep = std::stod(value());
    else if (a == "--kv")
      o.mujoco.kv = std::stod(value());
    else if (a == "--bounded-servo")
      o.mujoco.motor = MotorModel::Bounded;
    else if (a == "--euler")
      o.mujoco.implicit = false;
    else if (a == "--impratio")
      o.mujoco.impratio = std::stod(value());
    else if (a == "--elliptic")
      o.mujoco.ellipticCone = true;
    else if (a == "--accuracy-time")
      o.accuracyTime = std::stod(value());
    else if (a == "--no-accuracy")
      o.accuracy = false;
    else if (a == "--json")
      o.json = true;
    else
      throw InputError("unknown argument " + a + "\n" + kUsage);
  }
  if (o.robots.empty())
    for (const char* name : {"hexa_l3j", "hexa_l2j", "tetra_l3j", "tetra_l2j"})
      o.robots.push_back(std::string("robots/") + name + ".json");
  if (o.genomes < 0 || o.repeats < 1 || !(o.walkTime > 0) || !(o.mujoco.timeStep > 0) || !(o.mujoco.kv > 0) ||
      !(o.accuracyTime > 0))
    throw InputError("a count, time or gain is out of range\n" + std::string(kUsage));
  return o;
}

// The hand-written tripod trot of tests/core/sim/physics_soundness_test.cpp (Angles, trot, a
// hexapod): tripod A = FL, MR, BL swings forward with a bent knee while tripod B pushes back;
// the mirrored half of the cycle swaps them.
std::vector<double> tripodTrot() {
  const bool tripodA[6] = {true, false, false, true, true, false};  // FL FR ML MR BL BR
  std::vector<double> genes;
  for (int state = 0; state < 2; ++state) {
    for (int leg = 0; leg < 6; ++leg) {
      if (tripodA[leg]) {
        genes.push_back(state == 0 ? 0.4 : 0.3);
        genes.push_back(state == 0 ? -1.2 : 0.0);
      } else {
        genes.push_back(-0.3);
        genes.push_back(0.0);
      }
    }
    genes.push_back(0.6);
  }
  return genes;
}

struct OdeFigures {
  WalkResult walk;
  double slipSpeed = 0.0;  // m/s, the SlipMeter on the walk's samples
};

// Our walk with the foot samples (untimed).
OdeFigures odeWalk(const RobotModel& model, const Params& params, const std::vector<double>& genome,
                   std::vector<double>* commands) {
  SlipMeter slip(model.legCount());
  WalkOptions options;
  options.recordCommands = commands;
  const double period = params.physics.controlPeriod;
  options.onSample = [&](const WalkSample& s) {
    for (int l = 0; l < model.legCount(); ++l)
      slip.add(l, s.touching[static_cast<std::size_t>(l)] != 0, s.p_WEndpoint[static_cast<std::size_t>(l)],
               period);
  };
  OdeFigures f;
  f.walk = runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome, options);
  f.slipSpeed = slip.meanSlipSpeed();
  return f;
}

nlohmann::ordered_json benchCase(const std::string& robotFile, const RobotModel& model, const Params& params,
                                 const std::string& gait, const std::vector<double>& genome, const Options& o,
                                 MujocoRobot& mujoco) {
  std::vector<double> commands;
  const OdeFigures ode = odeWalk(model, params, genome, &commands);
  const long steps = std::lround(ode.walk.simulatedTime / params.physics.timeStep);
  const long mujocoSteps = std::lround(ode.walk.simulatedTime / o.mujoco.timeStep);
  double odeCpu = 1e300, bareCpu = 1e300, mujocoCpu = 1e300;
  MujocoWalkResult replay;
  for (int r = 0; r < o.repeats; ++r) {
    // Alternately, keeping the fastest of each (as leggen-cli bench does).
    const double start = processCpuSeconds();
    runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome);
    odeCpu = std::min(odeCpu, processCpuSeconds() - start);
    bareCpu = std::min(bareCpu, timeBareOdeWalk(model, params, commands, steps));
    replay = mujocoReplayWalk(mujoco, commands, mujocoSteps, params.physics.controlPeriod, false);
    mujocoCpu = std::min(mujocoCpu, replay.cpuSeconds);
  }
  const MujocoWalkResult sampled =
      mujocoReplayWalk(mujoco, commands, mujocoSteps, params.physics.controlPeriod, true);
  std::unique_ptr<GaitController> controller =
      makeGaitController(GaitMethod::Angles, GaitPattern::Trot, model, params, genome);
  const MujocoWalkResult closed =
      mujocoControlledWalk(mujoco, *controller, ode.walk.simulatedTime, params.physics.controlPeriod);
  nlohmann::ordered_json j;
  j["robot"] = model.name();
  j["robot_file"] = robotFile;
  j["gait"] = gait;
  j["ode_outcome"] = toString(ode.walk.outcome);
  j["simulated_seconds"] = ode.walk.simulatedTime;
  j["ode_cpu_seconds"] = odeCpu;
  j["bare_ode_cpu_seconds"] = bareCpu;
  j["mujoco_cpu_seconds"] = mujocoCpu;
  j["mujoco_over_bare_ode"] = mujocoCpu / bareCpu;
  j["ode_distance"] = ode.walk.distance;
  j["mujoco_replay_distance"] = sampled.distance;
  j["mujoco_closed_loop_distance"] = closed.distance;
  j["mujoco_blew_up"] = sampled.blewUp || closed.blewUp;
  j["ode_stance_slip_m_per_s"] = ode.slipSpeed;
  j["mujoco_replay_stance_slip_m_per_s"] = sampled.meanSlipSpeed;
  j["mujoco_closed_loop_stance_slip_m_per_s"] = closed.meanSlipSpeed;
  j["ode_mean_contacts"] = ode.walk.contacts;
  j["mujoco_replay_mean_contacts"] = sampled.meanContacts;
  j["mujoco_mean_solver_iterations"] = sampled.meanSolverIterations;
  j["mujoco_servo_excess_share"] = sampled.servoExcessShare;
  j["mujoco_max_servo_excess_nm"] = sampled.maxServoExcess;
  return j;
}

nlohmann::ordered_json accuracyCase(const RobotModel& model, const Params& base, const Options& o) {
  Params params = base;
  params.walk.time = o.accuracyTime;
  const std::vector<double> trot = tripodTrot();
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (double dt : {0.01, 0.001}) {
    Params p = params;
    p.physics.timeStep = dt;
    const OdeFigures f = odeWalk(model, p, trot, nullptr);
    rows.push_back({{"engine", "ode"},
                    {"mode", "walk"},
                    {"dt", dt},
                    {"outcome", toString(f.walk.outcome)},
                    {"distance", f.walk.distance},
                    {"mean_contacts", f.walk.contacts},
                    {"stance_slip_m_per_s", f.slipSpeed}});
  }
  for (double dt : {0.01, 0.001}) {
    MujocoSettings s = o.mujoco;
    s.timeStep = dt;
    MujocoRobot robot(model, params, s);
    std::unique_ptr<GaitController> c =
        makeGaitController(GaitMethod::Angles, GaitPattern::Trot, model, params, trot);
    const MujocoWalkResult r =
        mujocoControlledWalk(robot, *c, params.walk.time, params.physics.controlPeriod);
    rows.push_back({{"engine", "mujoco"},
                    {"mode", "closed_loop"},
                    {"dt", dt},
                    {"outcome", r.blewUp ? "blew_up" : "completed"},
                    {"distance", r.distance},
                    {"mean_contacts", r.meanContacts},
                    {"stance_slip_m_per_s", r.meanSlipSpeed},
                    {"servo_excess_share", r.servoExcessShare},
                    {"max_servo_excess_nm", r.maxServoExcess}});
  }
  {
    std::vector<double> commands;
    odeWalk(model, params, trot, &commands);
    MujocoRobot robot(model, params, o.mujoco);
    const MujocoWalkResult r =
        mujocoReplayWalk(robot, commands, std::lround(params.walk.time / o.mujoco.timeStep),
                         params.physics.controlPeriod, true);
    rows.push_back({{"engine", "mujoco"},
                    {"mode", "replay_ode_dt_0.01"},
                    {"dt", o.mujoco.timeStep},
                    {"outcome", r.blewUp ? "blew_up" : "completed"},
                    {"distance", r.distance},
                    {"mean_contacts", r.meanContacts},
                    {"stance_slip_m_per_s", r.meanSlipSpeed},
                    {"servo_excess_share", r.servoExcessShare},
                    {"max_servo_excess_nm", r.maxServoExcess}});
  }
  return {{"robot", model.name()}, {"gait", "tripod_trot"}, {"walk_time", params.walk.time}, {"rows", rows}};
}

int run(const Options& o) {
  Params params = defaultParams();
  params.walk.time = o.walkTime;
  checkParams(params, "parameters");
  nlohmann::ordered_json out;
  out["mujoco_version"] = mj_version();
  out["mujoco"] = {{"dt", o.mujoco.timeStep},
                   {"kv", o.mujoco.kv},
                   {"integrator", o.mujoco.implicit ? "implicit" : "Euler"},
                   {"motor", o.mujoco.motor == MotorModel::Bounded ? "bounded" : "clamped"},
                   {"impratio", o.mujoco.impratio},
                   {"cone", o.mujoco.ellipticCone ? "elliptic" : "pyramidal"},
                   {"solver", "Newton (MuJoCo default)"}};
  out["walk_time"] = o.walkTime;
  out["repeats"] = o.repeats;
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  if (!o.json)
    std::printf(
        "MuJoCo %d, dt %g, kv %g, %s integrator, %s servo; %g s walks, fastest of %d\n\n"
        "%-9s %-12s %9s %9s %9s %7s | %8s %8s %8s | %7s %7s\n",
        mj_version(), o.mujoco.timeStep, o.mujoco.kv, o.mujoco.implicit ? "implicit" : "Euler",
        o.mujoco.motor == MotorModel::Bounded ? "bounded" : "clamped", o.walkTime, o.repeats, "robot", "gait",
        "ODE s", "bare s", "MuJoCo s", "Mj/bare", "D ODE", "D Mj rep", "D Mj cl", "slip O", "slip Mj");
  for (const std::string& file : o.robots) {
    const RobotModel model = loadRobot(file);
    MujocoRobot mujoco(model, params, o.mujoco);
    const GenomeLayout layout = genomeLayout(GaitMethod::Angles, GaitPattern::Trot, model, params);
    std::vector<std::pair<std::string, std::vector<double>>> gaits;
    for (int g = 1; g <= o.genomes; ++g) {
      Rng rng(static_cast<std::uint64_t>(g));
      gaits.emplace_back("angles seed " + std::to_string(g), randomGenome(layout, rng));
    }
    if (model.legCount() == 6) gaits.emplace_back("tripod trot", tripodTrot());
    for (const auto& [gait, genome] : gaits) {
      nlohmann::ordered_json c = benchCase(file, model, params, gait, genome, o, mujoco);
      if (!o.json) {
        std::printf(
            "%-9s %-12s %9.3f %9.3f %9.3f %7.2f | %8.3f %8.3f %8.3f | %7.4f %7.4f%s\n", model.name().c_str(),
            gait.c_str(), c["ode_cpu_seconds"].get<double>(), c["bare_ode_cpu_seconds"].get<double>(),
            c["mujoco_cpu_seconds"].get<double>(), c["mujoco_over_bare_ode"].get<double>(),
            c["ode_distance"].get<double>(), c["mujoco_replay_distance"].get<double>(),
            c["mujoco_closed_loop_distance"].get<double>(), c["ode_stance_slip_m_per_s"].get<double>(),
            c["mujoco_replay_stance_slip_m_per_s"].get<double>(),
            c["ode_outcome"] == "completed" ? ""
                                            : (" (ODE " + c["ode_outcome"].get<std::string>() + ")").c_str());
        std::fflush(stdout);
      }
      cases.push_back(std::move(c));
    }
  }
  out["cases"] = cases;
  if (o.accuracy) {
    nlohmann::ordered_json acc = nlohmann::ordered_json::array();
    for (const std::string& file : o.robots) {
      const RobotModel model = loadRobot(file);
      if (model.legCount() != 6) continue;
      nlohmann::ordered_json a = accuracyCase(model, params, o);
      if (!o.json) {
        std::printf("\nAccuracy: %s, tripod trot, %g s\n%-7s %-20s %7s %9s %9s %10s\n", model.name().c_str(),
                    o.accuracyTime, "engine", "mode", "dt", "D (m)", "contacts", "slip (m/s)");
        for (const auto& r : a["rows"])
          std::printf("%-7s %-20s %7g %9.3f %9.2f %10.4f%s\n", r["engine"].get<std::string>().c_str(),
                      r["mode"].get<std::string>().c_str(), r["dt"].get<double>(),
                      r["distance"].get<double>(), r["mean_contacts"].get<double>(),
                      r["stance_slip_m_per_s"].get<double>(),
                      r["outcome"] == "completed" ? "" : (" " + r["outcome"].get<std::string>()).c_str());
      }
      acc.push_back(std::move(a));
    }
    out["accuracy"] = acc;
  }
  if (o.json) std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace
}  // namespace leggen::mujoco_bench

int main(int argc, char** argv) {
  try {
    return leggen::mujoco_bench::run(leggen::mujoco_bench::parseOptions(argc, argv));
  } catch (const leggen::InputError& e) {
    std::cerr << "leggen-mujoco-bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "leggen-mujoco-bench: " << e.what() << "\n";
    return 1;
  }
}

// leggen-export-check: does MuJoCo, loading our MJCF export, simulate the robot our walk does?
// (export_cross_check.h; docs/export.md, "Cross-check in MuJoCo").
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "export_cross_check.h"
#include "leggen/common/error.h"
#include "leggen/replay/replay_source.h"

namespace {

const char* const kUsage =
    "usage: leggen-export-check CHAMPION.json [--walk-time S] [--time-step S] [--servo-kp KP]\n"
    "                           [--servo-kv KV] [--json]\n"
    "Exports the champion's robot as MJCF, loads it in MuJoCo 2.2 and compares: total mass, joint\n"
    "ranges and standing height; our walk's poses set in MuJoCo (feet positions); the walk's joint\n"
    "trajectory replayed open-loop through the export's position servos with the body held in the\n"
    "air and free on the ground (foot-path differences, distance walked). Differences in metres.\n";

double positive(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value > 0.0))
    throw leggen::InputError(flag + ": must be a number > 0, got " + text);
  return value;
}

nlohmann::ordered_json pathJson(const leggen::mujoco_bench::PathDifference& d) {
  return {{"rms_m", d.rms}, {"max_m", d.max}, {"samples", d.samples}};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace leggen;
  try {
    std::string champion;
    RobotExportOptions options;
    double walkTime = 0.0;
    bool json = false;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw InputError(a + ": needs a value");
        return argv[++i];
      };
      if (a == "--help" || a == "-h") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--walk-time") {
        walkTime = positive(a, value());
      } else if (a == "--time-step") {
        options.timeStep = positive(a, value());
      } else if (a == "--servo-kp") {
        options.servoKp = positive(a, value());
      } else if (a == "--servo-kv") {
        options.servoKv = positive(a, value());
      } else if (a == "--json") {
        json = true;
      } else if (a.rfind("--", 0) == 0 || !champion.empty()) {
        throw InputError("unknown argument '" + a + "'");
      } else {
        champion = a;
      }
    }
    if (champion.empty()) throw InputError("give a champion.json (see --help)");
    ReplayRequest request = championReplay(champion);
    if (walkTime > 0.0) request.setup.params.walk.time = walkTime;
    options.gravity = request.setup.params.physics.gravity;
    const RobotModel model = buildRobotModel(request.setup.robot, request.setup.robotSource);
    const mujoco_bench::ExportCrossCheck c = mujoco_bench::crossCheckExport(
        model, request.setup.params, request.setup.method, request.setup.pattern, request.genes, options);
    if (json) {
      nlohmann::ordered_json out{{"champion", champion},
                                 {"robot", model.name()},
                                 {"mass_kg", {{"ours", c.massOurs}, {"mujoco", c.massMujoco}}},
                                 {"max_range_difference_rad", c.maxRangeDifference},
                                 {"standing_height_m",
                                  {{"ours", c.standingHeightOurs},
                                   {"mujoco", c.standingHeightMujoco},
                                   {"mujoco_settled", c.settledHeightMujoco}}},
                                 {"kinematics", pathJson(c.kinematics)},
                                 {"kinematics_in_air", pathJson(c.kinematicsInAir)},
                                 {"open_loop_in_air", pathJson(c.inAir)},
                                 {"open_loop_on_ground", pathJson(c.onGround)},
                                 {"open_loop_on_ground_first_second", pathJson(c.onGroundFirstSecond)},
                                 {"distance_m", {{"ours", c.distanceOurs}, {"mujoco", c.distanceMujoco}}},
                                 {"walk_time_s", c.walkTime}};
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    std::printf("%s (%s), MJCF at dt %g s, servo kp %g N·m/rad, kv %g N·m·s/rad\n", champion.c_str(),
                model.name().c_str(), options.timeStep, options.servoKp, options.servoKv);
    std::printf("  total mass          ours %.6f kg, MuJoCo %.6f kg\n", c.massOurs, c.massMujoco);
    std::printf("  joint ranges        largest difference %.3g rad\n", c.maxRangeDifference);
    std::printf("  standing height     ours %.6f m, MuJoCo %.6f m (settled after %.0f s: %.6f m)\n",
                c.standingHeightOurs, c.standingHeightMujoco, c.settleSeconds, c.settledHeightMujoco);
    auto line = [](const char* what, const mujoco_bench::PathDifference& d) {
      std::printf("  %-19s feet differ by %.3g m RMS, %.3g m at most (%ld positions)\n", what, d.rms, d.max,
                  d.samples);
    };
    line("our poses", c.kinematics);
    line("our poses, in air", c.kinematicsInAir);
    line("open loop, in air", c.inAir);
    line("open loop, ground", c.onGround);
    line("  its first second", c.onGroundFirstSecond);
    std::printf("  distance            ours %.3f m, MuJoCo %.3f m in %.2f s\n", c.distanceOurs,
                c.distanceMujoco, c.walkTime);
    return 0;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

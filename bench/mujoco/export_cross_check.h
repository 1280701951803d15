// Is the exported MJCF (leggen/export/robot_export.h) the robot our ODE walk simulates? MuJoCo
// loads the export, and it is set against our model and our walk of a gait:
//  - the model: total mass, joint ranges, standing height (geometric, and settled in MuJoCo);
//  - kinematics: every recorded pose of our walk (body and joint angles) set in MuJoCo puts the
//    feet where our walk had them (axes, signs and offsets);
//  - the recorded joint trajectory replayed open-loop through the export's position servos,
//    with the body held in the air (feet against the body: the servos' tracking) and free on
//    the ground (a different engine and motor: the walk is chaotic, so this is reported, not
//    expected to agree).
// Everything is compared in the export frame (x forward, y left, z up).
#pragma once

#include <span>
#include <string>

#include "leggen/control/gait.h"
#include "leggen/export/robot_export.h"
#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"

namespace leggen::mujoco_bench {

struct PathDifference {
  double rms = 0.0;  ///< over every foot and sample, m
  double max = 0.0;  ///< m
  long samples = 0;  ///< foot positions compared
};

struct ExportCrossCheck {
  double massOurs = 0.0, massMujoco = 0.0;  ///< kg
  double maxRangeDifference = 0.0;          ///< over every joint's lower and upper limit, rad
  double standingHeightOurs = 0.0;          ///< body centre above the ground, legs straight, m
  double standingHeightMujoco = 0.0;        ///< the same measured in MuJoCo's model, m
  double settledHeightMujoco = 0.0;         ///< after settleSeconds standing, servos holding 0, m
  double settleSeconds = 2.0;
  /// Our walk's poses set in MuJoCo: feet (lower face centres) against our walk's. ODE's joints
  /// give a little under load (their constraints are soft), so on the ground they differ by
  /// that; in the air (no load but the legs' own) by next to nothing.
  PathDifference kinematics;
  PathDifference kinematicsInAir;
  PathDifference inAir;         ///< open loop, body held: feet relative to the body
  double inAirExcursion = 0.0;  ///< RMS of our feet's distance from where they started, in the air, m
  PathDifference onGround;      ///< open loop, free: feet in the world
  PathDifference onGroundFirstSecond;
  double distanceOurs = 0.0, distanceMujoco = 0.0;  ///< body x at the end minus at the start, m
  double walkTime = 0.0;                            ///< s
};

/// Runs every comparison for the gait (`method`, `pattern`, `genes`) on `model`, walked for
/// `params.walk.time` (the fall rule off in the air; our walk may stop early on the ground: the
/// replay then stops there too). @throws std::runtime_error if MuJoCo rejects the export.
ExportCrossCheck crossCheckExport(const RobotModel& model, const Params& params, GaitMethod method,
                                  GaitPattern pattern, std::span<const double> genes,
                                  const RobotExportOptions& options);

}  // namespace leggen::mujoco_bench

// One walk ("evaluation", docs/method.md): the robot placed at its start pose in a fresh ODE world,
// driven by a gait controller for the walk time, scored by the paper's fitness.
//
// A walk is deterministic: the same model, parameters and controller give bit-identical results
// in any thread or process (each walk owns its world; dWorldStep draws no random numbers; for
// QuickStep ODE's random seed is reset at the start, which is exact only when one walk at a time
// runs per process).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "leggen/control/gait.h"
#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"
#include "leggen/sim/robot_pose.h"
#include "leggen/sim/world_spec.h"

namespace leggen {

enum class WalkOutcome {
  Completed,  ///< walked the whole walk time
  Fell,       ///< the fall rule stopped it: every endpoint off the ground for > fall time
  BlewUp,     ///< non-finite or absurd physics state; scored with the failure fitness
  Crashed,    ///< the process running the walk died; scored with the failure fitness
};
std::string toString(WalkOutcome outcome);
/// The outcome toString names `name`; none for another text.
std::optional<WalkOutcome> walkOutcomeNamed(std::string_view name);

namespace sim {
/// ODE warnings (dMessage: e.g. "LCP internal error") seen in this process so far; the walk goes
/// on after one, so they are counted (and the first few printed) rather than lost.
long odeWarningCount();
}  // namespace sim

struct WalkResult {
  WalkOutcome outcome = WalkOutcome::Completed;
  std::string reason;          ///< why it stopped early (empty when completed)
  double distance = 0.0;       ///< D, m
  double instability = 0.0;    ///< G, rad/s
  double contacts = 0.0;       ///< B, endpoints on the ground on average
  double fitness = 0.0;        ///< F (the failure fitness when it blew up)
  double simulatedTime = 0.0;  ///< s
  long samples = 0;            ///< N, sensor samples (one per control period)
};

/// What a walk shows after each control period (replay, trajectories, tests). Spans point into
/// the walk's own buffers and are valid only during the callback.
struct WalkSample {
  double time;                     ///< s
  std::array<double, 3> p_WBody;   ///< body centre, m
  std::array<double, 4> q_WBody;   ///< body orientation quaternion (w, x, y, z)
  std::array<double, 3> gyro;      ///< gyroscope reading, rad/s
  std::span<const double> joints;  ///< every joint angle, rad, leg-major (hip, knee[, ankle])
  std::span<const int> touching;   ///< per leg: 1 if its endpoint touches the ground
  std::span<const std::array<double, 3>> p_WEndpoint;  ///< per leg: endpoint centre, m
  std::span<const PartPose> parts;                     ///< every part's pose, in robotParts() order
};

struct WalkOptions {
  /// Start upside down (rotated 180° about x), resting on the body's back (for tests).
  bool upsideDown = false;
  /// Hold the body fixed in the air, kHoldHeight above its standing height, so the legs swing
  /// freely and no endpoint can touch the ground (for checking controllers' endpoint paths).
  /// The fall rule is off in this mode.
  bool holdBodyInAir = false;
  static constexpr double kHoldHeight = 0.5;  ///< m
  /// Called after every control period, if set.
  std::function<void(const WalkSample&)> onSample;
  /// If set, every joint velocity command the walk gives (each control period: hip, knee[,
  /// ankle] of every leg, rad/s) is appended here, so a bare ODE loop can replay the walk
  /// (timeBareOdeWalk in leggen/sim/bench.h).
  std::vector<double>* recordCommands = nullptr;
  /// Multiplies the robot's friction coefficient (the noise envelope's draw; 1 otherwise), and
  /// the friction patches' of the world.
  double frictionScale = 1.0;
  /// The world to walk in (docs/world-file.md), checked (checkWorld); null or a flat world: the
  /// plane y = 0, exactly as walks have always been. Must outlive the call.
  const WorldSpec* world = nullptr;
  /// What a drawn world does to the walk as it goes (leggen/sim/perturbation.h): noise on the
  /// joint readings the controller gets, commands reaching the motors late, pushes on the body.
  /// Null: none. Must outlive the call.
  const PerturbationDraw* disturbance = nullptr;
};

/// Walks `controller` on `model`. Never throws for physics trouble: a blow-up ends the walk with
/// WalkOutcome::BlewUp. Preconditions: params checked (checkParams).
WalkResult runWalk(const RobotModel& model, const Params& params, GaitController& controller,
                   const WalkOptions& options = {});

/// runWalk under the noise envelope's variations for `genome` when params.noise asks for them
/// (leggen/sim/noise_envelope.h).
WalkResult runWalk(const RobotModel& model, const Params& params, GaitController& controller,
                   std::span<const double> genome, const WalkOptions& options);

/// makeGaitController + runWalk, under the noise envelope's variations for this genome when
/// params.noise asks for them. @throws InputError on a bad genome or method.
WalkResult runWalk(const RobotModel& model, const Params& params, GaitMethod method, GaitPattern pattern,
                   std::span<const double> genome, const WalkOptions& options = {});

}  // namespace leggen

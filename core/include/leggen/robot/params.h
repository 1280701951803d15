// Run parameters (docs/params-file.md): the paper's GA settings and every physics,
// controller and sensor setting the walk needs. Defaults live here, once; the built-in default
// file resources/params/paper.json holds the same values.
#pragma once

#include <string>

#include "leggen/ga/optimizer_settings.h"

namespace leggen {

/// How a state's speed constant k sets the joints' speeds in the Angles and Locus gaits
/// (docs/method.md).
enum class SpeedRule {
  /// The paper's eq. 1 read literally: V_ij = k (α_ij − α_i,j−1), k a rate in 1/s, so a state
  /// that covers its way at full speed takes about 1/k seconds.
  Paper,
  /// k is the fraction of the motors' maximum speed used by the joint with the longest way to
  /// go; the others are scaled so all arrive together (this project's first reading).
  ServoFraction,
};

/// The bounds of the Ellipse genome (docs/method.md).
enum class EllipseLayout {
  /// The paper's: each ellipse centre anywhere in the leg's reach, width and height up to the
  /// reach's size, broad cycle time and ground time.
  Paper,
  /// A region pre-shaped so that nearly every path is reachable and stance always pushes the
  /// body forward (this project's first layout): a random genome already walks.
  Assisted,
};

/// Settings shared by the gait controllers.
struct GaitParams {
  int states = 4;            ///< states per cycle, even; half are learned, half mirrored
  double velocityMin = 0.0;  ///< lower bound of a state's speed constant k
  double velocityMax = 1.0;  ///< upper bound of k (1/s under SpeedRule::Paper)
  SpeedRule speedRule = SpeedRule::Paper;
  EllipseLayout ellipseLayout = EllipseLayout::Paper;
  double stateTimeLimit = 2.0;       ///< s; a state advances anyway after this long
  double arrivalToleranceDeg = 2.0;  ///< a joint within this of its target has arrived, degrees
};

struct WalkParams {
  double time = 60.0;              ///< s of simulated time
  double fallTime = 1.0;           ///< s with every endpoint off the ground that ends the walk
  double failureFitness = -1.0;    ///< F given to a walk whose physics blew up
  double maxLinearSpeed = 50.0;    ///< m/s; a body faster than this has blown up
  double maxAngularSpeed = 500.0;  ///< rad/s; likewise
};

enum class Stepper { Step, QuickStep };

/// The two friction directions of a contact. ODE's friction pyramid (dContactApprox1) bounds
/// each direction on its own, so with fixed directions a diagonal slip meets up to √2 μN.
enum class FrictionDirections {
  /// The first direction along the contact's slip velocity (dContactFDir1): μN in every
  /// direction.
  Slip,
  /// ODE's default directions, fixed to the contact normal (the first releases' setting).
  Fixed,
};

/// What drives each joint (docs/physics.md, "A joint driven out of its stop").
enum class JointMotor {
  /// The hinge's own motor. When a joint rests beyond a stop and is commanded away from it, ODE
  /// (0.16) does not solve this motor: it applies the full maximum torque for that step whatever
  /// speed was asked, and a light part can leave its stop at tens of rad/s.
  Hinge,
  /// A separate angular motor (ODE's AMotor) about the hinge's axis, with the same maximum
  /// torque; the hinge keeps only its stops, so the motor is solved in every step.
  AMotor,
};

struct PhysicsParams {
  Stepper stepper = Stepper::Step;  ///< dWorldStep (exact, no random draws) or dWorldQuickStep
  int quickStepIterations = 20;     ///< only for QuickStep
  double timeStep = 0.01;           ///< s
  double controlPeriod = 0.01;      ///< s; a whole multiple of timeStep
  double gravity = 9.81;            ///< m/s², pulls along −y
  double contactStiffness = 2.0e6;  ///< N/m, spring of a contact (converted to ERP/CFM for dt)
  double contactDamping = 8.0e4;    ///< N·s/m
  double jointStiffness = 2.0e6;    ///< world ERP/CFM as a spring–damper, likewise
  double jointDamping = 8.0e4;
  int maxContacts = 4;  ///< contact points per part–ground pair, 1..8
  FrictionDirections frictionDirections = FrictionDirections::Slip;
  JointMotor jointMotor = JointMotor::Hinge;
};

/// How a finished run checks its champion (docs/physics.md): it walks the champion again at
/// `steps` time steps, `timeStep`, timeStep / 2, timeStep / 4, ..., and records the walk of the
/// median distance. Walking is chaotic, so one fine step alone is no reference.
struct VerifyParams {
  double timeStep = 0.002;  ///< s, the coarsest reference step; 0 turns the check off
  int steps = 3;            ///< how many reference steps, each half the one before
};

enum class GyroFrame { Body, World };

struct SensorParams {
  /// The gyroscope reads the body's angular velocity (rad/s) in the body's frame (a strapped-down
  /// gyroscope) or in the world frame.
  GyroFrame gyroscope = GyroFrame::Body;
};

/// The noise envelope (leggen/sim/noise_envelope.h): per walk, drawn from its genome, variations of
/// the physics around the nominal settings. All 0: off (the default).
struct NoiseParams {
  double friction = 0.0;         ///< the friction coefficient × U[1 − f, 1 + f]
  double contactSoftness = 0.0;  ///< contact stiffness and damping each × U[1 − s, 1 + s]
  int timeStepSubdivisions = 0;  ///< the step is control_period / (n0 + U{0 … k})
  int seed = 0;                  ///< mixed into every walk's draw
};

/// How a genome is scored on a world with a perturbation set (leggen/sim/perturbation.h): its
/// fitness over `worlds` worlds drawn from the genome's own seed stream. Without a perturbation
/// set in the world, or with worlds = 0, a genome walks once on the nominal world.
enum class RobustScore {
  Mean,      ///< the mean of F over the drawn worlds
  Quantile,  ///< F's `quantile` over the drawn worlds (0.25: the lower quartile)
};

struct RobustnessParams {
  int worlds = 4;
  RobustScore score = RobustScore::Mean;
  double quantile = 0.25;
};

/// The speed–stability front of walks (leggen/run/tradeoff.h) and NSGA-II's scores.
struct TradeoffParams {
  double contactTolerance = 1.0;      ///< largest |B − L/2| of a walk on the front
  double referenceInstability = 2.0;  ///< rad/s: G of the hypervolume's reference point (D = 0)
};

struct Params {
  /// The optimizer and its settings: the paper's GA by default, or CMA-ES.
  OptimizerSettings optimizer;
  GaitParams gait;
  WalkParams walk;
  PhysicsParams physics;
  SensorParams sensors;
  VerifyParams verify;
  NoiseParams noise;
  RobustnessParams robustness;
  TradeoffParams tradeoff;
};

}  // namespace leggen

namespace leggen {

/// The built-in defaults (the same as resources/params/paper.json).
inline Params defaultParams() { return Params{}; }

/// The defaults of the first parameter schema (leggen.params/1), for files written before the
/// paper's speed rule, the paper's Ellipse bounds, slip-aligned friction and the reference check
/// became the defaults: such a file, and every run folder that holds one, walks as it did.
Params firstSchemaDefaults();

/// Reads a parameter file. Every field is optional: a missing one keeps its default from
/// defaultParams(), so a file may hold only what it changes. Unknown keys, wrong types and
/// out-of-range values are errors. @throws InputError naming the file, the field and the problem.
Params loadParams(const std::string& path);
/// The same from JSON text; `source` names it in messages.
Params parseParams(const std::string& text, const std::string& source);
/// Applies one "section.key=value" override (e.g. "ga.population=10", "walk.time=5") as if the
/// file had said so. @throws InputError naming the override when the key or value is bad.
void applyOverride(Params& params, const std::string& assignment);
/// Checks rules across fields (control period a multiple of the time step, ...).
/// @throws InputError with every problem, each prefixed with `source`.
void checkParams(const Params& params, const std::string& source);

std::string paramsToJsonText(const Params& params);
void saveParams(const Params& params, const std::string& path);

}  // namespace leggen

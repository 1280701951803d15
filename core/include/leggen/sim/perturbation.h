// Perturbations (docs/world-file.md, "Perturbations"): how far the real world may differ from
// the nominal one. A world file's perturbation set gives a range per kind (friction, masses,
// motors, encoder noise, control delay, pushes, the terrain's own seed); a draw picks one value
// in every range, so one set stands for a whole family of worlds.
//
// A draw is a function of its seed alone: the same seed gives the same world in any thread or
// process. Every draw takes the same random numbers in the same order whichever kinds are on, so
// the draw of one kind alone holds the same value as the draw of all kinds together.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "leggen/robot/robot_spec.h"

namespace leggen {

struct WorldSpec;

enum class PerturbationKind {
  Friction,      ///< the friction coefficients × a scale
  BodyMass,      ///< the body's mass × a scale
  LegMass,       ///< every leg part's mass × one scale
  MotorTorque,   ///< every motor's maximum torque × one scale
  MotorSpeed,    ///< every motor's maximum speed × one scale
  EncoderNoise,  ///< Gaussian noise of a drawn σ on every joint reading the controller gets
  ControlDelay,  ///< the motors receive the commands a drawn number of control periods late
  Push,          ///< horizontal impulses on the body at drawn times, directions and size
  Terrain,       ///< rough ground and scattered obstacles laid out from a drawn seed
};
inline constexpr int kPerturbationKinds = 9;
/// A set of kinds as bits (1 << kind).
using PerturbationKinds = unsigned;
inline constexpr PerturbationKinds kAllPerturbationKinds = (1u << kPerturbationKinds) - 1;
inline constexpr PerturbationKinds kindBit(PerturbationKind kind) { return 1u << static_cast<int>(kind); }

/// The file's name of a kind ("friction", "body_mass", ...), and back. @throws InputError.
std::string toString(PerturbationKind kind);
PerturbationKind perturbationKindNamed(const std::string& name);
/// What a kind's size means, with its unit, for tables and figures ("friction × ", "σ, deg").
std::string sizeLabel(PerturbationKind kind);

struct PushSpec {
  int count = 0;                                   ///< pushes per walk (0: none)
  std::array<double, 2> timeS{5.0, 55.0};          ///< s: each push's time, uniform in the range
  std::array<double, 2> impulseNs{1.0, 1.0};       ///< N·s: the walk's push size, uniform in the range
  std::array<double, 2> directionDeg{0.0, 360.0};  ///< heading, 0 = +x (forward), 90 = +z
};

/// A perturbation set: a range per kind; a range [a, a] fixes the value, the identity range
/// (scale [1, 1], σ 0, no delay, no pushes, no reseeding) leaves the kind off.
struct PerturbationSpec {
  int seed = 1;  ///< mixed into every draw
  std::array<double, 2> frictionScale{1.0, 1.0};
  std::array<double, 2> bodyMassScale{1.0, 1.0};
  std::array<double, 2> legMassScale{1.0, 1.0};
  std::array<double, 2> motorTorqueScale{1.0, 1.0};
  std::array<double, 2> motorSpeedScale{1.0, 1.0};
  double encoderNoiseDeg = 0.0;  ///< σ uniform in [0, this], degrees
  int controlDelayPeriods = 0;   ///< delay uniform in {0, …, this} control periods
  PushSpec pushes;
  bool reseedTerrain = false;  ///< rough ground's and scattered obstacles' seeds drawn afresh
};

/// Whether `spec` varies `kind`; any kind.
bool varies(const PerturbationSpec& spec, PerturbationKind kind);
bool variesAnything(const PerturbationSpec& spec);
/// The kinds `spec` varies.
PerturbationKinds variedKinds(const PerturbationSpec& spec);

/// One push: when, and the impulse on the body's centre in world axes (N·s; y is 0).
struct Push {
  double time = 0.0;
  std::array<double, 3> impulse{};
};

/// One drawn world: every value of the set picked (kinds not drawn at their identity).
struct PerturbationDraw {
  double frictionScale = 1.0;
  double bodyMassScale = 1.0;
  double legMassScale = 1.0;
  double motorTorqueScale = 1.0;
  double motorSpeedScale = 1.0;
  double encoderNoise = 0.0;  ///< σ, rad
  int controlDelay = 0;       ///< control periods
  double pushImpulse = 0.0;   ///< N·s, each push's size
  std::vector<Push> pushes;   ///< in time order
  bool reseedTerrain = false;
  int terrainSeed = 1;            ///< used when reseedTerrain
  std::uint64_t encoderSeed = 0;  ///< the encoder noise's stream
  /// The drawn value of `kind` (the scale, σ in degrees, periods, N·s, the seed).
  double size(PerturbationKind kind) const;
};

/// Draws one world of `spec` from `seed`, varying only `kinds` (the others at their identity).
PerturbationDraw drawPerturbation(const PerturbationSpec& spec, std::uint64_t seed,
                                  PerturbationKinds kinds = kAllPerturbationKinds);

/// `robot` with the draw's masses and motor limits.
RobotSpec perturbedRobot(const RobotSpec& robot, const PerturbationDraw& draw);
/// `world` with the draw's terrain seeds (the rough ground's and every scattered obstacle
/// feature's), and no perturbation set (the world as drawn).
WorldSpec perturbedWorld(const WorldSpec& world, const PerturbationDraw& draw);

}  // namespace leggen

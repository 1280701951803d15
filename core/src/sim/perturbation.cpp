#include "leggen/sim/perturbation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "leggen/common/error.h"
#include "leggen/common/rng.h"
#include "leggen/sim/world_spec.h"

namespace leggen {
namespace {

constexpr std::array<const char*, kPerturbationKinds> kNames{"friction",      "body_mass",   "leg_mass",
                                                             "motor_torque",  "motor_speed", "encoder_noise",
                                                             "control_delay", "push",        "terrain"};

bool isIdentity(const std::array<double, 2>& scale) { return scale[0] == 1.0 && scale[1] == 1.0; }

double within(const std::array<double, 2>& range, double u) { return range[0] + u * (range[1] - range[0]); }

}  // namespace

std::string toString(PerturbationKind kind) { return kNames.at(static_cast<std::size_t>(kind)); }

PerturbationKind perturbationKindNamed(const std::string& name) {
  for (int k = 0; k < kPerturbationKinds; ++k)
    if (name == kNames[static_cast<std::size_t>(k)]) return static_cast<PerturbationKind>(k);
  std::string known;
  for (const char* n : kNames) known += std::string(known.empty() ? "" : ", ") + n;
  throw InputError("no perturbation kind \"" + name + "\" (the kinds: " + known + ")");
}

std::string sizeLabel(PerturbationKind kind) {
  switch (kind) {
    case PerturbationKind::Friction: return "friction scale";
    case PerturbationKind::BodyMass: return "body mass scale";
    case PerturbationKind::LegMass: return "leg mass scale";
    case PerturbationKind::MotorTorque: return "motor torque scale";
    case PerturbationKind::MotorSpeed: return "motor speed scale";
    case PerturbationKind::EncoderNoise: return "encoder noise σ, deg";
    case PerturbationKind::ControlDelay: return "control delay, periods";
    case PerturbationKind::Push: return "push size, N·s";
    case PerturbationKind::Terrain: return "terrain seed";
  }
  return "?";
}

bool varies(const PerturbationSpec& s, PerturbationKind kind) {
  switch (kind) {
    case PerturbationKind::Friction: return !isIdentity(s.frictionScale);
    case PerturbationKind::BodyMass: return !isIdentity(s.bodyMassScale);
    case PerturbationKind::LegMass: return !isIdentity(s.legMassScale);
    case PerturbationKind::MotorTorque: return !isIdentity(s.motorTorqueScale);
    case PerturbationKind::MotorSpeed: return !isIdentity(s.motorSpeedScale);
    case PerturbationKind::EncoderNoise: return s.encoderNoiseDeg > 0.0;
    case PerturbationKind::ControlDelay: return s.controlDelayPeriods > 0;
    case PerturbationKind::Push: return s.pushes.count > 0;
    case PerturbationKind::Terrain: return s.reseedTerrain;
  }
  return false;
}

PerturbationKinds variedKinds(const PerturbationSpec& spec) {
  PerturbationKinds kinds = 0;
  for (int k = 0; k < kPerturbationKinds; ++k)
    if (varies(spec, static_cast<PerturbationKind>(k))) kinds |= 1u << k;
  return kinds;
}

bool variesAnything(const PerturbationSpec& spec) { return variedKinds(spec) != 0; }

double PerturbationDraw::size(PerturbationKind kind) const {
  switch (kind) {
    case PerturbationKind::Friction: return frictionScale;
    case PerturbationKind::BodyMass: return bodyMassScale;
    case PerturbationKind::LegMass: return legMassScale;
    case PerturbationKind::MotorTorque: return motorTorqueScale;
    case PerturbationKind::MotorSpeed: return motorSpeedScale;
    case PerturbationKind::EncoderNoise: return encoderNoise * 180.0 / std::numbers::pi;
    case PerturbationKind::ControlDelay: return controlDelay;
    case PerturbationKind::Push: return pushImpulse;
    case PerturbationKind::Terrain: return terrainSeed;
  }
  return 0.0;
}

PerturbationDraw drawPerturbation(const PerturbationSpec& spec, std::uint64_t seed, PerturbationKinds kinds) {
  Rng rng(Rng::deriveSeed(static_cast<std::uint64_t>(spec.seed), seed));
  auto on = [&](PerturbationKind k) { return (kinds & kindBit(k)) != 0 && varies(spec, k); };
  // Always the same draws in the same order: one number per kind, then the pushes (whose count
  // is the spec's), so a kind's value does not depend on the others being on.
  std::array<double, kPerturbationKinds> u{};
  for (double& x : u) x = rng.uniform();
  const std::uint64_t encoderSeed = rng.next();
  auto value = [&](PerturbationKind k) { return u[static_cast<std::size_t>(k)]; };

  PerturbationDraw d;
  if (on(PerturbationKind::Friction))
    d.frictionScale = within(spec.frictionScale, value(PerturbationKind::Friction));
  if (on(PerturbationKind::BodyMass))
    d.bodyMassScale = within(spec.bodyMassScale, value(PerturbationKind::BodyMass));
  if (on(PerturbationKind::LegMass))
    d.legMassScale = within(spec.legMassScale, value(PerturbationKind::LegMass));
  if (on(PerturbationKind::MotorTorque))
    d.motorTorqueScale = within(spec.motorTorqueScale, value(PerturbationKind::MotorTorque));
  if (on(PerturbationKind::MotorSpeed))
    d.motorSpeedScale = within(spec.motorSpeedScale, value(PerturbationKind::MotorSpeed));
  if (on(PerturbationKind::EncoderNoise)) {
    d.encoderNoise = spec.encoderNoiseDeg * value(PerturbationKind::EncoderNoise) * std::numbers::pi / 180.0;
    d.encoderSeed = encoderSeed;
  }
  if (on(PerturbationKind::ControlDelay))
    d.controlDelay =
        std::min(spec.controlDelayPeriods,
                 static_cast<int>(value(PerturbationKind::ControlDelay) * (spec.controlDelayPeriods + 1)));
  if (on(PerturbationKind::Terrain)) {
    d.reseedTerrain = true;
    d.terrainSeed = 1 + static_cast<int>(value(PerturbationKind::Terrain) * 2147483646.0);
  }
  const PushSpec& p = spec.pushes;
  const double impulse = within(p.impulseNs, value(PerturbationKind::Push));
  for (int i = 0; i < p.count; ++i) {
    const double time = within(p.timeS, rng.uniform());
    const double heading = within(p.directionDeg, rng.uniform()) * std::numbers::pi / 180.0;
    if (on(PerturbationKind::Push))
      d.pushes.push_back({time, {impulse * std::cos(heading), 0.0, impulse * std::sin(heading)}});
  }
  if (on(PerturbationKind::Push)) d.pushImpulse = impulse;
  std::sort(d.pushes.begin(), d.pushes.end(), [](const Push& a, const Push& b) { return a.time < b.time; });
  return d;
}

RobotSpec perturbedRobot(const RobotSpec& robot, const PerturbationDraw& draw) {
  RobotSpec r = robot;
  r.body.mass *= draw.bodyMassScale;
  r.legs.thigh.mass *= draw.legMassScale;
  r.legs.shin.mass *= draw.legMassScale;
  r.legs.paw.mass *= draw.legMassScale;
  r.motors.maxTorque *= draw.motorTorqueScale;
  r.motors.maxSpeed *= draw.motorSpeedScale;
  return r;
}

WorldSpec perturbedWorld(const WorldSpec& world, const PerturbationDraw& draw) {
  WorldSpec w = world;
  w.perturbations = PerturbationSpec{};
  if (!draw.reseedTerrain) return w;
  w.ground.seed = draw.terrainSeed;
  // Each scattered feature gets its own stream from the drawn seed.
  for (std::size_t i = 0; i < w.features.size(); ++i)
    if (w.features[i].kind == FeatureKind::Obstacles && w.features[i].boxes.empty())
      w.features[i].seed =
          1 +
          static_cast<int>(Rng::deriveSeed(static_cast<std::uint64_t>(draw.terrainSeed), i) % 2147483646u);
  return w;
}

}  // namespace leggen

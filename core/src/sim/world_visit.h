// The field list of the world file (docs/world-file.md): one visit() per struct, shared by the
// reader and the writer.
#pragma once

#include <type_traits>

#include "io/json_archive.h"
#include "leggen/sim/world_spec.h"

namespace leggen {

namespace world_ranges {
inline io::Rule position() { return io::within(-1000.0, 1000.0, "m"); }
inline io::Rule boxSize() { return io::within(0.001, 10.0, "m"); }
inline io::Rule seed() { return io::within(0.0, 2147483647.0, ""); }
inline io::Rule friction() { return io::within(0.0, 10.0, ""); }
}  // namespace world_ranges

// Fields of another kind are unknown fields (JsonReader::finish reports them).
template <class A>
void visit(A& a, GroundSpec& s) {
  a.choice("kind", s.kind, io::Need::Required,
           {{"flat", GroundKind::Flat}, {"slope", GroundKind::Slope}, {"rough", GroundKind::Rough}});
  if (s.kind == GroundKind::Slope) {
    a.field("angle_deg", s.angleDeg, io::Need::Required, io::within(-60.0, 60.0, "deg"));
  } else if (s.kind == GroundKind::Rough) {
    a.field("amplitude", s.amplitude, io::Need::Required, io::within(0.0, 0.5, "m"));
    a.field("wavelength", s.wavelength, io::Need::Required, io::within(0.01, 10.0, "m"));
    a.field("seed", s.seed, io::Need::Required, world_ranges::seed());
    a.field("x", s.x, io::Need::Optional, world_ranges::position());
    a.field("z", s.z, io::Need::Optional, world_ranges::position());
  }
}

template <class A>
void visit(A& a, ObstacleBox& s) {
  a.field("at", s.at, io::Need::Required, world_ranges::position());
  a.field("size", s.size, io::Need::Required, world_ranges::boxSize());
  a.field("yaw_deg", s.yawDeg, io::Need::Optional, io::within(-360.0, 360.0, "deg"));
}

template <class A>
void visit(A& a, FeatureSpec& s) {
  constexpr bool kWriting = std::is_same_v<A, io::JsonWriter>;
  a.choice("kind", s.kind, io::Need::Required,
           {{"steps", FeatureKind::Steps},
            {"obstacles", FeatureKind::Obstacles},
            {"friction_patch", FeatureKind::FrictionPatch}});
  switch (s.kind) {
    case FeatureKind::Steps:
      a.field("height", s.height, io::Need::Required, io::within(0.001, 0.5, "m"));
      a.field("depth", s.depth, io::Need::Required, io::within(0.01, 10.0, "m"));
      a.field("start_x", s.startX, io::Need::Required, io::within(-100.0, 100.0, "m"));
      a.field("count", s.count, io::Need::Required, io::within(1, 1000, ""));
      a.field("width", s.width, io::Need::Optional, io::within(0.01, 1000.0, "m"));
      break;
    case FeatureKind::Obstacles:
      if constexpr (kWriting) {
        if (!s.boxes.empty()) {
          a.list("boxes", s.boxes, io::Need::Required);
          break;
        }
      } else if (a.has("boxes")) {
        a.list("boxes", s.boxes, io::Need::Required);
        if (s.boxes.empty()) a.problem("boxes", "must list at least one box");
        break;
      }
      a.field("size", s.size, io::Need::Required, world_ranges::boxSize());
      a.field("count", s.count, io::Need::Required, io::within(1, 10000, ""));
      a.field("seed", s.seed, io::Need::Required, world_ranges::seed());
      a.field("x", s.x, io::Need::Required, world_ranges::position());
      a.field("z", s.z, io::Need::Required, world_ranges::position());
      break;
    case FeatureKind::FrictionPatch:
      a.field("x", s.x, io::Need::Required, world_ranges::position());
      a.field("z", s.z, io::Need::Required, world_ranges::position());
      a.field("friction", s.friction, io::Need::Required, world_ranges::friction());
      break;
  }
}

template <class A>
void visit(A& a, PushSpec& s) {
  a.field("count", s.count, io::Need::Required, io::within(0, 1000, ""));
  a.field("time_s", s.timeS, io::Need::Required, io::within(0.0, 1e6, "s"));
  a.field("impulse_Ns", s.impulseNs, io::Need::Required, io::within(0.0, 1000.0, "N·s"));
  a.field("direction_deg", s.directionDeg, io::Need::Optional, io::within(-360.0, 720.0, "deg"));
}

// Every field is optional: a missing one leaves its kind off.
template <class A>
void visit(A& a, PerturbationSpec& s) {
  constexpr auto opt = io::Need::Optional;
  a.field("seed", s.seed, opt, world_ranges::seed());
  a.field("friction_scale", s.frictionScale, opt, io::within(0.0, 10.0, ""));
  a.field("body_mass_scale", s.bodyMassScale, opt, io::within(0.05, 10.0, ""));
  a.field("leg_mass_scale", s.legMassScale, opt, io::within(0.05, 10.0, ""));
  a.field("motor_torque_scale", s.motorTorqueScale, opt, io::within(0.0, 10.0, ""));
  a.field("motor_speed_scale", s.motorSpeedScale, opt, io::within(0.0, 10.0, ""));
  a.field("encoder_noise_deg", s.encoderNoiseDeg, opt, io::within(0.0, 90.0, "deg"));
  a.field("control_delay_periods", s.controlDelayPeriods, opt, io::within(0, 1000, ""));
  a.object("pushes", s.pushes, opt);
  a.field("reseed_terrain", s.reseedTerrain, opt);
}

template <class A>
void visit(A& a, WorldSpec& s) {
  a.field("name", s.name, io::Need::Required);
  a.object("ground", s.ground, io::Need::Optional);
  a.list("features", s.features, io::Need::Optional);
  // Written only when it varies something, so a world without one reads as it always did.
  if constexpr (std::is_same_v<A, io::JsonWriter>) {
    if (variesAnything(s.perturbations)) a.object("perturbations", s.perturbations, io::Need::Optional);
  } else {
    a.object("perturbations", s.perturbations, io::Need::Optional);
  }
}

}  // namespace leggen

// The field list of the robot file: one visit() per struct, shared by the reader and the writer.
#pragma once

#include <type_traits>

#include "io/json_archive.h"
#include "leggen/robot/robot_spec.h"

namespace leggen {

// Every physical quantity has a range a real robot could have, from a toy to a heavy machine:
// beyond it ODE's arithmetic breaks down (a mass of 1e300 overflows its inertia) long before a
// walk could mean anything. docs/robot-file.md lists the ranges.
namespace robot_ranges {
inline io::Rule size() { return io::within(0.001, 10.0, "m"); }
inline io::Rule mass() { return io::within(0.001, 10000.0, "kg"); }
inline io::Rule attachment() { return io::within(-10.0, 10.0, "m"); }
inline io::Rule torque() { return io::within(0.001, 100000.0, "N·m"); }
inline io::Rule speed() { return io::within(0.001, 1000.0, "rad/s"); }
inline io::Rule friction() { return io::within(0.0, 10.0, ""); }
}  // namespace robot_ranges

template <class A>
void visit(A& a, BoxSpec& s) {
  a.field("size", s.size, io::Need::Required, robot_ranges::size());
  a.field("mass", s.mass, io::Need::Required, robot_ranges::mass());
}

template <class A>
void visit(A& a, JointSpec& s) {
  a.field("limits_deg", s.limitsDeg, io::Need::Required, io::within(-180.0, 180.0, "deg"));
}

template <class A>
void visit(A& a, LegsSpec& s) {
  constexpr bool kWriting = std::is_same_v<A, io::JsonWriter>;
  a.field("count", s.count, io::Need::Required, io::within(2, 8, ""));
  a.field("attach_x", s.attachX, io::Need::Required, robot_ranges::attachment());
  a.field("attach_y", s.attachY, io::Need::Optional, robot_ranges::attachment());
  a.object("thigh", s.thigh, io::Need::Required);
  a.object("shin", s.shin, io::Need::Required);
  a.object("hip", s.hip, io::Need::Required);
  a.object("knee", s.knee, io::Need::Required);
  a.choice("paw_mode", s.pawMode, io::Need::Required,
           {{"parallel", PawMode::Parallel}, {"none", PawMode::None}});
  // The paw and the ankle exist only on legs whose paw is held parallel.
  if (s.pawMode == PawMode::Parallel) {
    a.object("paw", s.paw, io::Need::Required);
    a.object("ankle", s.ankle, io::Need::Required);
  } else if constexpr (!kWriting) {
    for (const char* key : {"paw", "ankle"})
      if (a.has(key)) a.problem(key, "only allowed when legs.paw_mode is \"parallel\"");
  }
}

template <class A>
void visit(A& a, MotorSpec& s) {
  a.field("max_torque", s.maxTorque, io::Need::Required, robot_ranges::torque());
  a.field("max_speed", s.maxSpeed, io::Need::Required, robot_ranges::speed());
}

template <class A>
void visit(A& a, MaterialSpec& s) {
  a.field("friction", s.friction, io::Need::Required, robot_ranges::friction());
}

template <class A>
void visit(A& a, DesignRange& s) {
  a.field("dimension", s.dimension, io::Need::Required);
  a.field("range", s.range, io::Need::Required, io::within(-10.0, 100000.0, ""));
}

template <class A>
void visit(A& a, DesignSpec& s) {
  a.choice("masses", s.masses, io::Need::Required,
           {{"density", DesignMasses::Density}, {"fixed", DesignMasses::Fixed}});
  a.list("ranges", s.ranges, io::Need::Required);
}

template <class A>
void visit(A& a, RobotSpec& s) {
  a.field("name", s.name, io::Need::Required);
  a.object("body", s.body, io::Need::Required);
  a.object("legs", s.legs, io::Need::Required);
  a.object("motors", s.motors, io::Need::Required);
  a.object("materials", s.materials, io::Need::Required);
  // A fixed robot's file has no design section (files written before co-design are unchanged).
  if constexpr (std::is_same_v<A, io::JsonWriter>) {
    if (!s.design.ranges.empty()) a.object("design", s.design, io::Need::Optional);
  } else {
    a.object("design", s.design, io::Need::Optional);
  }
}

}  // namespace leggen

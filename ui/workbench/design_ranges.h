// What the Robot panel does to the design section when a dimension is switched to a range
// [min, max] that evolution searches (co-design, leggen/robot/robot_design.h), or back to a value.
// Plain rules on a RobotSpec, no widgets, so that they can be tested and reused.
#pragma once

#include <array>
#include <string>

#include "leggen/robot/robot_spec.h"

namespace leggen::ui {

/// How far a new range reaches on each side of the value: ±20 %.
constexpr double kStartingRangeFraction = 0.2;

/// The robot file's own limits of dimension `key` (docs/robot-file.md): sizes [0.001, 10] m, hips
/// [-10, 10] m, torque [0.001, 100000] N·m, speed [0.001, 1000] rad/s.
std::array<double, 2> dimensionLimits(const std::string& key);

/// The range dimension `key` of `spec` starts with when switched on: the value ±20 % (a value of
/// 0, a hip at the body's centre line: ±20 % of the body's half extent along that axis), within
/// the field's limits, rounded outwards to the millimetre (the form's 3 decimals). When that range
/// would give the robot more problems than it has (a hip off the shortest body, a smallest design
/// that is no robot), it is narrowed towards the value, halving its reach, until it does not.
DesignRange startingRange(const RobotSpec& spec, const std::string& key);

/// The index of `key`'s range in spec.design.ranges, or -1 when it is a value.
int rangeIndex(const RobotSpec& spec, const std::string& key);

/// Switches dimension `key` of `spec` to its starting range (on) or back to its value (off).
void setRange(RobotSpec& spec, const std::string& key, bool on);

/// Drops the ranges of dimensions `spec` no longer has (a pair gone with the leg count, the paw
/// with the paw mode): a range of a part that is not there would only be an error.
void dropRangesOfMissingDimensions(RobotSpec& spec);

}  // namespace leggen::ui

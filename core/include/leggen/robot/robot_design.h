// Co-design: a robot file may turn some of its dimensions and motor limits into ranges, which
// evolution then searches together with the gait (docs/robot-file.md, "design").
//
// Each range becomes one design gene, in front of the gait's genes (leggen/control/
// expressed_genome.h); a genome's design genes give one concrete robot, `designedRobot`. What the
// file does not vary follows declared rules, so every design of the box is a robot the file
// describes:
//  - masses: by `masses` = density (each part keeps the nominal part's mass per unit volume) or
//    fixed (every part keeps its nominal mass);
//  - hips: a pair whose attach_x is not a range keeps its place as a fraction of the body's
//    length; attach_y, when not a range, keeps its place as a fraction of the body's height.
// The nominal values (the file's own) must lie inside their ranges: the nominal robot is one
// design of the box.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "leggen/common/error.h"
#include "leggen/robot/robot_spec.h"

namespace leggen {

/// A dimension that can be a range: its key, unit and a line of meaning.
struct DesignDimension {
  std::string key;
  std::string unit;
  std::string meaning;
};

/// Every dimension of `spec` that can be a range, in design-gene order: body size x, y, z; each
/// pair's attach_x, then attach_y; thigh, shin and (with a paw) paw size x, y, z; the motors'
/// maximum torque and speed.
std::vector<DesignDimension> designDimensions(const RobotSpec& spec);

/// The value of dimension `key` in `spec`. @throws InputError for a key `spec` does not have.
double dimensionValue(const RobotSpec& spec, const std::string& key);
/// Sets dimension `key` of `spec`, alone (no rule applied). @throws InputError for an unknown key.
void setDimensionValue(RobotSpec& spec, const std::string& key, double value);

inline bool hasDesign(const RobotSpec& spec) { return !spec.design.ranges.empty(); }

/// The ranges of `spec` in design-gene order (designDimensions' order, whatever the file's).
std::vector<DesignRange> orderedDesignRanges(const RobotSpec& spec);

/// The robot a genome's design genes describe (one value per range, in design-gene order), with
/// the mass and hip rules applied and no design of its own. Values are not checked here: the
/// genome's bounds are the ranges, and buildRobotModel checks the result.
/// Precondition (LEG_DEMAND): one value per range.
RobotSpec designedRobot(const RobotSpec& spec, std::span<const double> designGenes);

/// The smallest (every range at its min) and largest (every range at its max) designs.
std::array<RobotSpec, 2> designExtremes(const RobotSpec& spec);

/// The rules of the design section (called by buildRobotModel): known keys, each once, min <= max
/// within the field's own range, the nominal value inside, hips on the body for every design, and
/// the smallest and largest designs valid robots. Empty when all hold.
std::vector<InputProblem> designProblems(const RobotSpec& spec, const std::string& source);

}  // namespace leggen

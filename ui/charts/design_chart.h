// How a co-design run's body evolved: the champion's design per generation
// (leggen/run/design_history.h), each design dimension as its place in its range, so that a
// length in metres and a torque share one axis.
#pragma once

#include <QString>

#include <vector>

#include "leggen/robot/robot_spec.h"
#include "leggen/run/design_history.h"

class QChart;

namespace leggen::ui {

/// The legend name of a design dimension: its meaning without the parenthesis ("thigh length"),
/// short enough for the narrow Charts panel.
QString designLineName(const RobotSpec& spec, const DesignRange& range);
/// The same with its range, for a tool tip ("thigh length: 0.09–0.21 m").
QString designRangeText(const RobotSpec& spec, const DesignRange& range);

/// Where `value` lies in `range`, in % (0 at its least, 100 at its most; 50 for a range of one value).
double placeInRange(const DesignRange& range, double value);

/// A line per design range of `spec` (design-gene order): the champion's place in that range
/// against generation, points on, the generation axis from 0 to `lastGeneration` (at least the
/// last in `history`), the y axis 0–100 %. A robot without ranges gives an empty chart.
QChart* createDesignChart(const std::vector<GenerationDesign>& history, const RobotSpec& spec,
                          int lastGeneration, const QString& title);

}  // namespace leggen::ui

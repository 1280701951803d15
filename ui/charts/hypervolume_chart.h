// How a run's speed–stability front grew: per generation, the hypervolume of its walks so far
// (leggen/run/tradeoff.h, hypervolumeByGeneration), in m · rad/s, up to the rule's reference point.
#pragma once

#include <QString>

#include <vector>

#include "leggen/run/tradeoff.h"

class QChart;

namespace leggen::ui {

/// The reference point (D = 0, G = the rule's) as the chart's legend names it.
QString hypervolumeReference(const TradeoffRule& rule);

/// Hypervolume against generation, a line with its points, the generation axis from 0 to
/// `lastGeneration` (at least the last one in `points`); the legend names the reference point and
/// the front's size, the y axis the unit. When the front is still empty (no walk
/// completed on about half its legs) the line is flat at 0 and the legend says why.
QChart* createHypervolumeChart(const std::vector<GenerationHypervolume>& points, const TradeoffRule& rule,
                               int lastGeneration, const QString& title);

}  // namespace leggen::ui

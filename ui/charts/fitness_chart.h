// Fitness per generation (the paper's "the best and mean fitness per generation of a run").
#pragma once

#include <QColor>
#include <QString>

#include <vector>

#include "leggen/ga/optimizer.h"

class QAreaSeries;
class QChart;
class QLineSeries;

namespace leggen::ui {

/// A band between two lines, filled in `color` at 18 % opacity, without an outline. It owns the
/// two lines (an area series alone does not), so the chart that owns it frees them too.
QAreaSeries* createBandSeries(QLineSeries* lower, QLineSeries* upper, const QString& name, QColor color);

/// One run: best so far and mean F per generation, with the generation's min–max as a band.
QChart* createFitnessChart(const std::vector<GenerationStats>& log, const QString& title);

/// Several runs (seeds) of one experiment: the mean over runs of the best so far, a band of ± one
/// sample standard deviation around it, and the mean over runs of the generation's mean F.
/// Generations missing from shorter runs are left out of their means.
QChart* createSeedsFitnessChart(const std::vector<std::vector<GenerationStats>>& runs, const QString& title);

/// Runs compared: per run its best so far per generation (solid, named `names[i]`, with a legend
/// entry) and its mean F (dashed, the same colour, named "`names[i]` mean", no legend entry: the
/// title says which is which), a colour per run (seriesColor(i)).
QChart* createComparisonFitnessChart(const std::vector<std::vector<GenerationStats>>& runs,
                                     const std::vector<QString>& names, const QString& title);

}  // namespace leggen::ui

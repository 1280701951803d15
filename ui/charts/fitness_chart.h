// Fitness per generation (the paper's "the best and mean fitness per generation of a run").
#pragma once

#include <QString>

#include <vector>

#include "leggen/ga/optimizer.h"

class QChart;

namespace leggen::ui {

/// One run: best so far and mean F per generation, with the generation's min–max as a band.
QChart* createFitnessChart(const std::vector<GenerationStats>& log, const QString& title);

/// Several runs (seeds) of one experiment: the mean over runs of the best so far, a band of ± one
/// sample standard deviation around it, and the mean over runs of the generation's mean F.
/// Generations missing from shorter runs are left out of their means.
QChart* createSeedsFitnessChart(const std::vector<std::vector<GenerationStats>>& runs, const QString& title);

}  // namespace leggen::ui

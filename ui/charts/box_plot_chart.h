// Box plots of F per experiment or per robot (docs/method.md).
#pragma once

#include <QString>

#include <vector>

class QChart;

namespace leggen {
struct ExperimentRecord;
}

namespace leggen::ui {

/// One box, with its statistics worked out by the caller (leggen/stats).
struct BoxSummary {
  QString name;
  double lowWhisker, q1, median, q3, highWhisker;
  std::vector<double> outliers;  ///< drawn as points beyond the whiskers
};

/// Boxes side by side, labelled by name (under `categoryTitle`), with `valueTitle` (with its
/// unit) on the y axis, which starts at zero unless a value is below it. Without boxes: the
/// title saying so, and no axes.
QChart* createBoxPlotChart(const std::vector<BoxSummary>& boxes, const QString& valueTitle,
                           const QString& title, const QString& categoryTitle);

/// The box of the champions' F of one experiment of a batch (type-7 quartiles, 1.5 IQR
/// whiskers), named by its label. Precondition: at least one run.
BoxSummary fitnessBox(const ExperimentRecord& experiment);

/// Box plots of the champions' F, one box per experiment that has runs (named by label).
QChart* createFitnessBoxPlotChart(const std::vector<ExperimentRecord>& experiments, const QString& title);

}  // namespace leggen::ui

// The look shared by every chart: fonts readable at paper size, a white background, a palette.
#pragma once

#include <QColor>
#include <QString>

class QChart;
class QAbstractAxis;
class QValueAxis;
class QLineSeries;

namespace leggen::ui {

/// Applies the project's style to a chart and its axes (call after the axes are attached).
void styleChart(QChart* chart, const QString& title);
/// The i-th of `count` colours along a perceptually ordered ramp (dark blue → yellow), for
/// colouring by generation.
QColor rampColor(int i, int count);
/// A distinct colour for series i (lines, groups).
QColor seriesColor(int i);
/// Round ticks on `axis` for data from `lo` to `hi`: the step is the smallest of 1, 2, 5 × 10^k
/// that takes at most `maxIntervals` steps, the range is widened to whole steps, and the labels
/// have the step's decimals. The ticks sit a billionth of a step above k × step: the axis adds
/// its step up from the lowest tick, and the tick at 0 would otherwise come out a rounding error
/// below it, printed "-0.00".
void setRoundTicks(QValueAxis* axis, double lo, double hi, int maxIntervals = 5);
/// Whole generations between ticks for generations 0 to `maxGeneration`: the smallest of 1, 2, 5,
/// 10, 20, 50, ... that gives at most 10 intervals.
double generationTickStep(double maxGeneration);
/// Generations 0 to `lastGeneration` (at least 1) on `axis`, ticks at whole steps of
/// generationTickStep from 0.
void setGenerationRange(QValueAxis* axis, double lastGeneration);
/// A "generation" axis with whole-number labels and that range.
QValueAxis* createGenerationAxis(double lastGeneration);
/// A named line series drawn in `color`, `width` pixels wide.
QLineSeries* createLineSeries(const QString& name, QColor color, double width);

}  // namespace leggen::ui

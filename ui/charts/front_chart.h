// The speed–stability front (leggen/run/tradeoff.h) drawn on the D–G plane of the scatter: a step
// line through the front's walks, in the Charts panel over a run's walks and in the report's
// figure of an experiment's fronts (one line per seed, their union's bold).
#pragma once

#include <QColor>
#include <QList>
#include <QPointF>
#include <QString>

#include <vector>

class QChart;

namespace leggen::ui {

/// The corners of the staircase through front points (D, G) in any order: sorted by D, each
/// point joined to the next by going up to its G, then right to its D, so that the line is the
/// edge of what the front dominates (less D and more G than one of its walks).
QList<QPointF> frontStepPoints(QList<QPointF> front);

/// Draws `front` (D, G) over `chart`'s plot, on its first horizontal and vertical axes: a dark
/// step line named "front (n walks)" and its walks as large orange dots (a colour the
/// generations' ramp does not have), as the Charts panel draws it over the scatter.
void addFrontToChart(QChart* chart, const QList<QPointF>& front);
/// The front's colours: its dots, and its line (the dots' border).
QColor frontDotColor();
QColor frontLineColor();
/// "front (n walks)".
QString frontName(qsizetype walks);

/// One run's front, named (e.g. "seed 3").
struct NamedFront {
  QString name;
  QList<QPointF> points;  ///< (D, G) of its walks
};

/// The fronts of an experiment's runs, a thin step line and its points each, and the front of
/// their union bold on top; axes as the scatter's (distance D, instability G).
QChart* createFrontsChart(const std::vector<NamedFront>& runs, const QList<QPointF>& unionFront,
                          const QString& title);

}  // namespace leggen::ui

// The champions of a batch at the reference step against their evolved distance: a point per
// checked champion (one colour per experiment) and the line D_ref = D. A point far below the line
// is a gait that walked far only at the step it was evolved at (docs/physics.md).
#pragma once

#include <QString>

class QChart;

namespace leggen {
struct BatchReport;
}

namespace leggen::ui {

/// Nullptr-free: with no checked champion, an empty chart with the line alone.
QChart* createReferenceChart(const BatchReport& report, const QString& title);

}  // namespace leggen::ui

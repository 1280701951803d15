#include "charts/reference_chart.h"

#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>

#include "charts/chart_style.h"
#include "leggen/run/batch_report.h"

namespace leggen::ui {

QChart* createReferenceChart(const BatchReport& report, const QString& title) {
  auto* chart = new QChart;
  double lo = 0.0, hi = 0.0;
  int colour = 0;
  for (const ExperimentRecord& e : report.experiments) {
    if (e.runs.empty()) continue;
    auto* s = new QScatterSeries;
    s->setName(QString::fromStdString(e.label));
    const QColor c = seriesColor(colour++);
    s->setColor(c);
    s->setBorderColor(c.darker(130));
    s->setMarkerSize(9.0);
    for (const RunRecord& r : e.runs) {
      if (!r.checked) continue;
      s->append(r.distance, r.referenceDistance);
      lo = std::min({lo, r.distance, r.referenceDistance});
      hi = std::max({hi, r.distance, r.referenceDistance});
    }
    chart->addSeries(s);
  }
  const double margin = hi > lo ? 0.05 * (hi - lo) : 0.5;
  lo -= margin;
  hi += margin;
  auto* same = new QLineSeries;
  same->setName("D_ref = D");
  same->setPen(QPen(Qt::gray, 1.5, Qt::DashLine));
  same->append(lo, lo);
  same->append(hi, hi);
  chart->addSeries(same);
  auto* x = new QValueAxis;
  x->setTitleText("evolved distance D (m)");
  auto* y = new QValueAxis;
  y->setTitleText("distance at the reference step D_ref (m)");
  for (QValueAxis* axis : {x, y}) axis->setRange(lo, hi);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (auto* s : chart->series()) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
  styleChart(chart, title);
  chart->legend()->setAlignment(Qt::AlignRight);
  return chart;
}

}  // namespace leggen::ui

#include "charts/box_plot_chart.h"

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBoxPlotSeries>
#include <QtCharts/QBoxSet>
#include <QtCharts/QChart>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>

#include "charts/chart_style.h"
#include "leggen/run/batch_report.h"
#include "leggen/stats/descriptive.h"

namespace leggen::ui {

QChart* createBoxPlotChart(const std::vector<BoxSummary>& boxes, const QString& valueTitle,
                           const QString& title, const QString& categoryTitle) {
  auto* chart = new QChart;
  if (boxes.empty()) {
    // No axes: a category axis without categories draws its title in the chart's corner.
    chart->legend()->hide();
    styleChart(chart, QObject::tr("%1 — no run has a champion yet").arg(title));
    return chart;
  }
  auto* series = new QBoxPlotSeries;
  series->setName(valueTitle);
  auto* outliers = new QScatterSeries;
  outliers->setName("outliers");
  outliers->setMarkerSize(7.0);
  outliers->setColor(Qt::white);
  outliers->setBorderColor(seriesColor(0).darker(140));
  QStringList names;
  double lo = 0.0, hi = 0.0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const BoxSummary& b = boxes[i];
    auto* set = new QBoxSet(b.lowWhisker, b.q1, b.median, b.q3, b.highWhisker, b.name);
    QColor fill = seriesColor(0);
    fill.setAlphaF(0.35);
    set->setBrush(fill);
    set->setPen(QPen(seriesColor(0).darker(140), 1.5));
    series->append(set);
    names << b.name;
    lo = std::min(lo, b.lowWhisker);
    hi = std::max(hi, b.highWhisker);
    for (double v : b.outliers) {
      outliers->append(static_cast<double>(i), v);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  chart->addSeries(series);
  chart->addSeries(outliers);
  auto* x = new QBarCategoryAxis;
  x->append(names);
  x->setTitleText(categoryTitle);
  auto* y = new QValueAxis;
  y->setTitleText(valueTitle);
  // From zero (or the lowest value below it) to the highest: the margin goes only where there
  // is data beyond zero, or nice numbers would round it out to a whole empty tick below.
  const double margin = hi > lo ? 0.06 * (hi - lo) : 0.5;
  y->setRange(lo < 0.0 ? lo - margin : 0.0, hi + margin);
  // The outliers sit on a hidden value axis whose units are box positions (0, 1, ...).
  auto* positions = new QValueAxis;
  positions->setRange(-0.5, static_cast<double>(boxes.size()) - 0.5);
  positions->setVisible(false);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(positions, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  outliers->attachAxis(positions);
  outliers->attachAxis(y);
  chart->legend()->hide();
  styleChart(chart, title);
  return chart;
}

BoxSummary fitnessBox(const ExperimentRecord& e) {
  const BoxplotStats b = computeBoxplot(e.values(&RunRecord::fitness));
  return {QString::fromStdString(e.label), b.lowerWhisker, b.q1, b.median, b.q3, b.upperWhisker, b.outliers};
}

QChart* createFitnessBoxPlotChart(const std::vector<ExperimentRecord>& experiments, const QString& title) {
  std::vector<BoxSummary> boxes;
  for (const ExperimentRecord& e : experiments)
    if (!e.runs.empty()) boxes.push_back(fitnessBox(e));
  return createBoxPlotChart(boxes, "fitness F of the champions", title, "experiment");
}

}  // namespace leggen::ui

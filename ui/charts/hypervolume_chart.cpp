#include "charts/hypervolume_chart.h"

#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>

#include "charts/chart_style.h"

namespace leggen::ui {

QString hypervolumeReference(const TradeoffRule& rule) {
  return QStringLiteral("ref. D = 0, G = %1 rad/s").arg(rule.referenceInstability);
}

QChart* createHypervolumeChart(const std::vector<GenerationHypervolume>& points, const TradeoffRule& rule,
                               int lastGeneration, const QString& title) {
  auto* chart = new QChart;
  double top = 0.0;
  std::size_t frontSize = 0;
  for (const GenerationHypervolume& p : points) {
    top = std::max(top, p.hypervolume);
    lastGeneration = std::max(lastGeneration, p.generation);
    frontSize = p.frontSize;
  }
  // The legend says what the line is now: an empty front is not a bug of the chart.
  // (The axis title keeps to the unit: at 1280 px the panel's chart is 250 px high.)
  const QString name =
      points.empty() ? QStringLiteral("no walks yet")
      : top > 0.0 ? QStringLiteral("%1 · front of %2 walks").arg(hypervolumeReference(rule)).arg(frontSize)
      : frontSize > 0
          ? QStringLiteral("0: no front walk with D > 0, G < %1 rad/s").arg(rule.referenceInstability)
          : QStringLiteral("0: no walk on the front yet");
  QLineSeries* line = createLineSeries(name, seriesColor(2), 2.5);
  line->setObjectName("hypervolume");
  line->setPointsVisible(true);
  for (const GenerationHypervolume& p : points) line->append(p.generation, p.hypervolume);
  chart->addSeries(line);
  QValueAxis* x = createGenerationAxis(lastGeneration);
  auto* y = new QValueAxis;
  y->setTitleText("hypervolume (m·rad/s)");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  line->attachAxis(x);
  line->attachAxis(y);
  setRoundTicks(y, 0.0, top > 0.0 ? 1.05 * top : 1.0);  // (before the style: it rounds fixed ticks)
  styleChart(chart, title);
  return chart;
}

}  // namespace leggen::ui

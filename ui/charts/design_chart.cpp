#include "charts/design_chart.h"

#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>

#include "charts/chart_style.h"
#include "leggen/robot/robot_design.h"

namespace leggen::ui {

namespace {

const DesignDimension* dimensionOf(const std::vector<DesignDimension>& dims, const std::string& key) {
  for (const DesignDimension& d : dims)
    if (d.key == key) return &d;
  return nullptr;
}

}  // namespace

QString designLineName(const RobotSpec& spec, const DesignRange& range) {
  const std::vector<DesignDimension> dims = designDimensions(spec);
  const DesignDimension* d = dimensionOf(dims, range.dimension);
  return d ? QString::fromStdString(d->meaning).section(QStringLiteral(" ("), 0, 0)
           : QString::fromStdString(range.dimension);
}

QString designRangeText(const RobotSpec& spec, const DesignRange& range) {
  const std::vector<DesignDimension> dims = designDimensions(spec);
  const DesignDimension* d = dimensionOf(dims, range.dimension);
  return QStringLiteral("%1: %2–%3 %4")
      .arg(designLineName(spec, range))
      .arg(range.range[0])
      .arg(range.range[1])
      .arg(d ? QString::fromStdString(d->unit) : QString())
      .trimmed();
}

double placeInRange(const DesignRange& range, double value) {
  const double width = range.range[1] - range.range[0];
  return width > 0.0 ? 100.0 * (value - range.range[0]) / width : 50.0;
}

QChart* createDesignChart(const std::vector<GenerationDesign>& history, const RobotSpec& spec,
                          int lastGeneration, const QString& title) {
  auto* chart = new QChart;
  for (const GenerationDesign& g : history) lastGeneration = std::max(lastGeneration, g.generation);
  QValueAxis* x = createGenerationAxis(lastGeneration);
  auto* y = new QValueAxis;
  y->setTitleText("place in its range (%)");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  const std::vector<DesignRange> ranges = orderedDesignRanges(spec);
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    QLineSeries* line =
        createLineSeries(designLineName(spec, ranges[i]), seriesColor(static_cast<int>(i)), 2.0);
    line->setObjectName(QString::fromStdString("design:" + ranges[i].dimension));
    line->setPointsVisible(true);
    for (const GenerationDesign& g : history)
      if (i < g.values.size()) line->append(g.generation, placeInRange(ranges[i], g.values[i]));
    chart->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
  }
  setRoundTicks(y, 0.0, 100.0, 4);  // (before the style: it rounds fixed ticks)
  styleChart(chart, title);
  chart->legend()->setAlignment(Qt::AlignBottom);
  return chart;
}

}  // namespace leggen::ui

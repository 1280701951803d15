#include "charts/fitness_chart.h"

#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

#include "charts/chart_style.h"

namespace leggen::ui {

QAreaSeries* createBandSeries(QLineSeries* lower, QLineSeries* upper, const QString& name, QColor color) {
  auto* area = new QAreaSeries(upper, lower);
  // The area draws its edges but does not own them: parented to it, they go with it.
  upper->setParent(area);
  lower->setParent(area);
  area->setName(name);
  color.setAlphaF(0.18);
  area->setBrush(color);
  area->setPen(Qt::NoPen);
  return area;
}

namespace {

// Axes: generation (x) and F (y), fitted to the data with a margin.
void attachAxes(QChart* chart, double maxGeneration, double lo, double hi) {
  QValueAxis* x = createGenerationAxis(maxGeneration);
  auto* y = new QValueAxis;
  y->setTitleText("fitness F");
  const double margin = hi > lo ? 0.05 * (hi - lo) : 0.5;
  y->setRange(lo - margin, hi + margin);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (auto* s : chart->series()) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
}

}  // namespace

QChart* createFitnessChart(const std::vector<GenerationStats>& log, const QString& title) {
  auto* chart = new QChart;
  auto* best = createLineSeries("best so far", seriesColor(3), 2.5);
  auto* mean = createLineSeries("mean", seriesColor(0), 2.0);
  auto* lower = new QLineSeries;
  auto* upper = new QLineSeries;
  double lo = 0.0, hi = 0.0;
  for (const GenerationStats& s : log) {
    best->append(s.generation, s.best);
    mean->append(s.generation, s.mean);
    lower->append(s.generation, s.min);
    upper->append(s.generation, s.max);
    lo = std::min({lo, s.min, s.mean});
    hi = std::max({hi, s.max, s.best});
  }
  chart->addSeries(createBandSeries(lower, upper, "min–max", seriesColor(0)));
  chart->addSeries(mean);
  chart->addSeries(best);
  attachAxes(chart, log.empty() ? 1 : log.back().generation, lo, hi);
  styleChart(chart, title);
  return chart;
}

QChart* createSeedsFitnessChart(const std::vector<std::vector<GenerationStats>>& runs, const QString& title) {
  std::size_t generations = 0;
  for (const auto& run : runs) generations = std::max(generations, run.size());
  auto* chart = new QChart;
  auto* best = createLineSeries("best so far, mean over runs", seriesColor(3), 2.5);
  auto* mean = createLineSeries("mean F, mean over runs", seriesColor(0), 2.0);
  auto* lower = new QLineSeries;
  auto* upper = new QLineSeries;
  double lo = 0.0, hi = 0.0;
  for (std::size_t g = 0; g < generations; ++g) {
    double sumBest = 0, sumBestSq = 0, sumMean = 0;
    int n = 0;
    for (const auto& run : runs) {
      if (g >= run.size()) continue;
      sumBest += run[g].best;
      sumBestSq += run[g].best * run[g].best;
      sumMean += run[g].mean;
      ++n;
    }
    const double m = sumBest / n;
    const double sd = n > 1 ? std::sqrt(std::max(0.0, (sumBestSq - n * m * m) / (n - 1))) : 0.0;
    best->append(g, m);
    mean->append(g, sumMean / n);
    lower->append(g, m - sd);
    upper->append(g, m + sd);
    lo = std::min({lo, m - sd, sumMean / n});
    hi = std::max(hi, m + sd);
  }
  chart->addSeries(
      createBandSeries(lower, upper, QString("± 1 sd of best (%1 runs)").arg(runs.size()), seriesColor(3)));
  chart->addSeries(mean);
  chart->addSeries(best);
  attachAxes(chart, generations > 0 ? static_cast<double>(generations - 1) : 1, lo, hi);
  styleChart(chart, title);
  return chart;
}

QChart* createComparisonFitnessChart(const std::vector<std::vector<GenerationStats>>& runs,
                                     const std::vector<QString>& names, const QString& title) {
  auto* chart = new QChart;
  std::vector<QLineSeries*> means;
  double lo = 0.0, hi = 0.0, maxGeneration = 1.0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const QColor color = seriesColor(static_cast<int>(r));
    auto* best = createLineSeries(names[r], color, 2.5);
    auto* mean = createLineSeries(names[r] + " mean", color, 1.5);
    QPen dashed = mean->pen();
    dashed.setStyle(Qt::DashLine);
    mean->setPen(dashed);
    for (const GenerationStats& s : runs[r]) {
      best->append(s.generation, s.best);
      mean->append(s.generation, s.mean);
      lo = std::min({lo, s.best, s.mean});
      hi = std::max({hi, s.best, s.mean});
      maxGeneration = std::max(maxGeneration, static_cast<double>(s.generation));
    }
    chart->addSeries(best);
    chart->addSeries(mean);
    means.push_back(mean);
  }
  attachAxes(chart, maxGeneration, lo, hi);
  styleChart(chart, title);
  // Round ticks, as the panel's own fitness chart has ("−0.00" came out of the nice numbers).
  const double margin = hi > lo ? 0.05 * (hi - lo) : 0.5;
  for (QAbstractAxis* axis : chart->axes(Qt::Vertical))
    if (auto* values = qobject_cast<QValueAxis*>(axis)) setRoundTicks(values, lo - margin, hi + margin);
  // Two entries for two runs: the mean lines are told apart by their dashes (the title says so).
  for (QLineSeries* mean : means)
    for (QLegendMarker* m : chart->legend()->markers(mean)) m->setVisible(false);
  return chart;
}

}  // namespace leggen::ui

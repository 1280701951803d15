#include "charts/scatter_chart.h"

#include <QtCharts/QChart>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>

#include "charts/chart_style.h"
#include "leggen/run/batch_report.h"

namespace leggen::ui {
namespace {

QScatterSeries* scatter(const QString& name, QColor color, double size) {
  auto* s = new QScatterSeries;
  s->setName(name);
  s->setColor(color);
  s->setBorderColor(color.darker(130));
  s->setMarkerSize(size);
  return s;
}

void attachAxes(QChart* chart, const std::vector<WalkPoint>& points) {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (const WalkPoint& p : points) {
    x0 = std::min(x0, p.distance);
    x1 = std::max(x1, p.distance);
    y1 = std::max(y1, p.instability);
  }
  auto* x = new QValueAxis;
  x->setTitleText("distance D (m)");
  const double mx = x1 > x0 ? 0.05 * (x1 - x0) : 0.5;
  x->setRange(x0 - mx, x1 + mx);
  auto* y = new QValueAxis;
  y->setTitleText("instability G (rad/s)");
  y->setRange(y0, y1 > 0 ? 1.05 * y1 : 1.0);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (auto* s : chart->series()) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
}

}  // namespace

GroupBucket groupBucket(int group, int groups, int buckets) {
  const int b = std::min(buckets - 1, group * buckets / groups);
  // The groups g with g × buckets / groups == b, rounded down.
  return {b, (b * groups + buckets - 1) / buckets, ((b + 1) * groups + buckets - 1) / buckets - 1};
}

QChart* createScatterChart(const std::vector<WalkPoint>& points, const QString& groupName,
                           const QString& title, std::optional<WalkPoint> highlight) {
  int maxGroup = 0;
  for (const WalkPoint& p : points) maxGroup = std::max(maxGroup, p.group);
  const int groups = maxGroup + 1;
  const int buckets = std::min(groups, 8);
  auto* chart = new QChart;
  std::vector<QScatterSeries*> series;
  for (int b = 0; b < buckets; ++b) {
    const GroupBucket bucket = groupBucket((b * groups + buckets - 1) / buckets, groups, buckets);
    const int first = bucket.first, last = bucket.last;
    const QString name = first == last ? QString("%1 %2").arg(groupName).arg(first)
                                       : QString("%1 %2–%3").arg(groupName).arg(first).arg(last);
    // (The legend sits at the right, where ranges such as "generation 88–99" fit.)
    series.push_back(scatter(name, rampColor(b, buckets), 7.0));
  }
  for (const WalkPoint& p : points)
    series[static_cast<std::size_t>(groupBucket(p.group, groups, buckets).index)]->append(p.distance,
                                                                                          p.instability);
  for (auto* s : series) chart->addSeries(s);
  std::vector<WalkPoint> all = points;
  if (highlight) {
    auto* star = scatter("champion", QColor(220, 20, 60), 18.0);
    star->setMarkerShape(QScatterSeries::MarkerShapeStar);
    star->append(highlight->distance, highlight->instability);
    chart->addSeries(star);
    all.push_back(*highlight);
  }
  attachAxes(chart, all);
  styleChart(chart, title);
  chart->legend()->setAlignment(Qt::AlignRight);
  return chart;
}

QChart* createCategoryScatterChart(const std::vector<WalkPoint>& points,
                                   const std::vector<QString>& categories, const QString& title) {
  auto* chart = new QChart;
  std::vector<QScatterSeries*> series;
  for (std::size_t c = 0; c < categories.size(); ++c)
    series.push_back(scatter(categories[c], seriesColor(static_cast<int>(c)), 9.0));
  for (const WalkPoint& p : points)
    if (p.group >= 0 && p.group < static_cast<int>(series.size()))
      series[static_cast<std::size_t>(p.group)]->append(p.distance, p.instability);
  for (auto* s : series) chart->addSeries(s);
  attachAxes(chart, points);
  styleChart(chart, title);
  chart->legend()->setAlignment(Qt::AlignRight);
  return chart;
}

QChart* createChampionsChart(const BatchReport& report, const QString& title) {
  std::vector<WalkPoint> champions;
  std::vector<QString> labels;
  for (const ExperimentRecord& e : report.experiments) {
    if (e.runs.empty()) continue;
    labels.push_back(QString::fromStdString(e.label));
    for (const RunRecord& r : e.runs)
      champions.push_back({r.distance, r.instability, static_cast<int>(labels.size()) - 1});
  }
  return createCategoryScatterChart(champions, labels, title);
}

}  // namespace leggen::ui

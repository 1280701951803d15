#include "charts/front_chart.h"

#include <QtCharts/QChart>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>

#include "charts/chart_style.h"

namespace leggen::ui {

QList<QPointF> frontStepPoints(QList<QPointF> front) {
  std::ranges::sort(front, [](const QPointF& a, const QPointF& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
  });
  QList<QPointF> steps;
  for (qsizetype k = 0; k < front.size(); ++k) {
    if (k > 0) steps.append(QPointF(front[k - 1].x(), front[k].y()));  // up, then right
    steps.append(front[k]);
  }
  return steps;
}

QColor frontDotColor() { return QColor(255, 140, 0); }

QColor frontLineColor() { return QColor(40, 40, 40); }

QString frontName(qsizetype walks) {
  return walks == 1 ? QStringLiteral("front (1 walk)") : QStringLiteral("front (%1 walks)").arg(walks);
}

void addFrontToChart(QChart* chart, const QList<QPointF>& front) {
  const QList<QAbstractAxis*> x = chart->axes(Qt::Horizontal), y = chart->axes(Qt::Vertical);
  if (front.isEmpty() || x.isEmpty() || y.isEmpty()) return;
  QLineSeries* line = createLineSeries(frontName(front.size()), frontLineColor(), 2.0);
  line->append(frontStepPoints(front));
  auto* dots = new QScatterSeries;
  dots->setMarkerSize(10.0);
  dots->setColor(frontDotColor());
  dots->setBorderColor(frontLineColor());
  dots->append(front);
  for (QXYSeries* s : std::initializer_list<QXYSeries*>{line, dots}) {
    chart->addSeries(s);
    s->attachAxis(x.front());
    s->attachAxis(y.front());
  }
  for (QLegendMarker* m : chart->legend()->markers(dots)) m->setVisible(false);
  // The champion's star stays on top (a front walk it often is).
  for (QAbstractSeries* s : chart->series())
    if (auto* star = qobject_cast<QScatterSeries*>(s);
        star && star->markerShape() == QScatterSeries::MarkerShapeStar) {
      chart->removeSeries(star);
      chart->addSeries(star);
      star->attachAxis(x.front());
      star->attachAxis(y.front());
    }
}

QChart* createFrontsChart(const std::vector<NamedFront>& runs, const QList<QPointF>& unionFront,
                          const QString& title) {
  auto* chart = new QChart;
  double x0 = 0, x1 = 0, y1 = 0;
  const auto include = [&](const QList<QPointF>& points) {
    for (const QPointF& p : points) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y1 = std::max(y1, p.y());
    }
  };
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const QColor color = seriesColor(static_cast<int>(r));
    QLineSeries* line = createLineSeries(runs[r].name, color, 1.5);
    line->append(frontStepPoints(runs[r].points));
    chart->addSeries(line);
    // Its walks as dots on the line (no legend entry of their own: the line's says which run).
    auto* dots = new QScatterSeries;
    dots->setMarkerSize(6.0);
    dots->setColor(color);
    dots->setBorderColor(color.darker(130));
    dots->append(runs[r].points);
    chart->addSeries(dots);
    include(runs[r].points);
  }
  // The union's front on top, bold and dark: what the experiment reached over all its seeds.
  QLineSeries* all = createLineSeries(QStringLiteral("all seeds (%1 walks)").arg(unionFront.size()),
                                      QColor(30, 30, 30), 3.5);
  all->append(frontStepPoints(unionFront));
  chart->addSeries(all);
  include(unionFront);
  auto* x = new QValueAxis;
  x->setTitleText("distance D (m)");
  auto* y = new QValueAxis;
  y->setTitleText("instability G (rad/s)");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (QAbstractSeries* s : chart->series()) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
  const double mx = x1 > x0 ? 0.05 * (x1 - x0) : 0.5;
  setRoundTicks(x, x0 - mx, x1 + mx);  // (before the style: it rounds fixed ticks)
  setRoundTicks(y, 0.0, y1 > 0 ? 1.05 * y1 : 1.0);
  styleChart(chart, title);
  for (QAbstractSeries* s : chart->series())
    if (qobject_cast<QScatterSeries*>(s))
      for (QLegendMarker* m : chart->legend()->markers(s)) m->setVisible(false);
  chart->legend()->setAlignment(Qt::AlignRight);
  return chart;
}

}  // namespace leggen::ui

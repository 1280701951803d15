#include "charts/chart_style.h"

#include <QtCharts/QAbstractAxis>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <array>
#include <cmath>

namespace leggen::ui {

void styleChart(QChart* chart, const QString& title) {
  chart->setTitle(title);
  QFont titleFont = chart->titleFont();
  titleFont.setPointSize(13);
  titleFont.setBold(true);
  chart->setTitleFont(titleFont);
  chart->setBackgroundBrush(Qt::white);
  chart->setBackgroundRoundness(0);
  chart->setMargins(QMargins(6, 6, 6, 6));
  chart->setAnimationOptions(QChart::NoAnimation);
  QFont labels;
  labels.setPointSize(10);
  QFont axisTitle;
  axisTitle.setPointSize(11);
  for (QAbstractAxis* axis : chart->axes()) {
    // Round tick values (1, 2, 5 × 10^k) on number axes.
    // (Axes that set their own tick interval, such as generations, keep it.)
    if (auto* values = qobject_cast<QValueAxis*>(axis);
        values && values->isVisible() && values->tickType() == QValueAxis::TicksFixed)
      values->applyNiceNumbers();
    axis->setLabelsFont(labels);
    axis->setTitleFont(axisTitle);
    axis->setGridLineColor(QColor(225, 225, 225));
  }
  QFont legend;
  legend.setPointSize(10);
  chart->legend()->setFont(legend);
}

void setRoundTicks(QValueAxis* axis, double lo, double hi, int maxIntervals) {
  if (!(hi > lo)) hi = lo + 1.0;
  const auto intervals = [&](double step) {
    return std::ceil(hi / step - 1e-9) - std::floor(lo / step + 1e-9);
  };
  double step = 0.0;
  for (double scale = std::pow(10.0, std::floor(std::log10((hi - lo) / maxIntervals))); step == 0.0;
       scale *= 10.0)
    for (double m : {1.0, 2.0, 5.0})
      if (step == 0.0 && intervals(m * scale) <= maxIntervals) step = m * scale;
  const double first = std::floor(lo / step + 1e-9) * step, last = std::ceil(hi / step - 1e-9) * step;
  const double lift = 1e-9 * step;  // see the header
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(lift);
  axis->setTickInterval(step);
  axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
  axis->setRange(first, last + 2 * lift);
}

double generationTickStep(double maxGeneration) {
  for (double scale = 1.0;; scale *= 10.0)
    for (double s : {1.0, 2.0, 5.0})
      if (maxGeneration <= 10.0 * s * scale) return s * scale;
}

void setGenerationRange(QValueAxis* axis, double lastGeneration) {
  const double last = std::max(1.0, lastGeneration);
  axis->setRange(0, last);
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(0.0);
  axis->setTickInterval(generationTickStep(last));
}

QValueAxis* createGenerationAxis(double lastGeneration) {
  auto* axis = new QValueAxis;
  axis->setTitleText("generation");
  axis->setLabelFormat("%d");
  setGenerationRange(axis, lastGeneration);
  return axis;
}

QColor rampColor(int i, int count) {
  // Anchors of the viridis colour map; interpolated linearly.
  static const std::array<QColor, 5> kAnchors = {QColor(68, 1, 84), QColor(59, 82, 139), QColor(33, 145, 140),
                                                 QColor(94, 201, 98), QColor(253, 231, 37)};
  const double t = count > 1 ? static_cast<double>(i) / (count - 1) : 0.0;
  const double x = std::clamp(t, 0.0, 1.0) * (kAnchors.size() - 1);
  const int k = std::min(static_cast<int>(x), static_cast<int>(kAnchors.size()) - 2);
  const double f = x - k;
  const QColor& a = kAnchors[k];
  const QColor& b = kAnchors[k + 1];
  return QColor::fromRgbF(a.redF() + f * (b.redF() - a.redF()), a.greenF() + f * (b.greenF() - a.greenF()),
                          a.blueF() + f * (b.blueF() - a.blueF()));
}

QColor seriesColor(int i) {
  // Tableau's 10 plus two darker ones: twelve distinct colours, one per paper experiment.
  static const std::array<QColor, 12> kColors = {
      QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
      QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127),
      QColor(188, 189, 34),  QColor(23, 190, 207), QColor(0, 0, 128),     QColor(128, 0, 0)};
  return kColors[static_cast<std::size_t>(i) % kColors.size()];
}

QLineSeries* createLineSeries(const QString& name, QColor color, double width) {
  auto* s = new QLineSeries;
  s->setName(name);
  QPen pen(color);
  pen.setWidthF(width);
  s->setPen(pen);
  return s;
}

}  // namespace leggen::ui

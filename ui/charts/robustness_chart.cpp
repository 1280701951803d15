#include "charts/robustness_chart.h"

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "charts/box_plot_chart.h"
#include "charts/chart_style.h"
#include "leggen/stats/descriptive.h"

namespace leggen::ui {

QString shortGroupName(const std::string& group) {
  static const std::pair<const char*, const char*> kShort[] = {
      {"body_mass", "body mass"}, {"leg_mass", "leg mass"},   {"motor_torque", "torque"},
      {"motor_speed", "speed"},   {"encoder_noise", "noise"}, {"control_delay", "delay"}};
  for (const auto& [name, brief] : kShort)
    if (group == name) return brief;
  return QString::fromStdString(group);
}

std::string figureNamePart(const std::string& label) {
  std::string name = label;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return name;
}

std::vector<std::string> robustnessLabels(const std::vector<RobustnessSubject>& subjects) {
  std::vector<std::string> labels;
  for (const RobustnessSubject& s : subjects)
    if (std::find(labels.begin(), labels.end(), s.label) == labels.end()) labels.push_back(s.label);
  return labels;
}

QChart* createRobustnessBoxChart(const std::vector<RobustnessSubject>& subjects,
                                 const std::vector<RobustnessWalk>& walks, const std::string& label,
                                 const QString& title) {
  std::vector<std::string> groups;
  std::vector<std::vector<double>> values;
  for (const RobustnessWalk& w : walks) {
    if (subjects.at(w.subject).label != label) continue;
    auto at = std::find(groups.begin(), groups.end(), w.group);
    if (at == groups.end()) {
      groups.push_back(w.group);
      values.emplace_back();
      at = groups.end() - 1;
    }
    values[static_cast<std::size_t>(at - groups.begin())].push_back(w.result.fitness);
  }
  std::vector<BoxSummary> boxes;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const BoxplotStats b = computeBoxplot(values[g]);
    boxes.push_back(
        {shortGroupName(groups[g]), b.lowerWhisker, b.q1, b.median, b.q3, b.upperWhisker, b.outliers});
  }
  QChart* chart = createBoxPlotChart(boxes, "fitness F", title, "drawn worlds varying");
  // A dozen groups side by side: slanted names keep whole.
  for (QAbstractAxis* axis : chart->axes(Qt::Horizontal))
    if (auto* categories = qobject_cast<QBarCategoryAxis*>(axis)) categories->setLabelsAngle(-60);
  return chart;
}

QChart* createPerturbationSizeChart(const std::vector<RobustnessSubject>& subjects,
                                    const std::vector<RobustnessWalk>& walks, PerturbationKind kind,
                                    const QString& title) {
  auto* chart = new QChart;
  const std::vector<std::string> labels = robustnessLabels(subjects);
  std::vector<QScatterSeries*> series;
  for (std::size_t l = 0; l < labels.size(); ++l) {
    auto* s = new QScatterSeries;
    s->setName(QString::fromStdString(labels[l]));
    const QColor color = seriesColor(static_cast<int>(l));
    s->setColor(color);
    s->setBorderColor(color.darker(130));
    s->setMarkerSize(8.0);
    series.push_back(s);
  }
  double x0 = INFINITY, x1 = -INFINITY, y0 = 0.0, y1 = 0.0;
  for (const RobustnessWalk& w : walks) {
    if (w.group != toString(kind) || std::isnan(w.size)) continue;
    const auto l = std::find(labels.begin(), labels.end(), subjects.at(w.subject).label) - labels.begin();
    series[static_cast<std::size_t>(l)]->append(w.size, w.result.fitness);
    x0 = std::min(x0, w.size);
    x1 = std::max(x1, w.size);
    y0 = std::min(y0, w.result.fitness);
    y1 = std::max(y1, w.result.fitness);
  }
  for (auto* s : series) chart->addSeries(s);
  if (!(x1 >= x0)) x0 = 0.0, x1 = 1.0;
  auto* x = new QValueAxis;
  x->setTitleText(QString::fromStdString(sizeLabel(kind)));
  const double mx = x1 > x0 ? 0.05 * (x1 - x0) : 0.5;
  x->setRange(x0 - mx, x1 + mx);
  auto* y = new QValueAxis;
  y->setTitleText("fitness F");
  const double my = y1 > y0 ? 0.05 * (y1 - y0) : 0.5;
  y->setRange(y0 < 0.0 ? y0 - my : 0.0, y1 + my);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (auto* s : series) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
  styleChart(chart, title);
  chart->legend()->setAlignment(Qt::AlignRight);
  if (labels.size() < 2) chart->legend()->hide();
  return chart;
}

}  // namespace leggen::ui

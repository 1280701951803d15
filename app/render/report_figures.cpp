#include "render/render_hooks.h"

#include <QApplication>
#include <QString>

#include <filesystem>
#include <map>
#include <optional>

#include "charts/box_plot_chart.h"
#include "charts/chart_export.h"
#include "charts/design_chart.h"
#include "charts/fitness_chart.h"
#include "charts/front_chart.h"
#include "charts/reference_chart.h"
#include "charts/scatter_chart.h"
#include "leggen/run/run_folder.h"
#include "leggen/run/tradeoff.h"
#include "render/figure_writer.h"

namespace leggen::render {
namespace {

namespace fs = std::filesystem;

// Every walk of a run folder as (D, G, generation), and the champion's point.
std::vector<ui::WalkPoint> walksOf(const RunRecord& run) {
  std::vector<ui::WalkPoint> points;
  for (const WalkRow& row : readWalkLog(run.dir))
    points.push_back({row.walk.distance, row.walk.instability, row.generation});
  return points;
}

// The walks on the front of `run` (readBatchReport found them); none without a walk log.
std::vector<WalkResult> frontOf(const RunRecord& run) {
  std::vector<WalkResult> front;
  for (const WalkRow& row : run.front) front.push_back(row.walk);
  return front;
}

QList<QPointF> pointsOf(const std::vector<WalkResult>& walks) {
  QList<QPointF> points;
  for (const WalkResult& w : walks) points.append(QPointF(w.distance, w.instability));
  return points;
}

// The front of each run of `e` (named by seed) and of their union, as fronts.csv has them (the
// union of the runs' fronts, in seed order, under the experiment's rule); false when no run has
// a walk log.
bool frontsOf(const ExperimentRecord& e, std::vector<ui::NamedFront>& fronts, QList<QPointF>& unionFront) {
  std::vector<WalkResult> frontWalks;  // every run's front, in seed order
  std::optional<TradeoffRule> rule;
  for (const RunRecord& r : e.runs) {
    if (!r.hasFront) continue;
    if (!rule) rule = r.rule;
    const std::vector<WalkResult> front = frontOf(r);
    fronts.push_back({QString("seed %1").arg(r.seed), pointsOf(front)});
    frontWalks.insert(frontWalks.end(), front.begin(), front.end());
  }
  if (!rule) return false;
  std::vector<WalkResult> all;
  for (std::size_t i : tradeoffFront(frontWalks, *rule)) all.push_back(frontWalks[i]);
  unionFront = pointsOf(all);
  return true;
}

void writeFrontsFigure(const ExperimentRecord& e, const QString& name, FigureWriter& out) {
  std::vector<ui::NamedFront> fronts;
  QList<QPointF> unionFront;
  if (frontsOf(e, fronts, unionFront))
    out.write(ui::createFrontsChart(fronts, unionFront, name + ": speed–stability fronts"),
              "fronts_" + e.label);
}

// Whether `e`'s runs evolved a front (NSGA-II) rather than one champion.
bool evolvesAFront(const ExperimentRecord& e) {
  return !e.runs.empty() &&
         readRunConfig(e.runs.front().dir).setup.params.optimizer.kind == OptimizerKind::Nsga2;
}

void drawFigures(const BatchReport& report, FigureWriter& out) {
  // F of every experiment, and per robot.
  std::map<std::string, std::vector<ui::BoxSummary>> byRobot;
  for (const ExperimentRecord& e : report.experiments) {
    if (e.runs.empty()) continue;
    ui::BoxSummary b = ui::fitnessBox(e);
    b.name = QString::fromStdString(e.label + " " + e.method);
    byRobot[e.robot].push_back(b);
  }
  if (byRobot.empty()) return;
  out.write(ui::createFitnessBoxPlotChart(report.experiments, "F per experiment"), "fitness_by_experiment");
  for (const auto& [robot, boxes] : byRobot)
    out.write(ui::createBoxPlotChart(boxes, "fitness F of the champions",
                                     QString::fromStdString("F of " + robot), "experiment"),
              "fitness_" + robot);
  // Per experiment: best and mean F per generation over the seeds, and the first run alone with
  // the instability-distance scatter of all its walks.
  for (const ExperimentRecord& e : report.experiments) {
    if (e.runs.empty()) continue;
    const QString name = QString::fromStdString(e.label + ": " + e.robot + ", " + e.method + " " + e.pattern);
    std::vector<std::vector<GenerationStats>> logs;
    for (const RunRecord& r : e.runs) logs.push_back(r.generations);
    out.write(ui::createSeedsFitnessChart(logs, name), "generations_" + e.label);
    const RunRecord& first = e.runs.front();
    const std::string seed = "seed" + std::to_string(first.seed);
    out.write(ui::createFitnessChart(first.generations, name + QString(", seed %1").arg(first.seed)),
              "generations_" + e.label + "_" + seed);
    QChart* scatter = ui::createScatterChart(walksOf(first), "generation",
                                             name + QString(", seed %1: every walk").arg(first.seed),
                                             ui::WalkPoint{first.distance, first.instability, 0});
    ui::addFrontToChart(scatter, pointsOf(frontOf(first)));  // (as the window draws it)
    out.write(scatter, "scatter_" + e.label + "_" + seed);
    writeFrontsFigure(e, name, out);
    // A co-design experiment: how the first run's champion design changed (as the window's
    // Design tab draws it).
    if (!first.designHistory.empty()) {
      const RobotSpec robot = readRunConfig(first.dir).setup.robot;
      out.write(
          ui::createDesignChart(first.designHistory, robot, static_cast<int>(first.generations.size()) - 1,
                                name + QString(", seed %1: champion's design").arg(first.seed)),
          "design_" + e.label + "_" + seed);
    }
  }
  // The champions of the whole batch, one colour per experiment; and at the reference step.
  // The union front of each NSGA-II experiment on the same axes: the trade-off against the
  // single champions of the other experiments.
  QChart* champions = ui::createChampionsChart(report, "Champions: instability against distance");
  for (const ExperimentRecord& e : report.experiments) {
    std::vector<ui::NamedFront> fronts;
    QList<QPointF> unionFront;
    if (evolvesAFront(e) && frontsOf(e, fronts, unionFront)) ui::addFrontToChart(champions, unionFront);
  }
  out.write(champions, "champions");
  if (hasReferenceChecks(report))
    out.write(ui::createReferenceChart(report, "Champions at the reference step against evolved"),
              "reference");
}

}  // namespace

std::vector<std::string> drawReportFigures(const BatchReport& report, const std::string& dir) {
  startChartApplication();
  FigureWriter figures(dir);
  drawFigures(report, figures);
  return figures.written();
}

}  // namespace leggen::render

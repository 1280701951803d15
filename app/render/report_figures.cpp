#include "render/render_hooks.h"

#include <QApplication>
#include <QString>

#include <filesystem>
#include <map>

#include "charts/box_plot_chart.h"
#include "charts/chart_export.h"
#include "charts/fitness_chart.h"
#include "charts/reference_chart.h"
#include "charts/scatter_chart.h"
#include "leggen/run/run_folder.h"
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
    out.write(ui::createScatterChart(walksOf(first), "generation",
                                     name + QString(", seed %1: every walk").arg(first.seed),
                                     ui::WalkPoint{first.distance, first.instability, 0}),
              "scatter_" + e.label + "_" + seed);
  }
  // The champions of the whole batch, one colour per experiment; and at the reference step.
  out.write(ui::createChampionsChart(report, "Champions: instability against distance"), "champions");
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

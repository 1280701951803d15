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

namespace leggen::render {
namespace {

namespace fs = std::filesystem;

// The offscreen platform announces what it cannot do (size hints, a runtime folder); those
// notices mean nothing for figures written to files, so they are dropped. Others pass through.
void quietOffscreenNotices(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.contains("propagateSizeHints") || message.startsWith("QStandardPaths: XDG_RUNTIME_DIR")) return;
  std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, context, message)));
}

// Every walk of a run folder as (D, G, generation), and the champion's point.
std::vector<ui::WalkPoint> walksOf(const RunRecord& run) {
  std::vector<ui::WalkPoint> points;
  for (const WalkRow& row : readWalkLog(run.dir))
    points.push_back({row.walk.distance, row.walk.instability, row.generation});
  return points;
}

class FigureWriter {
 public:
  explicit FigureWriter(const std::string& dir) : m_dir(dir) { fs::create_directories(dir); }
  void write(QChart* chart, const std::string& name) {
    const QString base = QString::fromStdString((fs::path(m_dir) / name).string());
    ui::exportChart(chart, ui::defaultFigureSize(), base + ".png", base + ".svg");
    m_written.push_back(name);
  }
  const std::vector<std::string>& written() const { return m_written; }

 private:
  std::string m_dir;
  std::vector<std::string> m_written;
};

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
  // Qt Charts draws on the offscreen platform: no display needed.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  qInstallMessageHandler(quietOffscreenNotices);
  startApplication(true);
  FigureWriter figures(dir);
  drawFigures(report, figures);
  return figures.written();
}

}  // namespace leggen::render

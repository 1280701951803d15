#include "render/figure_writer.h"

#include <QApplication>
#include <QString>

#include <cstdio>
#include <filesystem>

#include "charts/chart_export.h"
#include "render/render_hooks.h"

namespace leggen::render {
namespace {

// The offscreen platform announces what it cannot do (size hints, a runtime folder); those
// notices mean nothing for figures written to files, so they are dropped. Others pass through.
void quietOffscreenNotices(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.contains("propagateSizeHints") || message.startsWith("QStandardPaths: XDG_RUNTIME_DIR")) return;
  std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, context, message)));
}

}  // namespace

void startChartApplication() {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  qInstallMessageHandler(quietOffscreenNotices);
  startApplication(true);
}

FigureWriter::FigureWriter(const std::string& dir) : m_dir(dir) { std::filesystem::create_directories(dir); }

void FigureWriter::write(QChart* chart, const std::string& name) {
  const QString base = QString::fromStdString((std::filesystem::path(m_dir) / name).string());
  ui::exportChart(chart, ui::defaultFigureSize(), base + ".png", base + ".svg");
  m_written.push_back(name);
}

}  // namespace leggen::render

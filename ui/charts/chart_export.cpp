#include "charts/chart_export.h"

#include <QImageWriter>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>

#include "leggen/common/error.h"

namespace leggen::ui {
namespace {

void commit(QSaveFile& file) {
  if (!file.commit())
    throw InputError(file.fileName().toStdString() +
                     ": cannot write the figure: " + file.errorString().toStdString());
}

}  // namespace

void exportChart(QChart* chart, QSize size, const QString& pngPath, const QString& svgPath) {
  QChartView view(chart);  // owns the chart from here
  view.setRenderHint(QPainter::Antialiasing);
  view.resize(size);
  view.setAttribute(Qt::WA_DontShowOnScreen);
  view.show();  // lays the chart out at its size; nothing appears on a screen
  if (!pngPath.isEmpty()) {
    QSaveFile file(pngPath);
    if (!file.open(QIODevice::WriteOnly))
      throw InputError(pngPath.toStdString() +
                       ": cannot write the figure: " + file.errorString().toStdString());
    QImageWriter writer(&file, "png");
    if (!writer.write(view.grab().toImage()))
      throw InputError(pngPath.toStdString() +
                       ": cannot encode the PNG: " + writer.errorString().toStdString());
    commit(file);
  }
  if (!svgPath.isEmpty()) {
    QSaveFile file(svgPath);
    if (!file.open(QIODevice::WriteOnly))
      throw InputError(svgPath.toStdString() +
                       ": cannot write the figure: " + file.errorString().toStdString());
    QSvgGenerator svg;
    svg.setOutputDevice(&file);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(chart->title());
    QPainter painter(&svg);
    view.render(&painter);
    painter.end();
    commit(file);
  }
}

}  // namespace leggen::ui

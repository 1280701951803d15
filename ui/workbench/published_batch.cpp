#include "workbench/published_batch.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStringList>

namespace leggen::ui {

std::optional<PublishedBatch> readPublishedBatch(const QString& dir) {
  QFile file(QDir(dir).filePath("summary.csv"));
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) return std::nullopt;
  const QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
  if (lines.isEmpty()) return std::nullopt;
  // (Labels and robot names hold no commas: summaryCsv writes plain fields.)
  const qsizetype runsColumn = lines.front().split(',').indexOf("runs");
  if (runsColumn < 0) return std::nullopt;
  PublishedBatch batch;
  for (qsizetype i = 1; i < lines.size(); ++i) {
    const QStringList fields = lines[i].split(',');
    bool ok = false;
    const int runs = runsColumn < fields.size() ? fields[runsColumn].toInt(&ok) : 0;
    if (!ok) return std::nullopt;
    batch.runs += runs;
  }
  const QDir figures(QDir(dir).filePath("figures"));
  if (QFileInfo(figures.filePath("fitness_by_experiment.png")).isFile())
    batch.fitnessFigure = figures.filePath("fitness_by_experiment.png");
  if (QFileInfo(figures.filePath("champions.png")).isFile())
    batch.championsFigure = figures.filePath("champions.png");
  return batch;
}

}  // namespace leggen::ui

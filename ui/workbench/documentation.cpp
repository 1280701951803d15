#include "workbench/documentation.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace leggen::ui {

QString documentationDirectory(const QString& programDir) {
  // (workbench.md, not just a docs/ folder: another program's docs must not be taken for ours.)
  const auto isOurs = [](const QString& dir) {
    return QFileInfo(QDir(dir).filePath("workbench.md")).isFile();
  };
  QDir dir(programDir.isEmpty() ? QCoreApplication::applicationDirPath() : programDir);
  if (isOurs(dir.filePath("../share/doc/leggen")))
    return QDir(dir.filePath("../share/doc/leggen")).canonicalPath();
  for (int up = 0; up < 8; ++up) {
    if (isOurs(dir.filePath("docs"))) return QDir(dir.filePath("docs")).canonicalPath();
    if (!dir.cdUp()) break;
  }
  return {};
}

}  // namespace leggen::ui

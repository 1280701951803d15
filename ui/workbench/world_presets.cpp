#include "workbench/world_presets.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <exception>

#include "leggen/sim/world_spec.h"

namespace leggen::ui {

QString worldsDirectory(const QString& programDir) {
  // (flat.json, not just a worlds/ folder: another program's worlds must not be taken for ours.)
  const auto isOurs = [](const QString& dir) { return QFileInfo(QDir(dir).filePath("flat.json")).isFile(); };
  QDir dir(programDir.isEmpty() ? QCoreApplication::applicationDirPath() : programDir);
  if (isOurs(dir.filePath("../share/leggen/resources/worlds")))
    return QDir(dir.filePath("../share/leggen/resources/worlds")).canonicalPath();
  for (int up = 0; up < 8; ++up) {
    if (isOurs(dir.filePath("resources/worlds")))
      return QDir(dir.filePath("resources/worlds")).canonicalPath();
    if (!dir.cdUp()) break;
  }
  return {};
}

std::vector<WorldPreset> worldPresets(const QString& programDir) {
  std::vector<WorldPreset> presets;
  const QString folder = worldsDirectory(programDir);
  if (folder.isEmpty()) return presets;
  for (const QFileInfo& f : QDir(folder).entryInfoList({"*.json"}, QDir::Files, QDir::Name)) {
    try {
      const WorldSpec world = readWorldSpec(f.absoluteFilePath().toStdString());
      presets.push_back({f.completeBaseName(), QString::fromStdString(world.name), f.absoluteFilePath()});
    } catch (const std::exception&) {
      // A damaged file is left out of the list; opening it by hand names its problem.
    }
  }
  std::stable_partition(presets.begin(), presets.end(),
                        [](const WorldPreset& p) { return p.name == "flat"; });
  return presets;
}

QString worldArgument(const QString& file, const QString& programDir) {
  if (file.isEmpty()) return {};
  const QString folder = worldsDirectory(programDir);
  const QFileInfo info(file);
  if (!folder.isEmpty() && QDir(info.absolutePath()).canonicalPath() == folder && info.suffix() == "json")
    return info.completeBaseName();
  return file;
}

}  // namespace leggen::ui

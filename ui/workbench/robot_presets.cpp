#include "workbench/robot_presets.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>

#include "leggen/common/error.h"
#include "leggen/robot/robot_model.h"

// Q_INIT_RESOURCE must be called outside any namespace.
static void initLeggenResources() { Q_INIT_RESOURCE(leggen); }

namespace leggen::ui {

QStringList robotPresetNames() {
  return {QStringLiteral("HexaL3J"), QStringLiteral("HexaL2J"), QStringLiteral("TetraL3J"),
          QStringLiteral("TetraL2J")};
}

QString robotPresetFile(const QString& name) {
  QString file = name.toLower();
  file.insert(file.size() - 3, '_');  // "tetral3j" → "tetra_l3j"
  return file + ".json";
}

RobotSpec robotPreset(const QString& name) {
  initLeggenResources();
  if (!robotPresetNames().contains(name))
    throw InputError("robot preset: unknown name '" + name.toStdString() + "'");
  QFile file(":/robots/" + robotPresetFile(name));
  if (!file.open(QIODevice::ReadOnly))
    throw InputError(file.fileName().toStdString() + ": the compiled-in preset is missing");
  const std::string text = file.readAll().toStdString();
  return parseRobot(text, robotPresetFile(name).toStdString()).spec();
}

QString robotsDirectory() {
  const QDir appDir(QCoreApplication::applicationDirPath());
  const QString expected = appDir.absoluteFilePath("../../../robots");
  if (QFile::exists(expected + "/tetra_l3j.json")) return QDir(expected).canonicalPath();
  QDir dir = appDir;
  for (int up = 0; up < 8; ++up) {
    if (QFile::exists(dir.filePath("robots/tetra_l3j.json")))
      return QDir(dir.filePath("robots")).canonicalPath();
    if (!dir.cdUp()) break;
  }
  return {};
}

}  // namespace leggen::ui

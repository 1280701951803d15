#include "workbench/file_kind.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include "leggen/run/run_folder.h"

namespace leggen::ui {
namespace {

// Files larger than this are no robot or gait (the biggest genomes are a few kB): not read whole.
constexpr qint64 kMaxJsonBytes = 16 * 1024 * 1024;

FileKindResult unknown(const QString& problem) { return {FileKind::Unknown, problem}; }

FileKindResult folderKind(const QDir& dir) {
  if (QFileInfo(dir.filePath("batch.json")).isFile()) return {FileKind::BatchFolder, {}};
  // A published run keeps config.json and champion.json only; both are run files.
  if (QFileInfo(dir.filePath(run_files::kConfig)).isFile() ||
      QFileInfo(dir.filePath(run_files::kChampion)).isFile())
    return {FileKind::RunFolder, {}};
  return unknown(
      QObject::tr("a folder that is neither a run folder (no %1) nor a batch folder (no batch.json)")
          .arg(run_files::kConfig));
}

}  // namespace

FileKindResult fileKind(const QString& path) {
  const QFileInfo info(path);
  if (!info.exists()) return unknown(QObject::tr("no such file or folder"));
  if (info.isDir()) return folderKind(QDir(path));
  if (info.size() > kMaxJsonBytes) return unknown(QObject::tr("too large for a robot or gait file"));
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return unknown(QObject::tr("cannot be read: %1").arg(file.errorString()));
  QJsonParseError error;
  const QJsonDocument json = QJsonDocument::fromJson(file.readAll(), &error);
  if (error.error != QJsonParseError::NoError)
    return unknown(QObject::tr("not JSON (%1 at byte %2)").arg(error.errorString()).arg(error.offset));
  if (!json.isObject()) return unknown(QObject::tr("JSON, but not an object"));
  const QJsonObject object = json.object();
  const QString schema = object.value("schema").toString();
  if (schema.startsWith("leggen.robot") || (schema.isEmpty() && object.contains("legs")))
    return {FileKind::Robot, {}};
  if (schema.startsWith("leggen.champion")) return {FileKind::Champion, {}};
  if (schema.startsWith("leggen.genome") || (schema.isEmpty() && object.contains("genes")))
    return {FileKind::Genome, {}};
  if (schema.startsWith("leggen.params"))
    return unknown(QObject::tr("a parameter file: its settings are made in the Evolution panel"));
  if (schema.startsWith("leggen.experiments"))
    return unknown(QObject::tr("an experiment-set file: run it with Run → Run batch…"));
  return unknown(
      schema.isEmpty()
          ? QObject::tr("no \"schema\" key, and neither a robot's \"legs\" nor a genome's \"genes\"")
          : QObject::tr("schema \"%1\" is none of a robot, champion or genome file").arg(schema));
}

}  // namespace leggen::ui

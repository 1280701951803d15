#include "workbench/folder_trash.h"

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QStandardPaths>

namespace leggen::ui {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("FolderTrash", text); }

}  // namespace

QString folderContents(const QString& dir) {
  qint64 files = 0, bytes = 0;
  for (QDirIterator it(dir, QDir::Files | QDir::Hidden | QDir::System, QDirIterator::Subdirectories);
       it.hasNext();) {
    it.next();
    ++files;
    bytes += it.fileInfo().size();
  }
  // The top level by name: what one recognises (config.json, generations.csv, A/, B/ …).
  QStringList names = QDir(dir).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden, QDir::Name);
  for (QString& n : names)
    if (QFileInfo(QDir(dir).filePath(n)).isDir()) n += '/';
  constexpr int kNamesShown = 8;
  const QString shown = names.mid(0, kNamesShown).join(", ") + (names.size() > kNamesShown ? ", …" : "");
  return tr("%1 files, %2: %3").arg(files).arg(QLocale().formattedDataSize(bytes), shown);
}

bool moveFolderToTrash(const QString& dir, QString* error) {
  if (!QFileInfo(dir).isDir()) {
    if (error) *error = tr("%1 is not there any more").arg(dir);
    return false;
  }
  // The home trash lives in the data folder (~/.local/share/Trash): without that folder, Qt 6.4
  // "trashes" into ./files/ under the working folder (and says it succeeded).
  QDir().mkpath(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation));
  QString inTrash;
  const bool moved = QFile::moveToTrash(dir, &inTrash);
  if (moved && QFileInfo(inTrash).isRelative()) QFile::rename(inTrash, dir);  // (that case: put back)
  if (!moved || QFileInfo(inTrash).isRelative()) {
    // (moveToTrash renames: a trash on another file system, or none, makes it fail.)
    if (error)
      *error = tr("%1 could not be moved to the trash (no trash on this system, or no permission); "
                  "it was left where it is")
                   .arg(dir);
    return false;
  }
  return true;
}

}  // namespace leggen::ui

// What a path given to the workbench is (a command-line argument, a dropped file, File → Open
// gait…): a robot file, a run folder, a batch folder, or a gait (a champion file or a genome
// file). Told by content: a folder by the files a run or a batch writes, a file by its "schema"
// key, else by its keys (a robot has "legs", a genome "genes"), as `leggen-cli validate` does.
#pragma once

#include <QString>

namespace leggen::ui {

enum class FileKind { Unknown, Robot, RunFolder, BatchFolder, Champion, Genome };

struct FileKindResult {
  FileKind kind = FileKind::Unknown;
  QString problem;  ///< why it is none of them (Unknown only), without the path
};

FileKindResult fileKind(const QString& path);

}  // namespace leggen::ui

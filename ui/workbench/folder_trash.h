// Removing a run or batch folder from disk: what it holds, told before asking, and the move to
// the desktop's trash (never a deletion: a folder trashed by mistake can be put back).
#pragma once

#include <QString>

namespace leggen::ui {

/// What `dir` holds, for the question asked before it goes: its files and their size, and for a
/// batch folder how many run folders it has (e.g. "12 files, 1.4 MB: config.json, …").
QString folderContents(const QString& dir);

/// Moves `dir` to the trash (QFile::moveToTrash). On failure the folder stays where it was and
/// `error` says why (no trash on this system, or it could not be moved).
bool moveFolderToTrash(const QString& dir, QString* error);

}  // namespace leggen::ui

// One writer per folder. A run folder (or a batch folder) is held by the process that writes it:
// the lock is the kernel's (flock on the folder), so it ends with the process however it ends (a
// kill -9 leaves no stale lock), and a note `lock.json` in the folder names the holder (pid,
// host, since) for the message the next writer sees. The note of a holder that is gone is
// replaced; the lock itself is never taken on the note's word.
#pragma once

#include <string>

namespace leggen {

class FolderLock {
 public:
  /// Holds `dir` (an existing folder) for this process.
  /// @throws InputError naming the holder when another writer holds it (this process too).
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  const std::string& dir() const { return m_dir; }

 private:
  std::string m_dir;
  int m_fd = -1;
};

/// The lock note's file name inside a held folder.
inline constexpr const char* kFolderLockNote = "lock.json";

}  // namespace leggen

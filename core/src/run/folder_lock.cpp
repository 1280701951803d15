#include "leggen/run/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/json_archive.h"
#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"

namespace leggen {
namespace {

namespace fs = std::filesystem;

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "an unknown host";
  return name;
}

std::string utcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

// Who the note says holds the folder, for the message; best effort (the note may be gone or
// half written by a holder that is starting).
std::string holderOf(const std::string& dir) {
  std::ifstream in((fs::path(dir) / kFolderLockNote).string());
  std::stringstream text;
  text << in.rdbuf();
  try {
    const io::Json note = io::Json::parse(text.str());
    return "process " + std::to_string(note.at("pid").get<long>()) + " on " +
           note.at("host").get<std::string>() + " since " + note.at("since").get<std::string>();
  } catch (const std::exception&) {
    return "another process";
  }
}

}  // namespace

FolderLock::FolderLock(const std::string& dir) : m_dir(dir) {
  m_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (m_fd < 0) throw InputError(dir + ": cannot open the folder to hold it: " + std::strerror(errno));
  if (::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(m_fd);
    m_fd = -1;
    if (error == EWOULDBLOCK)
      throw InputError(dir + ": in use by " + holderOf(dir) +
                       " (a folder has one writer at a time; wait for it, or stop it)");
    throw InputError(dir + ": cannot hold the folder: " + std::strerror(error));
  }
  // The folder's writer before us may have been killed while it replaced a file: the temporary
  // it left beside that file is never read, and only a writer may remove it.
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) fs::remove(entry.path(), error);
  io::Json note;
  note["pid"] = static_cast<long>(::getpid());
  note["host"] = hostName();
  note["since"] = utcNow();
  try {
    writeFileAtomically((fs::path(dir) / kFolderLockNote).string(), note.dump() + "\n");
  } catch (...) {
    ::close(m_fd);  // releases the lock
    throw;
  }
}

FolderLock::~FolderLock() {
  if (m_fd < 0) return;
  std::error_code ignored;
  fs::remove(fs::path(m_dir) / kFolderLockNote, ignored);
  ::close(m_fd);
}

}  // namespace leggen

#include "leggen/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "io/fault_injection.h"
#include "leggen/common/error.h"

namespace leggen {
namespace {

// A file that cannot be written because of where it was asked to go (a read-only or missing
// folder) is bad input; one that cannot be written because the machine failed (a full disk, an
// I/O error) is not: the command's exit status tells them apart.
[[noreturn]] void cannotWrite(const std::string& message, int error) {
  switch (error) {
    case EACCES:
    case EPERM:
    case EROFS:
    case ENOENT:
    case ENOTDIR:
    case EISDIR:
    case ENAMETOOLONG: throw InputError(message);
    default: throw std::runtime_error(message);
  }
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& contents) {
  std::string temp = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) cannotWrite(path + ": cannot write the file: " + std::strerror(errno), errno);
  auto fail = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    cannotWrite(path + ": cannot write the file (" + what + "): " + std::strerror(error), error);
  };
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0) fail("chmod");
  if (::fsync(fd) != 0) fail("fsync");
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    cannotWrite(path + ": cannot write the file (close): " + std::strerror(error), error);
  }
  io::writePoint();
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temp.c_str());
    cannotWrite(path + ": cannot write the file (rename): " + std::strerror(error), error);
  }
  io::writePoint();
}

}  // namespace leggen

namespace leggen {

void appendFileDurably(const std::string& path, const std::string& contents) {
  io::writePoint();
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) cannotWrite(path + ": cannot append to the file: " + std::strerror(errno), errno);
  // Under fault injection, the first half, a write point, then the rest.
  const std::size_t half = io::faultInjectionArmed() ? contents.size() / 2 : contents.size();
  std::size_t written = 0;
  while (written < contents.size()) {
    if (written == half && half < contents.size()) io::writePoint();
    const std::size_t end = written < half ? half : contents.size();
    const ssize_t n = ::write(fd, contents.data() + written, end - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      cannotWrite(path + ": cannot append to the file: " + std::strerror(error), error);
    }
    written += static_cast<std::size_t>(n);
  }
  const bool synced = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  if (!synced) cannotWrite(path + ": cannot flush the file to disk: " + std::strerror(error), error);
  io::writePoint();
}

}  // namespace leggen

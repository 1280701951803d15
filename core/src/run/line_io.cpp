#include "run/line_io.h"

#include <unistd.h>

#include <cerrno>

namespace leggen::run {

bool writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

bool readSome(int fd, std::string& pending) {
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    pending.append(buffer, static_cast<std::size_t>(n));
    return true;
  }
}

bool takeLine(std::string& pending, std::string& line) {
  const auto newline = pending.find('\n');
  if (newline == std::string::npos) return false;
  line = pending.substr(0, newline);
  pending.erase(0, newline + 1);
  return true;
}

bool readLine(int fd, std::string& pending, std::string& line) {
  while (!takeLine(pending, line))
    if (!readSome(fd, pending)) return false;
  return true;
}

}  // namespace leggen::run

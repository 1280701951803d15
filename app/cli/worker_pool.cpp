#include "cli/worker_pool.h"

#include <unistd.h>

#include <stdexcept>
#include <thread>

#include "leggen/common/error.h"

namespace leggen::cli {

std::vector<std::string> workerArgv() {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error("cannot find this program's path (/proc/self/exe)");
  return {std::string(self, static_cast<std::size_t>(n)), "worker"};
}

int workerCountFrom(const ParsedArgs& args) {
  const unsigned cores = std::thread::hardware_concurrency();
  const long workers = args.integer("workers", cores > 0 ? static_cast<long>(cores) : 1);
  if (workers < 1 || workers > 1024)
    throw InputError("--workers: must be from 1 to 1024, got " + args.value("workers"));
  return static_cast<int>(workers);
}

}  // namespace leggen::cli

#include "cli/qt_part.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

#include "leggen/error.h"

namespace leggen::cli {
namespace {

std::vector<char*> argvOf(std::vector<std::string>& words) {
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  return argv;
}

}  // namespace

QtPart& qtPart() {
  static QtPart part;
  return part;
}

std::string renderProgram() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path render = self.parent_path() / "leggen-render";
  return std::filesystem::exists(render, error) ? render.string() : std::string();
}

void execRenderProgram(const std::string& command, const Args& args, const std::string& what) {
  const std::string program = renderProgram();
  if (program.empty())
    throw InputError(what + " needs leggen-render (the Qt part of leggen-cli) next to this program; "
                     "this build has none (it was configured with -DLEG_BUILD_UI=OFF)");
  std::vector<std::string> words{program, command};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv = argvOf(words);
  std::fflush(stdout);
  std::fflush(stderr);
  execv(argv[0], argv.data());
  throw std::runtime_error("cannot run " + program);
}

int runRenderProgram(const std::string& command, const Args& args) {
  const std::string program = renderProgram();
  if (program.empty()) return -1;
  std::vector<std::string> words{program, command};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv = argvOf(words);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + program);
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace leggen::cli

#include "cli/qt_part.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

#include "leggen/common/error.h"

namespace leggen::cli {
namespace {

// `program command args…`, and the argv that points into it.
struct CommandLine {
  std::vector<std::string> words;
  std::vector<char*> argv;
  CommandLine(const std::string& program, const std::string& command, const Args& args)
      : words{program, command} {
    words.insert(words.end(), args.begin(), args.end());
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::fflush(stdout);
    std::fflush(stderr);
  }
};

}  // namespace

QtPart& qtPart() {
  static QtPart part;
  return part;
}

std::string renderProgram() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  // Next to this program in a build folder; in an installed tree, among the private programs
  // (libexec/leggen: it is run by leggen-cli, not by people).
  for (const std::filesystem::path& render :
       {self.parent_path() / "leggen-render", self.parent_path() / "../libexec/leggen/leggen-render"})
    if (std::filesystem::exists(render, error)) return render.lexically_normal().string();
  return {};
}

void execRenderProgram(const std::string& command, const Args& args, const std::string& what) {
  const std::string program = renderProgram();
  if (program.empty())
    throw InputError(
        what +
        " needs leggen-render (the Qt part of leggen-cli) next to this program or in ../libexec/leggen; "
        "this build has none (it was configured with -DLEG_BUILD_UI=OFF)");
  CommandLine line(program, command, args);
  execv(line.argv[0], line.argv.data());
  throw std::runtime_error("cannot run " + program);
}

void drawFigures(const std::function<std::vector<std::string>()>& draw, const std::string& figuresDir,
                 const std::string& command, const Args& args) {
  if (draw) {
    std::printf("%s: %zu figures (PNG and SVG)\n", figuresDir.c_str(), draw().size());
    return;
  }
  const int status = runRenderProgram(command, args);
  if (status < 0)
    std::fprintf(stderr,
                 "note: no figures: they are drawn by leggen-render (the Qt part of leggen-cli), which this "
                 "build has none of (-DLEG_BUILD_UI=OFF)\n");
  else if (status != 0)
    throw std::runtime_error("leggen-render could not draw the figures (exit status " +
                             std::to_string(status) + ")");
}

int runRenderProgram(const std::string& command, const Args& args) {
  const std::string program = renderProgram();
  if (program.empty()) return -1;
  CommandLine line(program, command, args);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + program);
  if (pid == 0) {
    execv(line.argv[0], line.argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return 1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace leggen::cli

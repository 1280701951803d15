// Runs a command line through the shell, as a user at a terminal would, for the tests of the
// command-line programs: exit status and everything printed.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace leggen::testing {

struct ShellRun {
  int status = -1;     ///< exit status (−1 if it did not exit normally)
  std::string output;  ///< stdout and stderr
};

inline ShellRun runInShell(const std::string& command) {
  ShellRun run;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) run.output += buffer;
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

}  // namespace leggen::testing

// leggen-render: the Qt part of leggen-cli (report and robustness figures with Qt Charts, replay videos with
// OpenGL). leggen-cli runs it for that work; it runs leggen-cli's own commands with the Qt
// hooks set, so both programs give the same results and messages.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/qt_part.h"
#include "leggen/common/error.h"
#include "render/render_hooks.h"

int main(int argc, char** argv) {
  using namespace leggen;
  cli::QtPart& part = cli::qtPart();
  part.drawReportFigures = render::drawReportFigures;
  part.drawRobustnessFigures = render::drawRobustnessFigures;
  part.checkVideo = render::checkVideo;
  part.prepareVideo = render::prepareVideo;
  part.renderVideo = render::renderVideo;

  const std::vector<std::string> all(argv + 1, argv + argc);
  const std::string command = all.empty() ? std::string() : all[0];
  const cli::Args args(all.begin() + (all.empty() ? 0 : 1), all.end());
  int status = 2;
  try {
    if (command == "replay")
      status = cli::replayCommand(args);
    else if (command == "report")
      status = cli::reportCommand(args);
    else if (command == "robustness")
      status = cli::robustnessCommand(args);
    else
      std::cerr << "usage: leggen-render replay|report|robustness ARGS… (run by leggen-cli for videos and "
                   "figures)\n";
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    status = 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    status = 1;
  }
  render::endApplication();
  return status;
}

#include "workbench/command_line.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <cstdio>
#include <cstdlib>

namespace leggen::ui {

QString fileArgument(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QCoreApplication::translate("leggen", "LegGen Workbench: evolves gaits for simulated legged robots."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(
      "FILE",
      QCoreApplication::translate("leggen",
                                  "A robot file, run folder, batch folder or gait file "
                                  "(champion.json or genome file) to open."),
      "[FILE]");
  parser.process(arguments);
  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    // (process() exits on its own errors only: the number of positionals is ours to check.)
    std::fputs(
        qPrintable(
            QCoreApplication::translate("leggen", "leggen: one FILE at most, got %1\n").arg(files.size())),
        stderr);
    std::exit(2);
  }
  return files.isEmpty() ? QString() : files.front();
}

}  // namespace leggen::ui

// The workbench's command line: `leggen [FILE]`, FILE a robot file, a run folder, a batch folder
// or a gait file (MainWindow::openPath tells which); --help and --version as usual.
#pragma once

#include <QString>
#include <QStringList>

namespace leggen::ui {

/// The file to open at start (empty: none). --help, --version and wrong arguments print and exit.
QString fileArgument(const QStringList& arguments);

}  // namespace leggen::ui

// leggen [FILE]: the desktop workbench. Everything lives in ui/workbench; this only sets up the
// application and opens FILE (a robot, run folder, batch folder or gait file) once it is shown.
#include <QApplication>
#include <QIcon>

#include "leggen/common/version.h"
#include "workbench/command_line.h"
#include "workbench/main_window.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("LegGen");
  QApplication::setApplicationName("LegGen Workbench");
  QApplication::setApplicationVersion(QString::fromUtf8(leggen::versionString()));
  QApplication::setDesktopFileName("io.github.leggen.Workbench");  // its installed menu entry
  const QString file = leggen::ui::fileArgument(QApplication::arguments());
  leggen::ui::MainWindow window;
  QApplication::setWindowIcon(window.windowIcon());
  window.show();
  if (!file.isEmpty()) window.openPath(file);  // (after show: its error box goes over the window)
  return QApplication::exec();
}

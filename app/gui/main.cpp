// leggen: the desktop workbench. Everything lives in ui/workbench; this only sets up the application.
#include <QApplication>
#include <QIcon>

#include "leggen/common/version.h"
#include "workbench/main_window.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("LegGen");
  QApplication::setApplicationName("LegGen Workbench");
  QApplication::setApplicationVersion(QString::fromUtf8(leggen::versionString()));
  QApplication::setDesktopFileName("leggen");
  leggen::ui::MainWindow window;
  QApplication::setWindowIcon(window.windowIcon());
  window.show();
  return QApplication::exec();
}

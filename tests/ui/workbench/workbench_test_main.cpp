// main() of the workbench's test binaries: a QApplication under the offscreen platform, with the
// window's settings kept in a folder of this process.
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

int main(int argc, char** argv) {
  // No display needed: also when CTest lists the tests, before TEST_ENVIRONMENT applies.
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);  // runs folders and data away from the user's
  QApplication app(argc, argv);
  QApplication::setOrganizationName("LegGenTest");
  QApplication::setApplicationName("workbench_test");
  // CTest runs tests in parallel processes, and one clearing or writing the settings must not
  // change what another reads back.
  QTemporaryDir settings;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings.path());
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// A fresh main window for each test, as a first session sees it: no settings, its runs folder in
// a temporary folder of the test, walks in `leggen-cli` worker processes, and no question on close.
#pragma once

#include <gtest/gtest.h>

#include <QSettings>
#include <QTemporaryDir>

#include <memory>

#include "workbench/evolution_controller.h"
#include "workbench/main_window.h"

namespace leggen::ui {

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(m_tmp.isValid());
    QSettings().clear();
    ASSERT_TRUE(QSettings().fileName().startsWith(QDir::tempPath())) << QSettings().fileName().toStdString();
    m_window = std::make_unique<MainWindow>();
    m_window->setAskOnClose(false);
    m_window->setRunsDirectory(m_tmp.filePath("runs"));
    m_window->controller()->setWorkerProgram(QStringLiteral(LEG_CLI_PATH));
  }
  void TearDown() override { m_window.reset(); }

  QTemporaryDir m_tmp;
  std::unique_ptr<MainWindow> m_window;
};

}  // namespace leggen::ui

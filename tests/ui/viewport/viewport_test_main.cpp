// The viewport tests that need no OpenGL run on the offscreen platform (widgets without a
// display; the viewport panel then shows its message instead of a GL view).
#include <QApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}

#include <QApplication>
#include <QGuiApplication>

#include <memory>

#include "render/render_hooks.h"

namespace leggen::render {
namespace {

std::unique_ptr<QGuiApplication>& application() {
  static std::unique_ptr<QGuiApplication> app;
  return app;
}

}  // namespace

void startApplication(bool widgets) {
  if (QCoreApplication::instance()) return;
  static int argc = 1;
  static char name[] = "leggen-render";
  static char* argv[] = {name, nullptr};
  if (widgets)
    application() = std::make_unique<QApplication>(argc, argv);
  else
    application() = std::make_unique<QGuiApplication>(argc, argv);
}

void endApplication() { application().reset(); }

}  // namespace leggen::render

// Renders scenes without a window: its own OpenGL context on a QOffscreenSurface, drawing into a
// multisampled framebuffer object with the same SceneRenderer as the viewport, labels painted on
// top. For video frames (the window's File menu and `leggen-cli replay --video`).
//
// Needs a QGuiApplication on a platform with OpenGL (xcb with a display or Xvfb); not the
// offscreen platform. Use from the GUI thread.
#pragma once

#include <QImage>
#include <QSize>
#include <QString>

#include <memory>

#include "viewport/camera.h"
#include "viewport/scene_renderer.h"

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace leggen::ui {

class OffscreenRenderer {
 public:
  OffscreenRenderer();
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Creates the context and a framebuffer of `size` pixels. False with the reason in `error`.
  bool create(const QSize& size, QString* error);
  /// One picture of `view` seen by `camera` (RGB, `size` pixels).
  QImage render(const SceneView& view, const OrbitCamera& camera);

 private:
  QSize m_size;
  std::unique_ptr<QOffscreenSurface> m_surface;
  std::unique_ptr<QOpenGLContext> m_context;
  std::unique_ptr<QOpenGLFramebufferObject> m_fbo;
  SceneRenderer m_renderer;
};

}  // namespace leggen::ui

#include "viewport/offscreen_renderer.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QPainter>

#include "viewport/viewport_widget.h"

namespace leggen::ui {

OffscreenRenderer::OffscreenRenderer() = default;

OffscreenRenderer::~OffscreenRenderer() {
  if (m_context && m_surface && m_context->makeCurrent(m_surface.get())) {
    m_fbo.reset();
    m_renderer.release();
    m_context->doneCurrent();
  }
}

bool OffscreenRenderer::create(const QSize& size, QString* error) {
  const QString problem = ViewportWidget::openGlProblem();
  if (!problem.isEmpty()) {
    if (error) *error = problem;
    return false;
  }
  m_size = size;
  m_context = std::make_unique<QOpenGLContext>();
  m_context->setFormat(ViewportWidget::surfaceFormat());
  m_surface = std::make_unique<QOffscreenSurface>();
  m_surface->setFormat(m_context->format());
  m_surface->create();
  if (!m_context->create() || !m_surface->isValid() || !m_context->makeCurrent(m_surface.get())) {
    if (error) *error = QStringLiteral("cannot create an offscreen OpenGL context");
    return false;
  }
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  format.setSamples(4);
  m_fbo = std::make_unique<QOpenGLFramebufferObject>(size, format);
  if (!m_fbo->isValid()) {
    if (error)
      *error = QStringLiteral("cannot create a %1×%2 framebuffer").arg(size.width()).arg(size.height());
    return false;
  }
  if (!m_renderer.initialize()) {
    if (error) *error = m_renderer.error();
    return false;
  }
  return true;
}

QImage OffscreenRenderer::render(const SceneView& view, const OrbitCamera& camera) {
  m_context->makeCurrent(m_surface.get());
  m_fbo->bind();
  m_renderer.render(view, camera, m_size);
  m_fbo->release();
  QImage image = m_fbo->toImage().convertToFormat(QImage::Format_RGB32);
  QPainter painter(&image);
  SceneRenderer::paintLabels(painter, view, camera, m_size);
  painter.end();
  return image;
}

}  // namespace leggen::ui

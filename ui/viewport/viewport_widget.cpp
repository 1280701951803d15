#include "viewport/viewport_widget.h"

#include <QGuiApplication>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QOpenGLWindow>
#include <QPainter>
#include <QToolTip>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace leggen::ui {

// The OpenGL window inside the viewport: it draws and forwards the mouse to its ViewportWidget.
class ViewportGlWindow : public QOpenGLWindow {
 public:
  explicit ViewportGlWindow(ViewportWidget* owner) : m_owner(owner) {
    setFormat(ViewportWidget::surfaceFormat(true));
  }

 protected:
  void initializeGL() override { m_owner->initializeGl(); }
  void paintGL() override {
    m_owner->paintGl(QSize(static_cast<int>(width() * devicePixelRatio()),
                           static_cast<int>(height() * devicePixelRatio())),
                     devicePixelRatio());
  }
  void mousePressEvent(QMouseEvent* e) override { m_owner->mousePressed(e); }
  void mouseMoveEvent(QMouseEvent* e) override { m_owner->mouseMoved(e); }
  void mouseReleaseEvent(QMouseEvent*) override { m_owner->m_panning = false; }
  void wheelEvent(QWheelEvent* e) override { m_owner->wheelTurned(e); }
  bool event(QEvent* e) override {
    if (e->type() == QEvent::Leave) m_owner->left();
    return QOpenGLWindow::event(e);
  }

 private:
  ViewportWidget* m_owner;
};

ViewportWidget::ViewportWidget(QWidget* parent) : QWidget(parent) {
  setObjectName("viewport");
  setMinimumSize(240, 200);
  m_view.parts = &m_parts;
  m_view.frame = &m_frame;
  m_view.trails = &m_trails;
  m_view.ghosts = &m_ghosts;
  m_window = new ViewportGlWindow(this);
  QWidget* container = QWidget::createWindowContainer(m_window, this);
  container->setFocusPolicy(Qt::StrongFocus);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(container);
}

ViewportWidget::~ViewportWidget() {
  if (m_renderer.initialized() && m_window->context()) {
    m_window->makeCurrent();
    m_renderer.release();
    m_window->doneCurrent();
  }
}

QString ViewportWidget::renderError() const { return m_renderer.error(); }

QImage ViewportWidget::grabFramebuffer() {
  // Draw the current state into the back buffer now, then read it (QOpenGLWindow's grab reads
  // what is there without drawing).
  if (!m_window->isExposed() || !m_window->context()) return m_window->grabFramebuffer();
  m_window->makeCurrent();
  const qreal dpr = m_window->devicePixelRatio();
  paintGl(QSize(static_cast<int>(m_window->width() * dpr), static_cast<int>(m_window->height() * dpr)), dpr);
  return m_window->grabFramebuffer();
}

QWindow* ViewportWidget::glWindow() { return m_window; }

QSurfaceFormat ViewportWidget::format() const { return m_window->format(); }

namespace {

// The OpenGL renderer's name (GL_RENDERER), read once by openGlProblem().
QString& rendererName() {
  static QString name;
  return name;
}

}  // namespace

QString ViewportWidget::openGlRenderer() {
  openGlProblem();
  return rendererName();
}

bool ViewportWidget::softwareRenderer() {
  const QString name = openGlRenderer();
  return name.contains("llvmpipe", Qt::CaseInsensitive) || name.contains("softpipe", Qt::CaseInsensitive) ||
         name.contains("swrast", Qt::CaseInsensitive);
}

QSurfaceFormat ViewportWidget::surfaceFormat(bool interactive) {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  // Multisampling smooths the edges; on a software renderer it halves the window's frame rate
  // (measured: 65 → 30 frames/s under llvmpipe), so the window does without it there. Video
  // frames keep it. LEGGEN_VIEWPORT_SAMPLES overrides (0, 2, 4, ...).
  bool set = false;
  const int samples = qEnvironmentVariableIntValue("LEGGEN_VIEWPORT_SAMPLES", &set);
  format.setSamples(set ? samples : (interactive && softwareRenderer() ? 0 : 4));
  return format;
}

QString ViewportWidget::openGlProblem() {
  static const QString problem = [] {
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
      return QStringLiteral(
                 "The 3D viewport needs OpenGL, which the '%1' platform does not offer "
                 "(run with a display or under a virtual X server: xvfb-run).")
          .arg(platform);
    QSurfaceFormat wanted;
    wanted.setVersion(3, 3);
    wanted.setProfile(QSurfaceFormat::CoreProfile);
    QOpenGLContext context;
    context.setFormat(wanted);
    if (!context.create())
      return QStringLiteral(
          "The 3D viewport needs OpenGL 3.3, but no OpenGL context could be created "
          "on this display.");
    const QSurfaceFormat got = context.format();
    if (got.majorVersion() * 10 + got.minorVersion() < 33)
      return QStringLiteral("The 3D viewport needs OpenGL 3.3; this display offers %1.%2.")
          .arg(got.majorVersion())
          .arg(got.minorVersion());
    QOffscreenSurface surface;
    surface.setFormat(got);
    surface.create();
    if (context.makeCurrent(&surface)) {
      rendererName() =
          QString::fromLatin1(reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER)));
      context.doneCurrent();
    }
    return QString();
  }();
  return problem;
}

void ViewportWidget::setRobot(std::vector<RobotPart> parts) {
  m_parts = std::move(parts);
  refresh();
}

void ViewportWidget::setTerrain(std::shared_ptr<const Terrain> terrain) {
  if (terrain == m_terrain) return;
  m_terrain = std::move(terrain);
  m_view.terrain = m_terrain.get();
  refresh();
}

void ViewportWidget::setFrame(const SceneFrame& frame) {
  m_frame = frame;
  updateFollow();
  refresh();
}

void ViewportWidget::setTrails(std::vector<std::vector<std::array<double, 3>>> trails) {
  m_trails = std::move(trails);
  refresh();
}

void ViewportWidget::setGhosts(std::vector<GhostRobot> ghosts) {
  m_ghosts = std::move(ghosts);
  refresh();
}

void ViewportWidget::setHud(const QStringList& lines) {
  m_view.hud = lines;
  refresh();
}

void ViewportWidget::setShowDistance(bool on) {
  m_view.showDistance = on;
  refresh();
}

void ViewportWidget::setShowContacts(bool on) {
  m_view.showContacts = on;
  refresh();
}

void ViewportWidget::setShowTrails(bool on) {
  m_view.showTrails = on;
  refresh();
}

void ViewportWidget::setFollow(bool on) {
  m_follow = on;
  updateFollow();
  refresh();
}

float ViewportWidget::sceneSize() const {
  // About the robot's largest extent (body length and leg length), m.
  float radius = 0.0f;  // farthest part centre from the body's, horizontally
  for (const PartPose& p : m_frame.parts)
    radius = std::max(radius, std::hypot(static_cast<float>(p.p_W[0] - m_frame.parts[0].p_W[0]),
                                         static_cast<float>(p.p_W[2] - m_frame.parts[0].p_W[2])));
  // The ghosts too: the view holds the largest design.
  for (const GhostRobot& g : m_ghosts)
    for (const PartPose& p : g.frame.parts)
      if (!m_frame.parts.empty())
        radius = std::max(radius, std::hypot(static_cast<float>(p.p_W[0] - m_frame.parts[0].p_W[0]),
                                             static_cast<float>(p.p_W[2] - m_frame.parts[0].p_W[2])));
  return std::max(0.5f, 2.0f * radius + 0.3f);
}

void ViewportWidget::resetView() { setPreset(OrbitCamera::Preset::ThreeQuarter); }

void ViewportWidget::setPreset(OrbitCamera::Preset preset) {
  QVector3D target(0.0f, 0.15f, 0.0f);
  if (!m_frame.parts.empty())
    target = QVector3D(static_cast<float>(m_frame.parts[0].p_W[0]),
                       0.6f * static_cast<float>(m_frame.parts[0].p_W[1]),
                       static_cast<float>(m_frame.parts[0].p_W[2]));
  m_camera.setPreset(preset, target, sceneSize());
  refresh();
}

void ViewportWidget::updateFollow() {
  if (!m_follow || m_frame.parts.empty()) return;
  const QVector3D t = m_camera.target();
  m_camera.setTarget(QVector3D(static_cast<float>(m_frame.parts[0].p_W[0]), t.y(),
                               static_cast<float>(m_frame.parts[0].p_W[2])));
}

void ViewportWidget::refresh() { m_window->update(); }

void ViewportWidget::initializeGl() {
  if (!m_renderer.initialize()) qWarning("viewport: %s", qPrintable(m_renderer.error()));
}

void ViewportWidget::paintGl(const QSize& pixels, qreal dpr) {
  ++m_framesPainted;
  m_renderer.render(m_view, m_camera, pixels);
  // The labels: painted by the raster engine into an image kept from frame to frame, blended
  // over the picture. Only their boxes are cleared, uploaded and blended: the whole image each
  // frame cost a software renderer (llvmpipe) four passes over every pixel.
  QRegion changed = m_labelRegion;  // last frame's labels: cleared now
  if (m_labels.size() != pixels) {
    m_labels = QImage(pixels, QImage::Format_RGBA8888_Premultiplied);
    m_labels.fill(Qt::transparent);
    changed = QRegion();
  }
  for (const QRect& box : changed)
    for (int y = box.top(); y <= box.bottom(); ++y)
      std::memset(m_labels.scanLine(y) + 4 * box.left(), 0, 4 * static_cast<std::size_t>(box.width()));
  m_labels.setDevicePixelRatio(dpr);
  QPainter painter(&m_labels);
  QVector<QRect> boxes;
  if (!m_renderer.initialized()) {
    painter.drawText(QRect(QPoint(0, 0), m_window->size()), Qt::AlignCenter | Qt::TextWordWrap,
                     m_renderer.error());
    boxes.push_back(QRect(QPoint(0, 0), m_window->size()));
  } else {
    boxes = SceneRenderer::paintLabels(painter, m_view, m_camera, m_window->size());
  }
  painter.end();
  // In device pixels, as rectangles that do not overlap (each pixel is blended once).
  m_labelRegion = QRegion();
  for (const QRect& box : boxes)
    m_labelRegion += QRectF(QPointF(box.topLeft()) * dpr, QSizeF(box.size()) * dpr)
                         .toAlignedRect()
                         .intersected(m_labels.rect());
  m_renderer.drawOverlay(m_labels, changed + m_labelRegion, m_labelRegion);
}

void ViewportWidget::mousePressed(QMouseEvent* event) {
  m_lastMouse = event->position().toPoint();
  m_panning = event->button() == Qt::RightButton || event->button() == Qt::MiddleButton ||
              (event->modifiers() & Qt::ShiftModifier);
}

void ViewportWidget::mouseMoved(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  if (event->buttons() == Qt::NoButton) {
    updateHover(event->position());
    return;
  }
  const QPoint d = pos - m_lastMouse;
  m_lastMouse = pos;
  if (m_panning)
    m_camera.pan(static_cast<float>(d.x()), static_cast<float>(d.y()), m_window->size());
  else
    m_camera.orbit(static_cast<float>(d.x()), static_cast<float>(d.y()));
  refresh();
}

void ViewportWidget::wheelTurned(QWheelEvent* event) {
  m_camera.zoom(static_cast<float>(event->angleDelta().y()) / 120.0f);
  refresh();
}

void ViewportWidget::left() {
  if (m_view.hoveredPart >= 0) {
    m_view.hoveredPart = -1;
    refresh();
  }
}

void ViewportWidget::updateHover(const QPointF& pos) {
  const Ray ray = m_camera.rayThrough(pos, m_window->size());
  const int part = pickPart(m_parts, m_frame.parts, {ray.origin.x(), ray.origin.y(), ray.origin.z()},
                            {ray.direction.x(), ray.direction.y(), ray.direction.z()});
  if (part == m_view.hoveredPart) return;
  m_view.hoveredPart = part;
  refresh();
  const QString text = part >= 0 ? QString::fromStdString(describePart(m_parts[part])) : QString();
  if (part >= 0)
    QToolTip::showText(m_window->mapToGlobal(pos.toPoint()), text, this);
  else
    QToolTip::hideText();
  emit partHovered(text);
}

}  // namespace leggen::ui

#include "viewport/viewport_widget.h"

#include <QGuiApplication>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace leggen::ui {
namespace {

// The labels and readout, painted with the raster engine in a transparent child widget that Qt
// composes over the OpenGL picture (mixing QPainter into the 3.3 core context is fragile).
class LabelOverlay : public QWidget {
 public:
  LabelOverlay(ViewportWidget* viewport) : QWidget(viewport), m_viewport(viewport) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setAttribute(Qt::WA_TranslucentBackground);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    if (!m_viewport->renderError().isEmpty()) {
      painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, m_viewport->renderError());
      return;
    }
    SceneRenderer::paintLabels(painter, m_viewport->view(), m_viewport->camera(), size());
  }

 private:
  ViewportWidget* m_viewport;
};

}  // namespace

ViewportWidget::ViewportWidget(QWidget* parent) : QOpenGLWidget(parent) {
  setObjectName("viewport");
  setFormat(surfaceFormat(true));
  setMouseTracking(true);
  setMinimumSize(240, 200);
  setFocusPolicy(Qt::StrongFocus);
  m_view.parts = &m_parts;
  m_view.frame = &m_frame;
  m_view.trails = &m_trails;
  m_labels = new LabelOverlay(this);
}

ViewportWidget::~ViewportWidget() {
  if (m_renderer.initialized() && context()) {
    makeCurrent();
    m_renderer.release();
    doneCurrent();
  }
}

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
      return QStringLiteral("The 3D viewport needs OpenGL, which the '%1' platform does not offer "
                            "(run with a display or under a virtual X server: xvfb-run).")
          .arg(platform);
    QSurfaceFormat wanted;
    wanted.setVersion(3, 3);
    wanted.setProfile(QSurfaceFormat::CoreProfile);
    QOpenGLContext context;
    context.setFormat(wanted);
    if (!context.create())
      return QStringLiteral("The 3D viewport needs OpenGL 3.3, but no OpenGL context could be created "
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
      rendererName() = QString::fromLatin1(reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER)));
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

void ViewportWidget::setFrame(const SceneFrame& frame) {
  m_frame = frame;
  updateFollow();
  refresh();
}

void ViewportWidget::setTrails(std::vector<std::vector<std::array<double, 3>>> trails) {
  m_trails = std::move(trails);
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
  return std::max(0.5f, 2.0f * radius + 0.3f);
}

void ViewportWidget::resetView() { setPreset(OrbitCamera::Preset::ThreeQuarter); }

void ViewportWidget::setPreset(OrbitCamera::Preset preset) {
  QVector3D target(0.0f, 0.15f, 0.0f);
  if (!m_frame.parts.empty())
    target = QVector3D(static_cast<float>(m_frame.parts[0].p_W[0]), 0.6f * static_cast<float>(m_frame.parts[0].p_W[1]),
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

void ViewportWidget::refresh() {
  update();
  m_labels->update();
}

void ViewportWidget::initializeGL() {
  if (!m_renderer.initialize()) qWarning("viewport: %s", qPrintable(m_renderer.error()));
}

void ViewportWidget::paintGL() {
  ++m_framesPainted;
  const qreal dpr = devicePixelRatioF();
  m_renderer.render(m_view, m_camera, QSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr)));
}

void ViewportWidget::resizeEvent(QResizeEvent* event) {
  QOpenGLWidget::resizeEvent(event);
  m_labels->setGeometry(rect());
}

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
  m_lastMouse = event->position().toPoint();
  m_dragButtons = event->buttons();
  m_panning = event->button() == Qt::RightButton || event->button() == Qt::MiddleButton ||
              (event->modifiers() & Qt::ShiftModifier);
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
  const QPoint pos = event->position().toPoint();
  if (event->buttons() == Qt::NoButton) {
    updateHover(event->position());
    return;
  }
  const QPoint d = pos - m_lastMouse;
  m_lastMouse = pos;
  if (m_panning) m_camera.pan(static_cast<float>(d.x()), static_cast<float>(d.y()), size());
  else m_camera.orbit(static_cast<float>(d.x()), static_cast<float>(d.y()));
  refresh();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent*) {
  m_dragButtons = Qt::NoButton;
  m_panning = false;
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
  m_camera.zoom(static_cast<float>(event->angleDelta().y()) / 120.0f);
  refresh();
}

void ViewportWidget::leaveEvent(QEvent*) {
  if (m_view.hoveredPart >= 0) {
    m_view.hoveredPart = -1;
    refresh();
  }
}

void ViewportWidget::updateHover(const QPointF& pos) {
  const Ray ray = m_camera.rayThrough(pos, size());
  const int part = pickPart(m_parts, m_frame.parts, {ray.origin.x(), ray.origin.y(), ray.origin.z()},
                            {ray.direction.x(), ray.direction.y(), ray.direction.z()});
  if (part == m_view.hoveredPart) return;
  m_view.hoveredPart = part;
  refresh();
  const QString text = part >= 0 ? QString::fromStdString(describePart(m_parts[part])) : QString();
  if (part >= 0) QToolTip::showText(mapToGlobal(pos.toPoint()), text, this);
  else QToolTip::hideText();
  emit partHovered(text);
}

}  // namespace leggen::ui

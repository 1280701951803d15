#include "viewport/camera.h"

#include <algorithm>
#include <cmath>

namespace leggen::ui {
namespace {

constexpr float kDegToRad = 3.14159265358979f / 180.0f;

}  // namespace

void OrbitCamera::setView(float yawDeg, float pitchDeg, float distance) {
  m_yaw = std::remainder(yawDeg, 360.0f);
  m_pitch = std::clamp(pitchDeg, kMinPitch, kMaxPitch);
  m_distance = std::clamp(distance, kMinDistance, kMaxDistance);
}

QVector3D OrbitCamera::eye() const {
  const float yaw = m_yaw * kDegToRad, pitch = m_pitch * kDegToRad;
  const QVector3D dir(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  return m_target + m_distance * dir;
}

QVector3D OrbitCamera::forward() const { return (m_target - eye()).normalized(); }

QVector3D OrbitCamera::right() const {
  // Horizontal, since pitch stays below 90°: forward × world up.
  return QVector3D::crossProduct(forward(), QVector3D(0, 1, 0)).normalized();
}

QVector3D OrbitCamera::up() const { return QVector3D::crossProduct(right(), forward()); }

QMatrix4x4 OrbitCamera::viewMatrix() const {
  QMatrix4x4 m;
  m.lookAt(eye(), m_target, QVector3D(0, 1, 0));
  return m;
}

QMatrix4x4 OrbitCamera::projectionMatrix(float aspect) const {
  QMatrix4x4 m;
  m.perspective(m_fovY, aspect, kNear, kFar);
  return m;
}

QPointF OrbitCamera::project(const QVector3D& p, const QSize& viewport, bool* inFront) const {
  // Camera coordinates by hand (equal to the view matrix): x right, y up, depth along forward.
  const QVector3D d = p - eye();
  const float depth = QVector3D::dotProduct(d, forward());
  if (inFront) *inFront = depth > 0.0f;
  const float h = std::tan(0.5f * m_fovY * kDegToRad);  // half height of the view at depth 1
  const float aspect = static_cast<float>(viewport.width()) / std::max(1, viewport.height());
  const float ndcX = QVector3D::dotProduct(d, right()) / (depth * h * aspect);
  const float ndcY = QVector3D::dotProduct(d, up()) / (depth * h);
  return {0.5 * viewport.width() * (1.0 + ndcX), 0.5 * viewport.height() * (1.0 - ndcY)};
}

Ray OrbitCamera::rayThrough(const QPointF& pixel, const QSize& viewport) const {
  const float h = std::tan(0.5f * m_fovY * kDegToRad);
  const float aspect = static_cast<float>(viewport.width()) / std::max(1, viewport.height());
  const float ndcX = static_cast<float>(2.0 * pixel.x() / std::max(1, viewport.width()) - 1.0);
  const float ndcY = static_cast<float>(1.0 - 2.0 * pixel.y() / std::max(1, viewport.height()));
  const QVector3D dir = forward() + right() * (ndcX * h * aspect) + up() * (ndcY * h);
  return {eye(), dir.normalized()};
}

void OrbitCamera::orbit(float dxPixels, float dyPixels) {
  // Dragging right turns the scene to the right (the eye moves left round the target).
  setView(m_yaw - dxPixels * kOrbitDegPerPixel, m_pitch + dyPixels * kOrbitDegPerPixel, m_distance);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, const QSize& viewport) {
  const float visibleHeight = 2.0f * m_distance * std::tan(0.5f * m_fovY * kDegToRad);
  const float metresPerPixel = visibleHeight / std::max(1, viewport.height());
  m_target += (-dxPixels * right() + dyPixels * up()) * metresPerPixel;
}

void OrbitCamera::zoom(float steps) { setView(m_yaw, m_pitch, m_distance * std::pow(0.85f, steps)); }

void OrbitCamera::setPreset(Preset preset, const QVector3D& target, float size) {
  m_target = target;
  const float d = std::max(0.5f, 2.3f * size);
  switch (preset) {
    case Preset::Side: setView(0.0f, 8.0f, d); break;
    case Preset::Top: setView(0.0f, kMaxPitch, 1.2f * d); break;
    case Preset::ThreeQuarter: setView(40.0f, 25.0f, d); break;
  }
}

}  // namespace leggen::ui

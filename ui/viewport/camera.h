// The viewport's orbit camera: a target point, seen from a direction (yaw about the vertical, pitch
// above the ground) at a distance, through a perspective lens. Pure math (Qt's vector and matrix
// types only), so projection and picking are tested without OpenGL.
//
// World axes (docs/method.md): x forward (the walking direction), y up, z lateral (+z right); ground
// y = 0. The eye sits at
//   eye = target + distance · (cos(pitch)·sin(yaw), sin(pitch), cos(pitch)·cos(yaw))
// so yaw 0, pitch 0 looks from the robot's right side (+z) with +x to the right of the screen.
#pragma once

#include <QMatrix4x4>
#include <QPointF>
#include <QSize>
#include <QVector3D>

namespace leggen::ui {

/// A ray in the world frame (for picking): origin and unit direction.
struct Ray {
  QVector3D origin;
  QVector3D direction;
};

class OrbitCamera {
 public:
  enum class Preset { Side, Top, ThreeQuarter };

  static constexpr float kMinPitch = -10.0f;   ///< deg (a little below the ground plane)
  static constexpr float kMaxPitch = 89.0f;    ///< deg (straight down is degenerate)
  static constexpr float kMinDistance = 0.1f;  ///< m
  static constexpr float kMaxDistance = 200.0f;
  static constexpr float kOrbitDegPerPixel = 0.4f;

  QVector3D target() const { return m_target; }
  void setTarget(const QVector3D& target) { m_target = target; }
  float yaw() const { return m_yaw; }            ///< deg
  float pitch() const { return m_pitch; }        ///< deg
  float distance() const { return m_distance; }  ///< m
  void setFieldOfView(float deg) { m_fovY = deg; }
  /// Sets the view direction and distance (pitch and distance clamped to their ranges).
  void setView(float yawDeg, float pitchDeg, float distance);

  QVector3D eye() const;
  /// Unit vectors of the view: forward (eye to target), right and up on the screen.
  QVector3D forward() const;
  QVector3D right() const;
  QVector3D up() const;

  QMatrix4x4 viewMatrix() const;
  /// Perspective projection for a viewport of `aspect` = width / height.
  QMatrix4x4 projectionMatrix(float aspect) const;

  /// Where world point `p` lands in a `viewport` of pixels (origin top left, y down). `inFront`
  /// (if given) is set to whether the point is in front of the eye.
  QPointF project(const QVector3D& p, const QSize& viewport, bool* inFront = nullptr) const;
  /// The ray from the eye through `pixel` of `viewport`.
  Ray rayThrough(const QPointF& pixel, const QSize& viewport) const;

  /// Mouse gestures: orbit by a drag of (dx, dy) pixels; pan so that the ground under the cursor
  /// moves with it (a drag of the viewport's height moves the target by the visible height at
  /// the target's distance); zoom by `steps` wheel notches (each 15 % closer).
  void orbit(float dxPixels, float dyPixels);
  void pan(float dxPixels, float dyPixels, const QSize& viewport);
  void zoom(float steps);

  /// A preset view of a scene of about `size` metres centred at `target`.
  void setPreset(Preset preset, const QVector3D& target, float size);

 private:
  QVector3D m_target{0.0f, 0.2f, 0.0f};
  float m_yaw = 35.0f;
  float m_pitch = 25.0f;
  float m_distance = 2.0f;
  float m_fovY = 45.0f;
  static constexpr float kNear = 0.02f;  // m
  static constexpr float kFar = 500.0f;  // m
};

}  // namespace leggen::ui

// The orbit camera and picking, with values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "leggen/replay/scene_frame.h"
#include "viewport/camera.h"

namespace leggen::ui {
namespace {

constexpr float kTol = 1e-4f;

void expectNear(const QVector3D& a, const QVector3D& b) {
  EXPECT_NEAR(a.x(), b.x(), kTol);
  EXPECT_NEAR(a.y(), b.y(), kTol);
  EXPECT_NEAR(a.z(), b.z(), kTol);
}

TEST(OrbitCameraTest, EyeSitsOnTheOrbitSphere) {
  OrbitCamera c;
  c.setTarget({1.0f, 0.5f, 0.0f});
  // Yaw 0, pitch 0: on the robot's right side (+z), looking along −z, with +x to the right.
  c.setView(0.0f, 0.0f, 2.0f);
  expectNear(c.eye(), {1.0f, 0.5f, 2.0f});
  expectNear(c.forward(), {0, 0, -1});
  expectNear(c.right(), {1, 0, 0});
  expectNear(c.up(), {0, 1, 0});
  // Yaw 90°: in front of the robot (+x), looking back along −x.
  c.setView(90.0f, 0.0f, 2.0f);
  expectNear(c.eye(), {3.0f, 0.5f, 0.0f});
  // Pitch 30° at yaw 0: eye = target + 2·(0, sin 30°, cos 30°) = (1, 1.5, 1.7321).
  c.setView(0.0f, 30.0f, 2.0f);
  expectNear(c.eye(), {1.0f, 1.5f, 1.7320508f});
  // Pitch and distance are clamped.
  c.setView(0.0f, 120.0f, 1000.0f);
  EXPECT_EQ(c.pitch(), OrbitCamera::kMaxPitch);
  EXPECT_EQ(c.distance(), OrbitCamera::kMaxDistance);
}

TEST(OrbitCameraTest, ProjectsPointsWhereTheLensPutsThem) {
  // Field of view 90°: at depth d the view is 2d high. Viewport 200 × 100 (aspect 2).
  OrbitCamera c;
  c.setFieldOfView(90.0f);
  c.setTarget({0, 0, 0});
  c.setView(0.0f, 0.0f, 2.0f);
  const QSize vp(200, 100);
  bool inFront = false;
  QPointF p = c.project({0, 0, 0}, vp, &inFront);
  EXPECT_TRUE(inFront);
  EXPECT_NEAR(p.x(), 100.0, 1e-3);  // the target is the centre
  EXPECT_NEAR(p.y(), 50.0, 1e-3);
  // x = 1 m at depth 2: ndc x = 1 / (2 · tan45° · 2) = 0.25 → 100 · 1.25 = 125 px.
  p = c.project({1, 0, 0}, vp);
  EXPECT_NEAR(p.x(), 125.0, 1e-3);
  EXPECT_NEAR(p.y(), 50.0, 1e-3);
  // y = 0.5 m up: ndc y = 0.5 / 2 = 0.25 → 50 · (1 − 0.25) = 37.5 px (screen y grows down).
  p = c.project({0, 0.5f, 0}, vp);
  EXPECT_NEAR(p.y(), 37.5, 1e-3);
  // Behind the eye.
  c.project({0, 0, 5}, vp, &inFront);
  EXPECT_FALSE(inFront);
}

TEST(OrbitCameraTest, ProjectionAgreesWithTheMatricesOpenGlUses) {
  OrbitCamera c;
  c.setTarget({0.3f, 0.2f, -0.1f});
  c.setView(37.0f, 22.0f, 1.7f);
  const QSize vp(640, 480);
  const QMatrix4x4 mvp = c.projectionMatrix(640.0f / 480.0f) * c.viewMatrix();
  for (const QVector3D& w :
       {QVector3D(0, 0, 0), QVector3D(0.5f, 0.1f, 0.2f), QVector3D(-0.4f, 0.3f, -0.6f)}) {
    const QVector3D ndc = mvp.map(w);  // perspective divide included
    const QPointF p = c.project(w, vp);
    EXPECT_NEAR(p.x(), 0.5 * 640 * (1 + ndc.x()), 1e-2);
    EXPECT_NEAR(p.y(), 0.5 * 480 * (1 - ndc.y()), 1e-2);
  }
}

TEST(OrbitCameraTest, RayThroughAProjectedPointPassesThroughIt) {
  OrbitCamera c;
  c.setView(-60.0f, 40.0f, 3.0f);
  const QSize vp(300, 200);
  const QVector3D w(0.4f, 0.1f, 0.25f);
  const Ray r = c.rayThrough(c.project(w, vp), vp);
  expectNear(r.origin, c.eye());
  const QVector3D toPoint = (w - r.origin).normalized();
  expectNear(r.direction, toPoint);
}

TEST(OrbitCameraTest, MouseGesturesMoveTheViewByTheirAmounts) {
  OrbitCamera c;
  c.setView(10.0f, 20.0f, 2.0f);
  c.orbit(100.0f, 25.0f);  // 0.4°/px: yaw −40°, pitch +10°
  EXPECT_NEAR(c.yaw(), -30.0f, kTol);
  EXPECT_NEAR(c.pitch(), 30.0f, kTol);
  c.zoom(2.0f);  // 0.85² closer
  EXPECT_NEAR(c.distance(), 2.0f * 0.7225f, kTol);
  // Pan: a drag of the whole viewport height moves the target by the visible height at its
  // distance, 2·d·tan(fov/2), against the drag.
  OrbitCamera p;
  p.setTarget({0, 0, 0});
  p.setView(0.0f, 0.0f, 2.0f);
  p.setFieldOfView(90.0f);
  p.pan(100.0f, 0.0f, QSize(100, 100));  // right by one viewport height: visible height 4 m
  expectNear(p.target(), {-4.0f, 0, 0});
}

TEST(OrbitCameraTest, PresetsLookFromTheirSides) {
  OrbitCamera c;
  c.setPreset(OrbitCamera::Preset::Side, {2, 0.2f, 0}, 1.0f);
  EXPECT_NEAR(c.eye().x(), 2.0f, kTol);  // straight from the side, +x to the right
  EXPECT_GT(c.eye().z(), 1.0f);
  c.setPreset(OrbitCamera::Preset::Top, {0, 0, 0}, 1.0f);
  EXPECT_GT(c.eye().y(), 0.99f * c.distance());
  c.setPreset(OrbitCamera::Preset::ThreeQuarter, {0, 0, 0}, 1.0f);
  EXPECT_GT(c.eye().x(), 0.0f);
  EXPECT_GT(c.eye().y(), 0.0f);
  EXPECT_GT(c.eye().z(), 0.0f);
}

TEST(PickPartTest, HitsTheNearestBoxItsRayCrosses) {
  const std::vector<RobotPart> parts{{"near", PartKind::Body, -1, {1.0, 1.0, 1.0}},
                                     {"far", PartKind::Paw, 0, {1.0, 1.0, 1.0}}};
  const std::vector<PartPose> poses{{{0, 0, 0}, {1, 0, 0, 0}}, {{0, 0, -3}, {1, 0, 0, 0}}};
  double t = 0;
  // From z = 5 along −z: enters the near box at z = 0.5, t = 4.5.
  EXPECT_EQ(pickPart(parts, poses, {0, 0, 5}, {0, 0, -1}, &t), 0);
  EXPECT_NEAR(t, 4.5, 1e-12);
  // Offset 0.6 m in x: misses both axis-aligned unit boxes (half width 0.5)...
  EXPECT_EQ(pickPart(parts, poses, {0.6, 0, 5}, {0, 0, -1}), -1);
  // ...but hits the far one turned 45° about y (its half diagonal is 0.707 m).
  const double s = std::sqrt(0.5);
  const std::vector<PartPose> turned{{{0, 0, 0}, {1, 0, 0, 0}},
                                     {{0, 0, -3}, {std::cos(M_PI / 8), 0, std::sin(M_PI / 8), 0}}};
  EXPECT_EQ(pickPart(parts, turned, {0.6, 0, 5}, {0, 0, -1}, &t), 1);
  // Seen from above it is a diamond |x| + |z + 3| = √0.5: at x = 0.6 the ray enters at
  // z = −3 + (√0.5 − 0.6).
  EXPECT_NEAR(t, 5.0 - (-3.0 + (s - 0.6)), 1e-9);
  EXPECT_EQ(describePart(parts[0]), "near: 1.000 \u00d7 1.000 \u00d7 1.000 m");
}

}  // namespace
}  // namespace leggen::ui

// The 3D viewport: draws a SceneView with SceneRenderer and lets the mouse move the OrbitCamera —
// left drag orbits, right or middle drag (or Shift + left) pans, the wheel zooms; hovering a part
// shows its name and size. The camera can follow the robot's body.
//
// The OpenGL drawing happens in a QOpenGLWindow of its own inside this widget (a window
// container), not in a QOpenGLWidget: a QOpenGLWidget makes Qt compose the whole main window with
// OpenGL on every frame, which on a software renderer (llvmpipe) cost the walk workers about a
// third of their throughput during a live run (measured; see docs/viewport.md).
//
// Needs a real OpenGL context: under QT_QPA_PLATFORM=offscreen OpenGL windows crash, so callers
// check openGlProblem() first and show a message instead (ViewportPanel does).
#pragma once

#include <QImage>
#include <QRegion>
#include <QStringList>
#include <QWidget>

#include <memory>

#include "viewport/camera.h"
#include "viewport/scene_renderer.h"

namespace leggen::ui {

class ViewportGlWindow;

class ViewportWidget : public QWidget {
  Q_OBJECT

 public:
  explicit ViewportWidget(QWidget* parent = nullptr);
  ~ViewportWidget() override;

  /// Why OpenGL 3.3 cannot be used in this process (empty: it can): the offscreen platform, or a
  /// context that cannot be created. Checked once, then cached.
  static QString openGlProblem();
  /// The surface format asked for: 3.3 core, depth, 4× multisampling (none in the window on a
  /// software renderer, `interactive`; see the .cpp).
  static QSurfaceFormat surfaceFormat(bool interactive = false);
  /// The OpenGL renderer's name (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"); empty without OpenGL.
  static QString openGlRenderer();
  static bool softwareRenderer();

  /// What to draw: the parts, their frame, the trails (per leg, oldest first), the readout.
  void setRobot(std::vector<RobotPart> parts);
  void setFrame(const SceneFrame& frame);
  void setTrails(std::vector<std::vector<std::array<double, 3>>> trails);
  /// Designs drawn translucent around the robot, with a legend (none: empty).
  void setGhosts(std::vector<GhostRobot> ghosts);
  void setHud(const QStringList& lines);
  void setShowDistance(bool on);
  void setShowContacts(bool on);
  void setShowTrails(bool on);
  /// The ground to draw: a world's terrain, or null for the flat plane.
  void setTerrain(std::shared_ptr<const Terrain> terrain);
  const Terrain* terrain() const { return m_terrain.get(); }
  bool showContacts() const { return m_view.showContacts; }
  bool showTrails() const { return m_view.showTrails; }

  OrbitCamera& camera() { return m_camera; }
  const OrbitCamera& camera() const { return m_camera; }
  /// Keeps the camera's target over the body (x and z) as the robot walks.
  void setFollow(bool on);
  bool follow() const { return m_follow; }
  /// Back to the three-quarter view of the robot where it stands now.
  void resetView();
  void setPreset(OrbitCamera::Preset preset);

  /// The scene as the renderer sees it (for the offscreen video renderer).
  const SceneView& view() const { return m_view; }
  /// Frames painted since the widget was made (to measure the frame rate).
  qint64 framesPainted() const { return m_framesPainted; }
  /// The renderer's problem, if initialising it failed (shaders).
  QString renderError() const;
  /// The picture of the current state, labels included (the OpenGL framebuffer); device pixels.
  QImage grabFramebuffer();
  /// The OpenGL window inside (mouse events for tests go there).
  QWindow* glWindow();
  /// The surface format the window got.
  QSurfaceFormat format() const;

 signals:
  void partHovered(const QString& description);

 private:
  friend class ViewportGlWindow;
  void initializeGl();
  void paintGl(const QSize& pixels, qreal dpr);
  void mousePressed(QMouseEvent* event);
  void mouseMoved(QMouseEvent* event);
  void wheelTurned(QWheelEvent* event);
  void left();
  void refresh();
  void updateFollow();
  void updateHover(const QPointF& pos);
  float sceneSize() const;

  SceneRenderer m_renderer;
  OrbitCamera m_camera;
  std::vector<RobotPart> m_parts;
  SceneFrame m_frame;
  std::vector<std::vector<std::array<double, 3>>> m_trails;
  std::vector<GhostRobot> m_ghosts;
  SceneView m_view;
  std::shared_ptr<const Terrain> m_terrain;
  bool m_follow = false;
  QPoint m_lastMouse;
  bool m_panning = false;
  qint64 m_framesPainted = 0;
  QImage m_labels;                       // the labels over the picture, kept between frames
  QRegion m_labelRegion;                 // where m_labels holds them (device pixels)
  ViewportGlWindow* m_window = nullptr;  // owned by the container
};

}  // namespace leggen::ui

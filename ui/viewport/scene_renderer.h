// Draws a robot scene with OpenGL 3.3 core (Mesa's llvmpipe offers it): the parts as shaded boxes
// with soft shadows, the ground with a grid and metre marks, the start line, the walking direction,
// the distance walked, contact markers and foot trails. Shared by the window's viewport
// (an OpenGL window) and the offscreen video renderer, so frames look the same in both.
//
// Thread and context rules: every call needs the OpenGL context that initialize() ran in to be
// current; release() frees the GPU objects (call it with the context current, before the context
// goes away).
#pragma once

#include <QColor>
#include <QImage>
#include <QOpenGLBuffer>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QRect>
#include <QRegion>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QVector>

#include <array>
#include <initializer_list>
#include <memory>
#include <optional>
#include <vector>

#include "leggen/replay/scene_frame.h"
#include "leggen/sim/terrain.h"
#include "viewport/camera.h"
#include "viewport/design_ghosts.h"

class QPainter;

namespace leggen::ui {

/// Everything one picture shows.
struct SceneView {
  const std::vector<RobotPart>* parts = nullptr;
  const SceneFrame* frame = nullptr;
  /// Per leg: endpoint positions of the recent past, oldest first (m); empty for none.
  const std::vector<std::vector<std::array<double, 3>>>* trails = nullptr;
  bool showContacts = true;
  bool showTrails = true;
  bool showDistance = true;  ///< the distance line and its label (off in the design preview)
  int hoveredPart = -1;      ///< drawn highlighted
  QStringList hud;           ///< lines of text drawn in the top left corner (readout)
  /// The ground walked on, when it is not flat ground (a slope, rough ground, steps, obstacles,
  /// friction patches: leggen/sim/terrain.h); null: the flat plane.
  const Terrain* terrain = nullptr;
  /// Other designs drawn translucent around the robot (the design preview of a co-designed
  /// robot: its smallest and largest designs), with a legend; null or empty: none.
  const std::vector<GhostRobot>* ghosts = nullptr;
};

/// The colours of the parts (tests look for them in the picture).
QColor partColor(PartKind kind);

class SceneRenderer {
 public:
  SceneRenderer() = default;
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Compiles the shaders and builds the buffers. Returns false (with the reason in error())
  /// when the context cannot run them.
  bool initialize();
  bool initialized() const { return m_ready; }
  QString error() const { return m_error; }
  void release();

  /// Draws `view` into the currently bound framebuffer of `pixels` size.
  void render(const SceneView& view, const OrbitCamera& camera, const QSize& pixels);
  /// Blends the region `shown` of `overlay` (premultiplied RGBA8888, the framebuffer's size, in
  /// its pixels) over the picture: the labels, painted by the raster engine, on an OpenGL view.
  /// Of the image, only the region `changed` since the last call is uploaded (all of it when its
  /// size changes).
  void drawOverlay(const QImage& overlay, const QRegion& changed, const QRegion& shown);
  /// Draws the labels (metre marks, start, distance walked, readout) with `painter` over a
  /// picture of `size` logical pixels rendered with `camera`; returns the boxes painted (logical
  /// pixels).
  static QVector<QRect> paintLabels(QPainter& painter, const SceneView& view, const OrbitCamera& camera,
                                    const QSize& size);

 private:
  // Creates `vao` over `vbo`: interleaved float attributes of `sizes` components, at locations
  // 0, 1, ... (the buffer's data comes later).
  void createVertexArray(QOpenGLVertexArrayObject& vao, QOpenGLBuffer& vbo, QOpenGLBuffer::UsagePattern usage,
                         std::initializer_list<int> sizes);
  void drawBox(const QMatrix4x4& viewProj, const QMatrix4x4& model, const QColor& color, bool lit);
  void drawLines(const QMatrix4x4& viewProj, const std::vector<float>& xyz, const QColor& color,
                 unsigned mode);
  // A ghost: its boxes filled faintly where nothing solid is in front, their edges in full tint
  // there and faint behind solid parts, so a design inside the robot still shows its outline.
  void drawGhost(const QMatrix4x4& viewProj, const GhostRobot& ghost);
  void drawGround(const QMatrix4x4& viewProj, double centreX, double centreZ);
  // The terrain: the ground (tilted for a slope, with its grid), the rough ground's surface,
  // friction patches, steps and obstacles.
  void drawTerrain(const QMatrix4x4& viewProj, const Terrain& terrain, double centreX, double centreZ);
  // The rough ground's triangles (position, normal) for `terrain`, built when its heights change.
  void uploadHeightfield(const Terrain& terrain);

  QOpenGLExtraFunctions m_gl;
  std::unique_ptr<QOpenGLShaderProgram> m_program;
  std::unique_ptr<QOpenGLShaderProgram> m_overlayProgram;
  QOpenGLVertexArrayObject m_quadVao;
  QOpenGLBuffer m_quadVbo{QOpenGLBuffer::VertexBuffer};
  unsigned m_overlayTexture = 0;
  QSize m_overlaySize;  // of the texture's image
  QOpenGLVertexArrayObject m_boxVao, m_lineVao;
  QOpenGLBuffer m_boxVbo{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer m_lineVbo{QOpenGLBuffer::VertexBuffer};
  QOpenGLVertexArrayObject m_surfaceVao;
  QOpenGLBuffer m_surfaceVbo{QOpenGLBuffer::VertexBuffer};
  std::optional<TerrainHeightfield> m_surfaceOf;  // the heightfield m_surfaceVbo holds
  int m_surfaceVertices = 0;
  bool m_ready = false;
  QString m_error;
};

}  // namespace leggen::ui

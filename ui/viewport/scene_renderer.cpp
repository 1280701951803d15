#include "viewport/scene_renderer.h"

#include <QFont>
#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>
#include <QPen>
#include <QQuaternion>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace leggen::ui {
namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
uniform mat4 uViewProj;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
out vec3 vNormal;
void main() {
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uViewProj * uModel * vec4(aPos, 1.0);
}
)";

// Soft light: a sky/ground hemisphere ambient plus one key light, wrapped so the shadow side
// keeps its shape.
const char* kFragmentShader = R"(#version 330 core
in vec3 vNormal;
uniform vec4 uColor;
uniform int uLit;
uniform vec3 uLightDir;
out vec4 fragColor;
void main() {
  if (uLit == 0) { fragColor = uColor; return; }
  vec3 n = normalize(vNormal);
  float hemi = 0.5 + 0.5 * n.y;
  float key = max(dot(n, uLightDir), 0.0);
  float wrap = 0.5 + 0.5 * dot(n, uLightDir);
  vec3 c = uColor.rgb * (0.30 + 0.22 * hemi + 0.40 * key + 0.12 * wrap);
  fragColor = vec4(min(c, vec3(1.0)), uColor.a);
}
)";

const char* kOverlayVertexShader = R"(#version 330 core
layout(location = 0) in vec2 aPos;  // normalised device coordinates
layout(location = 1) in vec2 aUv;   // texture coordinates, row 0 of the image at v = 0
out vec2 vUv;
void main() {
  vUv = aUv;
  gl_Position = vec4(aPos, 0.0, 1.0);
}
)";

const char* kOverlayFragmentShader = R"(#version 330 core
in vec2 vUv;
uniform sampler2D uImage;
out vec4 fragColor;
void main() { fragColor = texture(uImage, vUv); }
)";

// A unit cube centred at the origin: 6 faces × 2 triangles, position and normal per vertex.
std::vector<float> cubeVertices() {
  std::vector<float> v;
  const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& f : n) {
    // Two axes spanning the face, with u × w = normal so the triangles wind counter-clockwise.
    const QVector3D nn(f[0], f[1], f[2]);
    const QVector3D u = std::abs(f[1]) > 0.5f ? QVector3D(0, 0, 1) : QVector3D(0, 1, 0);
    const QVector3D w = QVector3D::crossProduct(nn, u);
    const QVector3D c = 0.5f * nn;
    const QVector3D corners[4] = {c - 0.5f * u - 0.5f * w, c + 0.5f * u - 0.5f * w, c + 0.5f * u + 0.5f * w,
                                  c - 0.5f * u + 0.5f * w};
    for (int i : {0, 1, 2, 0, 2, 3})
      v.insert(v.end(), {corners[i].x(), corners[i].y(), corners[i].z(), nn.x(), nn.y(), nn.z()});
  }
  return v;
}

QMatrix4x4 partMatrix(const PartPose& pose, const Vec3& size) {
  QMatrix4x4 m;
  m.translate(static_cast<float>(pose.p_W[0]), static_cast<float>(pose.p_W[1]),
              static_cast<float>(pose.p_W[2]));
  m.rotate(QQuaternion(static_cast<float>(pose.q_W[0]), static_cast<float>(pose.q_W[1]),
                       static_cast<float>(pose.q_W[2]), static_cast<float>(pose.q_W[3])));
  m.scale(static_cast<float>(size[0]), static_cast<float>(size[1]), static_cast<float>(size[2]));
  return m;
}

// The 12 edges of the unit cube centred at the origin, as pairs of corners mapped by `m`.
std::vector<float> boxEdges(const QMatrix4x4& m) {
  std::vector<float> xyz;
  const auto corner = [&](int i) {
    return m.map(QVector3D(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f));
  };
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit))  // each edge once: from the corner without the bit to the one with it
        for (const QVector3D& p : {corner(i), corner(i | bit)}) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  return xyz;
}

QMatrix4x4 groundBox(double x, double z, double sizeX, double sizeZ, double lift, double yawDeg = 0.0) {
  QMatrix4x4 m;
  m.translate(static_cast<float>(x), static_cast<float>(lift), static_cast<float>(z));
  m.rotate(static_cast<float>(yawDeg), 0, 1, 0);
  m.scale(static_cast<float>(sizeX), 0.001f, static_cast<float>(sizeZ));
  return m;
}

// The robot's lateral half extent (for placing marks beside its track), m.
double halfWidth(const SceneView& view) {
  double w = 0.2;
  if (view.frame && view.parts)
    for (std::size_t i = 0; i < view.frame->parts.size() && i < view.parts->size(); ++i)
      w = std::max(w, std::abs(view.frame->parts[i].p_W[2] - view.frame->parts.front().p_W[2]) +
                          0.5 * (*view.parts)[i].size[2]);
  return w;
}

const QColor kGround(196, 202, 190);
const QColor kRough(176, 168, 150);
const QColor kObstacle(120, 96, 80);
const QColor kSlippery(90, 150, 220, 110);
const QColor kGridMinor(170, 177, 166);
const QColor kGridMajor(120, 128, 118);
const QColor kStart(40, 160, 80);
const QColor kDistance(240, 180, 20);
const QColor kArrow(30, 110, 120);
const QColor kContact(220, 30, 30);
const QColor kHover(255, 240, 120);
const QColor kTrails[] = {QColor(170, 60, 200), QColor(60, 170, 200), QColor(200, 120, 40),
                          QColor(90, 180, 70),  QColor(200, 60, 120), QColor(80, 90, 200)};

}  // namespace

QColor partColor(PartKind kind) {
  switch (kind) {
    case PartKind::Body: return QColor(236, 140, 50);
    case PartKind::Thigh: return QColor(60, 110, 190);
    case PartKind::Shin: return QColor(90, 150, 215);
    case PartKind::Paw: return QColor(55, 55, 65);
  }
  return Qt::gray;
}

bool SceneRenderer::initialize() {
  m_gl.initializeOpenGLFunctions();
  m_program = std::make_unique<QOpenGLShaderProgram>();
  if (!m_program->addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader) ||
      !m_program->addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader) || !m_program->link()) {
    m_error = QStringLiteral("OpenGL 3.3 shaders do not compile here: %1").arg(m_program->log());
    m_program.reset();
    return false;
  }
  // The unit cube (position, normal), and the lines (position, rewritten each draw).
  const std::vector<float> cube = cubeVertices();
  createVertexArray(m_boxVao, m_boxVbo, QOpenGLBuffer::StaticDraw, {3, 3});
  m_boxVbo.bind();
  m_boxVbo.allocate(cube.data(), static_cast<int>(cube.size() * sizeof(float)));
  createVertexArray(m_lineVao, m_lineVbo, QOpenGLBuffer::StreamDraw, {3});
  createVertexArray(m_surfaceVao, m_surfaceVbo, QOpenGLBuffer::StaticDraw, {3, 3});

  // The overlay: quads textured with the labels' image.
  m_overlayProgram = std::make_unique<QOpenGLShaderProgram>();
  if (!m_overlayProgram->addShaderFromSourceCode(QOpenGLShader::Vertex, kOverlayVertexShader) ||
      !m_overlayProgram->addShaderFromSourceCode(QOpenGLShader::Fragment, kOverlayFragmentShader) ||
      !m_overlayProgram->link()) {
    m_error = QStringLiteral("OpenGL 3.3 shaders do not compile here: %1").arg(m_overlayProgram->log());
    return false;
  }
  // One quad per label rectangle, written each frame (position and texture coordinates).
  createVertexArray(m_quadVao, m_quadVbo, QOpenGLBuffer::StreamDraw, {2, 2});
  m_gl.glGenTextures(1, &m_overlayTexture);
  m_gl.glBindTexture(GL_TEXTURE_2D, m_overlayTexture);
  m_gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  m_gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  m_gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  m_gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  m_gl.glBindTexture(GL_TEXTURE_2D, 0);
  m_ready = true;
  return true;
}

void SceneRenderer::createVertexArray(QOpenGLVertexArrayObject& vao, QOpenGLBuffer& vbo,
                                      QOpenGLBuffer::UsagePattern usage, std::initializer_list<int> sizes) {
  vao.create();
  vao.bind();
  vbo.create();
  vbo.setUsagePattern(usage);
  vbo.bind();
  int stride = 0;
  for (int n : sizes) stride += n;
  int location = 0, offset = 0;
  for (int n : sizes) {
    m_gl.glEnableVertexAttribArray(static_cast<unsigned>(location));
    m_gl.glVertexAttribPointer(
        static_cast<unsigned>(location++), n, GL_FLOAT, GL_FALSE, stride * static_cast<int>(sizeof(float)),
        reinterpret_cast<const void*>(static_cast<std::uintptr_t>(offset) * sizeof(float)));
    offset += n;
  }
  vao.release();
}

void SceneRenderer::drawOverlay(const QImage& overlay, const QRegion& changed, const QRegion& shown) {
  if (!m_ready || overlay.isNull()) return;
  Q_ASSERT(overlay.format() == QImage::Format_RGBA8888_Premultiplied);
  m_gl.glActiveTexture(GL_TEXTURE0);
  m_gl.glBindTexture(GL_TEXTURE_2D, m_overlayTexture);
  m_gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  if (overlay.size() != m_overlaySize) {  // a new size: the whole image
    m_gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, overlay.width(), overlay.height(), 0, GL_RGBA,
                      GL_UNSIGNED_BYTE, overlay.constBits());
    m_overlaySize = overlay.size();
  } else {  // only what changed since the last frame
    m_gl.glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<int>(overlay.bytesPerLine() / 4));
    for (const QRect& r : changed) {
      const QRect c = r.intersected(overlay.rect());
      if (c.isEmpty()) continue;
      m_gl.glTexSubImage2D(GL_TEXTURE_2D, 0, c.x(), c.y(), c.width(), c.height(), GL_RGBA, GL_UNSIGNED_BYTE,
                           overlay.constScanLine(c.y()) + 4 * c.x());
    }
    m_gl.glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  }
  // Blend only the rectangles that hold labels (premultiplied alpha; a region's rectangles do
  // not overlap, so no pixel is blended twice): a screen-filling quad would cost a software
  // renderer a pass over every pixel each frame.
  std::vector<float> v;
  const float w = static_cast<float>(overlay.width()), h = static_cast<float>(overlay.height());
  for (const QRect& r : shown) {
    const QRect c = r.intersected(overlay.rect());
    if (c.isEmpty()) continue;
    const float u0 = c.left() / w, u1 = (c.right() + 1) / w, t0 = c.top() / h, t1 = (c.bottom() + 1) / h;
    const float x0 = 2 * u0 - 1, x1 = 2 * u1 - 1, y0 = 1 - 2 * t0, y1 = 1 - 2 * t1;
    const auto vertex = [&v](float x, float y, float s, float t) { v.insert(v.end(), {x, y, s, t}); };
    vertex(x0, y1, u0, t1), vertex(x1, y1, u1, t1), vertex(x1, y0, u1, t0);  // two triangles
    vertex(x0, y1, u0, t1), vertex(x1, y0, u1, t0), vertex(x0, y0, u0, t0);
  }
  if (!v.empty()) {
    m_gl.glViewport(0, 0, overlay.width(), overlay.height());
    m_gl.glDisable(GL_DEPTH_TEST);
    m_gl.glEnable(GL_BLEND);
    m_gl.glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    m_overlayProgram->bind();
    m_overlayProgram->setUniformValue("uImage", 0);
    m_quadVao.bind();
    m_quadVbo.bind();
    m_quadVbo.allocate(v.data(), static_cast<int>(v.size() * sizeof(float)));
    m_gl.glDrawArrays(GL_TRIANGLES, 0, static_cast<int>(v.size() / 4));
    m_quadVao.release();
    m_overlayProgram->release();
    m_gl.glDisable(GL_BLEND);
  }
  m_gl.glBindTexture(GL_TEXTURE_2D, 0);
}

void SceneRenderer::release() {
  if (m_overlayTexture) m_gl.glDeleteTextures(1, &m_overlayTexture);
  m_overlayTexture = 0;
  m_overlaySize = QSize();
  m_quadVbo.destroy();
  m_quadVao.destroy();
  m_overlayProgram.reset();
  m_boxVbo.destroy();
  m_lineVbo.destroy();
  m_surfaceVbo.destroy();
  m_surfaceVao.destroy();
  m_surfaceOf.reset();
  m_surfaceVertices = 0;
  m_boxVao.destroy();
  m_lineVao.destroy();
  m_program.reset();
  m_ready = false;
}

void SceneRenderer::drawBox(const QMatrix4x4& viewProj, const QMatrix4x4& model, const QColor& color,
                            bool lit) {
  m_program->setUniformValue("uViewProj", viewProj);
  m_program->setUniformValue("uModel", model);
  m_program->setUniformValue("uNormalMatrix", model.normalMatrix());
  m_program->setUniformValue("uColor", color);
  m_program->setUniformValue("uLit", lit ? 1 : 0);
  m_boxVao.bind();
  m_gl.glDrawArrays(GL_TRIANGLES, 0, 36);
  m_boxVao.release();
}

void SceneRenderer::drawLines(const QMatrix4x4& viewProj, const std::vector<float>& xyz, const QColor& color,
                              unsigned mode) {
  if (xyz.size() < 6) return;
  m_program->setUniformValue("uViewProj", viewProj);
  m_program->setUniformValue("uModel", QMatrix4x4());
  m_program->setUniformValue("uColor", color);
  m_program->setUniformValue("uLit", 0);
  m_lineVao.bind();
  m_lineVbo.bind();
  m_lineVbo.allocate(xyz.data(), static_cast<int>(xyz.size() * sizeof(float)));
  m_gl.glDrawArrays(mode, 0, static_cast<int>(xyz.size() / 3));
  m_lineVao.release();
}

void SceneRenderer::drawGround(const QMatrix4x4& viewProj, double centreX, double centreZ) {
  // The ground plane, then a grid: lines every 0.25 m, every metre darker, around the view.
  drawBox(viewProj, groundBox(centreX, centreZ, 400.0, 400.0, -0.0005), kGround, true);
  constexpr int kHalf = 16;  // m of grid each way
  const double x0 = std::floor(centreX) - kHalf, z0 = std::floor(centreZ) - kHalf;
  std::vector<float> minor, major;
  for (int i = 0; i <= 8 * kHalf; ++i) {
    const double offset = 0.25 * i;
    std::vector<float>& out = i % 4 == 0 ? major : minor;
    const float x = static_cast<float>(x0 + offset), z = static_cast<float>(z0 + offset);
    const float lo = static_cast<float>(z0), hiZ = static_cast<float>(z0 + 2 * kHalf);
    const float loX = static_cast<float>(x0), hiX = static_cast<float>(x0 + 2 * kHalf);
    out.insert(out.end(), {x, 0.002f, lo, x, 0.002f, hiZ});
    out.insert(out.end(), {loX, 0.002f, z, hiX, 0.002f, z});
  }
  drawLines(viewProj, minor, kGridMinor, GL_LINES);
  drawLines(viewProj, major, kGridMajor, GL_LINES);
}

void SceneRenderer::uploadHeightfield(const Terrain& terrain) {
  m_surfaceOf = terrain.heightfield();
  m_surfaceVertices = 0;
  if (!terrain.heightfield()) return;
  const TerrainHeightfield& h = *terrain.heightfield();
  // Each cell as ODE splits it: two triangles divided by the diagonal (i + 1, k)–(i, k + 1).
  std::vector<float> v;
  v.reserve(static_cast<std::size_t>(h.nx - 1) * static_cast<std::size_t>(h.nz - 1) * 36);
  const auto point = [&](int i, int k) {
    return QVector3D(static_cast<float>(h.x0 + i * h.spacing),
                     static_cast<float>(h.heights[static_cast<std::size_t>(k) * h.nx + i]),
                     static_cast<float>(h.z0 + k * h.spacing));
  };
  const auto triangle = [&](const QVector3D& a, const QVector3D& b, const QVector3D& c) {
    QVector3D n = QVector3D::crossProduct(c - a, b - a).normalized();
    if (n.y() < 0) n = -n;
    for (const QVector3D& p : {a, b, c}) v.insert(v.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  };
  for (int k = 0; k + 1 < h.nz; ++k)
    for (int i = 0; i + 1 < h.nx; ++i) {
      triangle(point(i, k), point(i + 1, k), point(i, k + 1));
      triangle(point(i + 1, k), point(i + 1, k + 1), point(i, k + 1));
    }
  m_surfaceVbo.bind();
  m_surfaceVbo.allocate(v.data(), static_cast<int>(v.size() * sizeof(float)));
  m_surfaceVertices = static_cast<int>(v.size() / 6);
}

void SceneRenderer::drawTerrain(const QMatrix4x4& viewProj, const Terrain& terrain, double centreX,
                                double centreZ) {
  // The ground plane through the origin, turned about z onto the terrain's normal (a slope), and
  // its grid on it.
  const std::array<double, 3>& n = terrain.groundNormal();
  const float tilt = static_cast<float>(std::atan2(-n[0], n[1]) * 180.0 / M_PI);
  QMatrix4x4 plane;
  plane.rotate(tilt, 0, 0, 1);
  drawBox(viewProj, plane * groundBox(centreX, centreZ, 400.0, 400.0, -0.0005), kGround, true);
  // Lines every 0.5 m of the plane, around the view (snapped, so they do not slide with it).
  constexpr int kHalf = 16;
  const float u0 = std::floor(static_cast<float>(centreX)), w0 = std::floor(static_cast<float>(centreZ));
  std::vector<float> grid;
  for (int i = 0; i <= 4 * kHalf; ++i) {
    const float a = static_cast<float>(0.5 * i - kHalf);
    for (const QVector3D& p :
         {QVector3D(u0 + a, 0.002f, w0 - kHalf), QVector3D(u0 + a, 0.002f, w0 + kHalf),
          QVector3D(u0 - kHalf, 0.002f, w0 + a), QVector3D(u0 + kHalf, 0.002f, w0 + a)}) {
      const QVector3D q = plane.map(p);
      grid.insert(grid.end(), {q.x(), q.y(), q.z()});
    }
  }
  drawLines(viewProj, grid, kGridMinor, GL_LINES);
  // Friction patches: a tinted sheet on the ground plane.
  for (const FrictionRegion& r : terrain.frictionPatches()) {
    QMatrix4x4 sheet;
    sheet.rotate(tilt, 0, 0, 1);
    drawBox(viewProj,
            sheet * groundBox(0.5 * (r.x0 + r.x1) / std::cos(tilt * M_PI / 180.0), 0.5 * (r.z0 + r.z1),
                              (r.x1 - r.x0) / std::cos(tilt * M_PI / 180.0), r.z1 - r.z0, 0.0025),
            kSlippery, false);
  }
  // The rough ground's surface.
  // (Compared by value: a terrain made anew, even at the same address, gets its own mesh.)
  const auto& field = terrain.heightfield();
  const auto sameField = [](const TerrainHeightfield& a, const TerrainHeightfield& b) {
    return a.x0 == b.x0 && a.z0 == b.z0 && a.spacing == b.spacing && a.nx == b.nx && a.nz == b.nz &&
           a.heights == b.heights;
  };
  if (m_surfaceOf.has_value() != field.has_value() || (field && !sameField(*field, *m_surfaceOf)))
    uploadHeightfield(terrain);
  if (m_surfaceVertices > 0) {
    m_program->setUniformValue("uViewProj", viewProj);
    m_program->setUniformValue("uModel", QMatrix4x4());
    m_program->setUniformValue("uNormalMatrix", QMatrix4x4().normalMatrix());
    m_program->setUniformValue("uColor", kRough);
    m_program->setUniformValue("uLit", 1);
    m_surfaceVao.bind();
    m_gl.glDrawArrays(GL_TRIANGLES, 0, m_surfaceVertices);
    m_surfaceVao.release();
  }
  // Steps and obstacles: boxes, each turned about the vertical by its yaw.
  for (const TerrainBox& b : terrain.boxes()) {
    QMatrix4x4 m;
    m.translate(static_cast<float>(b.centre[0]), static_cast<float>(b.centre[1]),
                static_cast<float>(b.centre[2]));
    m.rotate(static_cast<float>(b.yaw * 180.0 / M_PI), 0, 1, 0);
    m.scale(static_cast<float>(b.size[0]), static_cast<float>(b.size[1]), static_cast<float>(b.size[2]));
    drawBox(viewProj, m, kObstacle, true);
  }
}

void SceneRenderer::render(const SceneView& view, const OrbitCamera& camera, const QSize& pixels) {
  // Whatever state others left (QPainter, Qt's compositor), clear everything this frame needs.
  m_gl.glViewport(0, 0, pixels.width(), pixels.height());
  m_gl.glDisable(GL_SCISSOR_TEST);
  m_gl.glDisable(GL_STENCIL_TEST);
  m_gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  m_gl.glDepthMask(GL_TRUE);
  m_gl.glClearColor(0.80f, 0.86f, 0.92f, 1.0f);
  m_gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!m_ready) return;
  m_gl.glEnable(GL_DEPTH_TEST);
  m_gl.glDepthFunc(GL_LEQUAL);
  m_gl.glDisable(GL_CULL_FACE);
  m_gl.glEnable(GL_BLEND);
  m_gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  m_program->bind();
  m_program->setUniformValue("uLightDir", QVector3D(0.35f, 1.0f, 0.55f).normalized());
  const QMatrix4x4 viewProj =
      camera.projectionMatrix(static_cast<float>(pixels.width()) / std::max(1, pixels.height())) *
      camera.viewMatrix();

  // Ground, grid, start line and the walking direction (an arrow beside the start, pointing +x).
  if (view.terrain)
    drawTerrain(viewProj, *view.terrain, camera.target().x(), camera.target().z());
  else
    drawGround(viewProj, camera.target().x(), camera.target().z());
  const double side = halfWidth(view) + 0.25;
  drawBox(viewProj, groundBox(0.0, 0.0, 0.025, 2.0 * side + 0.5, 0.003), kStart, false);
  const auto arrow = [&](double tipX, double z, double length) {
    drawBox(viewProj, groundBox(tipX - 0.5 * length, z, length, 0.03, 0.003), kArrow, false);
    // The head: two bars meeting at the tip (a yaw of θ turns +x towards −z).
    drawBox(viewProj, groundBox(tipX - 0.055, z - 0.035, 0.14, 0.03, 0.0031, -35.0), kArrow, false);
    drawBox(viewProj, groundBox(tipX - 0.055, z + 0.035, 0.14, 0.03, 0.0031, 35.0), kArrow, false);
  };
  arrow(-0.12, side, 0.40);

  if (view.frame && view.parts) {
    const SceneFrame& f = *view.frame;
    const std::size_t n = std::min(view.parts->size(), f.parts.size());
    // The distance walked: a line across the track at the body's x.
    if (view.showDistance && n > 0)
      drawBox(viewProj, groundBox(f.parts[0].p_W[0], f.parts[0].p_W[2], 0.02, 2.0 * side, 0.0035), kDistance,
              false);
    // The walking direction, on the ground just ahead of the body.
    if (n > 0) arrow(f.parts[0].p_W[0] + 0.5 * (*view.parts)[0].size[0] + 0.30, f.parts[0].p_W[2], 0.22);
    // Foot trails, then contact markers on the ground.
    if (view.showTrails && view.trails)
      for (std::size_t leg = 0; leg < view.trails->size(); ++leg) {
        std::vector<float> xyz;
        for (const auto& p : (*view.trails)[leg])
          xyz.insert(xyz.end(), {static_cast<float>(p[0]), static_cast<float>(std::max(p[1], 0.004)),
                                 static_cast<float>(p[2])});
        drawLines(viewProj, xyz, kTrails[leg % std::size(kTrails)], GL_LINE_STRIP);
      }
    if (view.showContacts)
      for (std::size_t leg = 0; leg < f.touching.size() && leg < f.p_WEndpoint.size(); ++leg)
        if (f.touching[leg]) {
          const auto& p = f.p_WEndpoint[leg];
          drawBox(viewProj, groundBox(p[0], p[2], 0.09, 0.09, 0.004, 45.0), kContact, false);
        }
    // Soft shadows: every part flattened straight down onto the ground.
    QMatrix4x4 flatten;
    flatten.translate(0.0f, 0.0015f, 0.0f);
    flatten.scale(1.0f, 0.0f, 1.0f);
    m_gl.glDepthMask(GL_FALSE);
    for (std::size_t i = 0; i < n; ++i)
      drawBox(viewProj, flatten * partMatrix(f.parts[i], (*view.parts)[i].size), QColor(0, 0, 0, 22), false);
    m_gl.glDepthMask(GL_TRUE);
    // The robot.
    for (std::size_t i = 0; i < n; ++i) {
      const RobotPart& part = (*view.parts)[i];
      drawBox(viewProj, partMatrix(f.parts[i], part.size),
              static_cast<int>(i) == view.hoveredPart ? kHover : partColor(part.kind), true);
    }
  }
  // The ghosts last, over the solid robot (see drawGhost).
  if (view.ghosts)
    for (const GhostRobot& ghost : *view.ghosts) drawGhost(viewProj, ghost);
  m_program->release();
  m_gl.glDisable(GL_BLEND);
  m_gl.glDisable(GL_DEPTH_TEST);
}

void SceneRenderer::drawGhost(const QMatrix4x4& viewProj, const GhostRobot& ghost) {
  const std::size_t n = std::min(ghost.parts.size(), ghost.frame.parts.size());
  // Fills: tested against the depth of what is drawn, never written, so a ghost is faint where it
  // stands out of the robot and hides nothing of it.
  QColor fill = ghost.tint;
  fill.setAlpha(48);
  m_gl.glDepthMask(GL_FALSE);
  for (std::size_t i = 0; i < n; ++i)
    drawBox(viewProj, partMatrix(ghost.frame.parts[i], ghost.parts[i].size), fill, true);
  // Edges: strong where nothing is in front of them, faint where the solid robot is (x-ray), so
  // a design inside the robot shows its outline without covering it.
  std::vector<float> edges;
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<float> e = boxEdges(partMatrix(ghost.frame.parts[i], ghost.parts[i].size));
    edges.insert(edges.end(), e.begin(), e.end());
  }
  QColor edge = ghost.tint;
  edge.setAlpha(230);
  drawLines(viewProj, edges, edge, GL_LINES);
  m_gl.glDepthFunc(GL_GREATER);
  edge.setAlpha(80);
  drawLines(viewProj, edges, edge, GL_LINES);
  m_gl.glDepthFunc(GL_LEQUAL);
  m_gl.glDepthMask(GL_TRUE);
}

QVector<QRect> SceneRenderer::paintLabels(QPainter& painter, const SceneView& view, const OrbitCamera& camera,
                                          const QSize& size) {
  QVector<QRect> boxes;
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  QFont font = painter.font();
  font.setPixelSize(std::max(11, size.height() / 45));
  painter.setFont(font);
  const double side = halfWidth(view) + 0.4;
  auto label = [&](const QVector3D& p, const QString& text, const QColor& color) {
    bool inFront = false;
    const QPointF at = camera.project(p, size, &inFront);
    if (!inFront || !QRectF(QPointF(0, 0), QSizeF(size)).contains(at)) return;
    QRectF box = painter.fontMetrics().boundingRect(text).adjusted(-3, -1, 3, 1).translated(at.toPoint());
    box.translate(-box.width() / 2, 0);
    painter.fillRect(box, QColor(255, 255, 255, 170));
    painter.setPen(color);
    painter.drawText(box, Qt::AlignCenter, text);
    boxes.push_back(box.toAlignedRect().adjusted(-1, -1, 1, 1));  // with the antialiased edge
  };
  // Metre marks along the track, on the near side.
  const int x0 = static_cast<int>(std::floor(camera.target().x())) - 12;
  for (int x = x0; x <= x0 + 24; ++x)
    if (x != 0)
      label(QVector3D(static_cast<float>(x), 0, static_cast<float>(side)), QStringLiteral("%1 m").arg(x),
            QColor(60, 66, 58));
  label(QVector3D(0, 0, static_cast<float>(side)), QStringLiteral("start → x"), kStart.darker(140));
  if (view.showDistance && view.frame && !view.frame->parts.empty()) {
    const auto& p = view.frame->parts.front().p_W;
    label(QVector3D(static_cast<float>(p[0]), 0, static_cast<float>(-side)),
          QStringLiteral("D %1 m").arg(view.frame->figures.distance, 0, 'f', 2), QColor(150, 100, 0));
  }
  // The ghosts' legend, in the bottom left corner: a swatch of each tint and what it is.
  if (view.ghosts && !view.ghosts->empty()) {
    const QFontMetrics metrics = painter.fontMetrics();
    QStringList names{QStringLiteral("solid: the robot as written")};
    for (const GhostRobot& g : *view.ghosts) names << g.label;
    int width = 0;
    for (const QString& name : names) width = std::max(width, metrics.horizontalAdvance(name));
    const int line = metrics.height(), swatch = metrics.ascent();
    const QRect box(8, size.height() - 8 - (line * static_cast<int>(names.size()) + 10), width + swatch + 22,
                    line * static_cast<int>(names.size()) + 10);
    painter.fillRect(box, QColor(255, 255, 255, 200));
    for (int i = 0; i < names.size(); ++i) {
      const int top = box.top() + 5 + i * line;
      const QRect square(box.left() + 8, top + (line - swatch) / 2, swatch, swatch);
      if (i == 0) {
        painter.fillRect(square, partColor(PartKind::Body));
      } else {
        QColor fill = (*view.ghosts)[static_cast<std::size_t>(i - 1)].tint;
        painter.setPen(QPen(fill, 2));
        fill.setAlpha(70);
        painter.setBrush(fill);
        painter.drawRect(square.adjusted(1, 1, -1, -1));
        painter.setBrush(Qt::NoBrush);
      }
      painter.setPen(QColor(30, 36, 42));
      painter.drawText(QPoint(square.right() + 7, top + metrics.ascent()), names[i]);
    }
    boxes.push_back(box.adjusted(-1, -1, 1, 1));
  }
  // The readout.
  if (!view.hud.isEmpty()) {
    const QFontMetrics metrics = painter.fontMetrics();
    const int lineHeight = metrics.height();
    // Lines wider than the view end in "…" (the bar under the view has the whole readout).
    const int room = std::max(40, size.width() - 32);
    QStringList lines;
    int width = 0;
    for (const QString& line : view.hud) {
      lines << metrics.elidedText(line, Qt::ElideRight, room);
      width = std::max(width, metrics.horizontalAdvance(lines.back()));
    }
    const QRect box(8, 8, width + 16, lineHeight * static_cast<int>(lines.size()) + 10);  // holds every line
    painter.fillRect(box, QColor(20, 28, 36, 170));
    painter.setPen(QColor(235, 240, 245));
    for (int i = 0; i < lines.size(); ++i)
      painter.drawText(QPoint(box.left() + 8, box.top() + 5 + metrics.ascent() + i * lineHeight), lines[i]);
    boxes.push_back(box.adjusted(-1, -1, 1, 1));
  }
  return boxes;
}

}  // namespace leggen::ui

// The viewport with real OpenGL (Mesa llvmpipe under Xvfb; run by CTest through xvfb-run): the
// robot's pixels appear where the camera model projects its body, and move with the camera; the
// offscreen renderer draws the same; the window's viewport follows the robot document; replays
// and exports from the window. With LEGGEN_SCREENSHOT_DIR set it writes the README screenshot;
// with LEGGEN_MEASURE_FPS set it measures the viewport's frame rate during a live run.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "leggen/control/genome_file.h"
#include "leggen/replay/replay_source.h"
#include "leggen/robot/robot_model.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/evolution_run.h"
#include "leggen/sim/terrain.h"
#include "test_support.h"
#include "tiny_run.h"
#include "viewport/offscreen_renderer.h"
#include "viewport/replay_bar.h"
#include "viewport/scene_renderer.h"
#include "viewport/video_export.h"
#include "viewport/viewport_panel.h"
#include "viewport/viewport_widget.h"
#include "workbench/charts_panel.h"
#include "workbench/evolution_panel.h"
#include "workbench/main_window.h"

namespace leggen::ui {
namespace {

using ::testing::HasSubstr;

const std::string kTrot = testing::repoPath("docs/results/tetra_l3j_angles_seed1/ga/champion.json");

// The body's orange, whatever its shading: the light scales all three channels alike, so the
// ratios stay (236, 140, 50); the ground (r < g), sky (r < b) and legs (blue) fail this.
bool isBodyColour(QRgb c) { return qRed(c) > 60 && qRed(c) > 1.3 * qGreen(c) && qGreen(c) > 1.5 * qBlue(c); }

// The lit ground (196, 202, 190) or its grid lines: greener than red, and light.
bool isGroundColour(QRgb c) { return qGreen(c) > qRed(c) && qGreen(c) > 100; }

// Body-coloured pixels within 2 px of `p`, of the 25 there.
int bodyPixelsAround(const QImage& image, const QPointF& p) {
  int n = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const QPoint q(static_cast<int>(p.x()) + dx, static_cast<int>(p.y()) + dy);
      if (image.rect().contains(q) && isBodyColour(image.pixel(q))) ++n;
    }
  return n;
}

QVector3D bodyCentre(const SceneFrame& f) {
  return QVector3D(static_cast<float>(f.parts[0].p_W[0]), static_cast<float>(f.parts[0].p_W[1]),
                   static_cast<float>(f.parts[0].p_W[2]));
}

struct TetraAtRest {
  RobotModel model = loadRobot(testing::repoPath("robots/tetra_l3j.json"));
  std::vector<RobotPart> parts = robotParts(model);
  SceneFrame frame = restFrame(model);

  // Shows the robot in `w`, `size` pixels; false if the window never appears.
  bool showIn(ViewportWidget& w, QSize size) const {
    w.resize(size);
    w.setRobot(parts);
    w.setFrame(frame);
    w.show();
    return QTest::qWaitForWindowExposed(&w);
  }
};

TEST(ViewportGlTest, BodyPixelsAppearWhereTheCameraProjectsTheBodyAndMoveWithIt) {
  ASSERT_EQ(ViewportWidget::openGlProblem(), QString()) << "no OpenGL under this X server";
  TetraAtRest robot;
  ViewportWidget w;
  w.camera().setTarget({0.0f, 0.1f, 0.0f});
  w.camera().setView(30.0f, 55.0f, 1.4f);
  ASSERT_TRUE(robot.showIn(w, {480, 360}));
  EXPECT_EQ(w.renderError(), QString());

  // Where the camera model puts the body centre (its top face is in front of it, and the body is
  // a convex box, so that pixel shows the body).
  const QVector3D body = bodyCentre(robot.frame);
  QImage image = w.grabFramebuffer();
  ASSERT_EQ(image.size(), QSize(480, 360));
  const QPointF p1 = w.camera().project(body, image.size());
  EXPECT_EQ(bodyPixelsAround(image, p1), 25) << "at " << p1.x() << ", " << p1.y();
  EXPECT_EQ(bodyPixelsAround(image, {10, 10}), 0);    // the sky
  EXPECT_EQ(bodyPixelsAround(image, {240, 350}), 0);  // the ground in front

  // Move the target 0.35 m forward (+x): the body moves left on screen, by what the model says.
  w.camera().setTarget({0.35f, 0.1f, 0.0f});
  w.update();
  image = w.grabFramebuffer();
  const QPointF p2 = w.camera().project(body, image.size());
  EXPECT_LT(p2.x(), p1.x() - 40.0);
  EXPECT_EQ(bodyPixelsAround(image, p2), 25) << "at " << p2.x() << ", " << p2.y();
  EXPECT_EQ(bodyPixelsAround(image, p1), 0) << "the body left " << p1.x() << ", " << p1.y();
  EXPECT_TRUE(isGroundColour(image.pixel(240, 350))) << std::hex << image.pixel(240, 350);

  // Orbit to the front: again where the model says.
  w.camera().setTarget({0.0f, 0.1f, 0.0f});
  w.camera().setView(90.0f, 35.0f, 1.2f);
  w.update();
  image = w.grabFramebuffer();
  const QPointF p3 = w.camera().project(body, image.size());
  EXPECT_EQ(bodyPixelsAround(image, p3), 25) << "at " << p3.x() << ", " << p3.y();
  EXPECT_GT(w.framesPainted(), 0);

  // Hovering the body names it with its size; the ground names nothing.
  QString hovered;
  QObject::connect(&w, &ViewportWidget::partHovered, [&](const QString& text) { hovered = text; });
  QTest::mouseMove(w.glWindow(), p3.toPoint());
  EXPECT_EQ(hovered.toStdString(), "body: 0.450 \u00d7 0.150 \u00d7 0.250 m");  // robots/tetra_l3j.json
  EXPECT_EQ(w.view().hoveredPart, 0);
  QTest::mouseMove(w.glWindow(), QPoint(240, 350));
  EXPECT_EQ(hovered, QString());
  EXPECT_EQ(w.view().hoveredPart, -1);
}

// The labels are kept from frame to frame and only their boxes are redrawn: a frame drawn after
// the readout and the camera changed equals the same frame drawn by a fresh viewport.
TEST(ViewportGlTest, AFrameAfterChangesEqualsTheSameFrameDrawnFromScratch) {
  ASSERT_EQ(ViewportWidget::openGlProblem(), QString()) << "no OpenGL under this X server";
  TetraAtRest robot;
  ViewportWidget changed;
  ASSERT_TRUE(robot.showIn(changed, {480, 360}));
  changed.camera().setTarget({0.0f, 0.1f, 0.0f});
  changed.camera().setView(30.0f, 40.0f, 2.5f);
  changed.setHud({"a first readout, long enough to reach across", "its second line", "and a third"});
  const QImage first = changed.grabFramebuffer();
  changed.camera().setTarget({1.3f, 0.1f, 0.0f});  // the metre marks move
  changed.camera().setView(-20.0f, 35.0f, 3.0f);
  changed.setHud({"short"});
  const QImage after = changed.grabFramebuffer();

  ViewportWidget fresh;
  ASSERT_TRUE(robot.showIn(fresh, {480, 360}));
  fresh.camera().setTarget({1.3f, 0.1f, 0.0f});
  fresh.camera().setView(-20.0f, 35.0f, 3.0f);
  fresh.setHud({"short"});
  const QImage scratch = fresh.grabFramebuffer();
  ASSERT_EQ(after.size(), scratch.size());
  // Where the first readout's second line was (left, 2nd line), the pixels differ from the first frame.
  EXPECT_NE(first.copy(0, 0, 240, 60), after.copy(0, 0, 240, 60));
  int differing = 0;
  for (int y = 0; y < after.height(); ++y)
    for (int x = 0; x < after.width(); ++x) differing += after.pixel(x, y) != scratch.pixel(x, y);
  EXPECT_EQ(differing, 0);
}

// A readout line wider than the view ends in "…" inside it: the readout's box leaves the view's
// right edge as it is without a readout.
TEST(ViewportGlTest, AReadoutWiderThanTheViewStaysInsideIt) {
  ASSERT_EQ(ViewportWidget::openGlProblem(), QString()) << "no OpenGL under this X server";
  TetraAtRest robot;
  ViewportWidget w;
  ASSERT_TRUE(robot.showIn(w, {300, 240}));
  const QImage bare = w.grabFramebuffer();
  w.setHud({"a readout line far too long for a view of three hundred pixels, and longer still"});
  const QImage withHud = w.grabFramebuffer();
  const qreal dpr = w.glWindow()->devicePixelRatio();
  const int right = static_cast<int>(bare.width() - 4 * dpr), y = static_cast<int>(16 * dpr);
  EXPECT_EQ(withHud.pixel(right, y), bare.pixel(right, y));
  EXPECT_NE(withHud.pixel(static_cast<int>(12 * dpr), y),
            bare.pixel(static_cast<int>(12 * dpr), y));  // the box is there
}

// The overlay blends each pixel of its region once, where rectangles overlap too, with the
// premultiplied-alpha rule: out = label + (1 − α) × picture; outside the region it leaves the
// picture alone. On a plain framebuffer, read back.
TEST(ViewportGlTest, TheOverlayBlendsEachPixelOfItsRegionOnce) {
  ASSERT_EQ(ViewportWidget::openGlProblem(), QString()) << "no OpenGL under this X server";
  QOpenGLContext context;
  context.setFormat(ViewportWidget::surfaceFormat());
  QOffscreenSurface surface;
  surface.setFormat(context.format());
  surface.create();
  ASSERT_TRUE(context.create() && context.makeCurrent(&surface));
  {
    QOpenGLFramebufferObject fbo(QSize(64, 48));  // no multisampling: exact pixels
    ASSERT_TRUE(fbo.bind());
    SceneRenderer renderer;
    ASSERT_TRUE(renderer.initialize()) << renderer.error().toStdString();
    QOpenGLFunctions* gl = context.functions();
    gl->glClearColor(0.0f, 0.0f, 1.0f, 1.0f);  // blue picture
    gl->glClear(GL_COLOR_BUFFER_BIT);
    QImage labels(64, 48, QImage::Format_RGBA8888_Premultiplied);
    labels.fill(QColor(255, 0, 0, 128));  // half-transparent red everywhere
    const QRegion region = QRegion(4, 4, 20, 20) + QRegion(14, 14, 20, 20);  // overlapping at 14–23
    renderer.drawOverlay(labels, region, region);
    const QImage out = fbo.toImage();
    const QRgb once = out.pixel(6, 6), overlap = out.pixel(18, 18), outside = out.pixel(50, 40);
    EXPECT_EQ(once, overlap);
    EXPECT_NEAR(qRed(once), 128, 1);   // 128 + (1 − 128/255) × 0
    EXPECT_NEAR(qBlue(once), 127, 1);  // 0 + (1 − 128/255) × 255
    EXPECT_EQ(outside, qRgb(0, 0, 255));
    renderer.release();
    fbo.release();
  }
  context.doneCurrent();
}

TEST(ViewportGlTest, OffscreenFramesShowTheBodyWhereTheCameraProjectsIt) {
  TetraAtRest robot;
  OffscreenRenderer renderer;
  QString error;
  ASSERT_TRUE(renderer.create(QSize(320, 240), &error)) << error.toStdString();
  OrbitCamera camera;
  camera.setTarget({0.0f, 0.1f, 0.0f});
  camera.setView(-40.0f, 45.0f, 1.3f);
  SceneView view;
  view.parts = &robot.parts;
  view.frame = &robot.frame;
  const QImage image = renderer.render(view, camera);
  ASSERT_EQ(image.size(), QSize(320, 240));
  const QPointF p = camera.project(bodyCentre(robot.frame), image.size());
  EXPECT_EQ(bodyPixelsAround(image, p), 25) << "at " << p.x() << ", " << p.y();
  EXPECT_EQ(bodyPixelsAround(image, {5, 5}), 0);
}

// A world's terrain is drawn: an obstacle box where the camera projects it, in its own brown
// (r > g > b, which the ground fails), and rough ground's surface in its sand colour over its
// region; without the terrain the same pixels are the flat ground's.
TEST(ViewportGlTest, TheTerrainIsDrawnWhereTheCameraProjectsIt) {
  OffscreenRenderer renderer;
  QString error;
  ASSERT_TRUE(renderer.create(QSize(320, 240), &error)) << error.toStdString();
  OrbitCamera camera;
  camera.setTarget({1.0f, 0.0f, 0.0f});
  camera.setView(-40.0f, 45.0f, 2.0f);
  const auto brown = [](QRgb c) { return qRed(c) > qGreen(c) + 10 && qGreen(c) > qBlue(c) + 5; };

  WorldSpec withBox;
  FeatureSpec obstacle;
  obstacle.kind = FeatureKind::Obstacles;
  obstacle.boxes = {ObstacleBox{{1.0, 0.0}, {0.3, 0.2, 0.3}, 0.0}};
  withBox.features = {obstacle};
  checkWorld(withBox, "test");
  const Terrain boxTerrain(withBox);
  SceneView view;
  const QPointF top = camera.project(QVector3D(1.0f, 0.2f, 0.0f), QSize(320, 240));
  EXPECT_TRUE(isGroundColour(renderer.render(view, camera).pixel(top.toPoint())));
  view.terrain = &boxTerrain;
  EXPECT_TRUE(brown(renderer.render(view, camera).pixel(top.toPoint())));

  WorldSpec rough;
  rough.ground.kind = GroundKind::Rough;
  checkWorld(rough, "test");
  const Terrain roughTerrain(rough);
  view.terrain = &roughTerrain;
  renderer.render(view, camera);  // the renderer keeps its mesh per terrain
  // (Between the grid's lines, which lie every 0.5 m.)
  const QPointF onIt = camera.project(
      QVector3D(1.23f, static_cast<float>(roughTerrain.heightAt(1.23, 0.17)), 0.17f), QSize(320, 240));
  const QRgb sand = renderer.render(view, camera).pixel(onIt.toPoint());
  EXPECT_FALSE(isGroundColour(sand)) << qRed(sand) << " " << qGreen(sand) << " " << qBlue(sand);
  EXPECT_GT(qRed(sand), qBlue(sand));

  // For looking at (LEGGEN_SCREENSHOT_DIR=DIR): TetraL3J on each preset world.
  const QString dir = qEnvironmentVariable("LEGGEN_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  OffscreenRenderer big;
  ASSERT_TRUE(big.create(QSize(960, 600), &error));
  TetraAtRest robot;
  view.parts = &robot.parts;
  view.frame = &robot.frame;
  camera.setTarget({0.8f, 0.1f, 0.0f});
  camera.setView(-35.0f, 30.0f, 2.6f);
  for (const char* name : {"rough_1cm", "obstacles", "steps_2cm", "slope_up_5", "low_friction_patch"}) {
    const Terrain terrain(
        readWorldSpec(testing::repoPath(std::string("resources/worlds/") + name + ".json")));
    view.terrain = &terrain;
    big.render(view, camera).save(dir + "/terrain-" + name + ".png");
  }
}

TEST(ViewportGlTest, VideoFramesComeInTheRequestedNumberAndSize) {
  const ReplayRecording rec = recordReplay(championReplay(kTrot));
  QTemporaryDir tmp;
  VideoSettings s;
  s.output = tmp.filePath("frames");
  s.size = QSize(128, 96);
  s.fps = 8;
  s.end = 2.0;  // 0 to 2 s at 8/s: 17 frames
  const VideoResult r = exportVideo(rec, "trot", s);
  EXPECT_EQ(r.frames, 17);
  EXPECT_FALSE(r.encoded);
  EXPECT_EQ(QDir(tmp.filePath("frames")).entryList({"frame_*.png"}, QDir::Files).size(), 17);
  EXPECT_EQ(QImage(tmp.filePath("frames/frame_00016.png")).size(), QSize(128, 96));
  // The same folder again is refused: it is not empty now.
  EXPECT_THAT(testing::inputErrorOf([&] { exportVideo(rec, "trot", s); }), HasSubstr("is not empty"));
}

// A tiny run folder (tests/tiny_run.h).
std::string tinyRun() {
  return testing::makeTinyRunFolder(::testing::TempDir() + "/leggen_viewport_gl_run", 5);
}

TEST(ViewportGlTest, TheWindowPreviewsTheDesignReplaysRunsAndExports) {
  MainWindow window;
  window.setAskOnClose(false);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ViewportPanel* panel = window.viewportPanel();
  ASSERT_NE(panel->viewport(), nullptr) << panel->message().toStdString();
  ASSERT_EQ(window.centralWidget(), panel);

  // Design: the body's box is the document's, and follows an edit at once.
  const SceneView& view = panel->viewport()->view();
  ASSERT_FALSE(view.parts->empty());
  EXPECT_EQ((*view.parts)[0].size, window.document()->spec().body.size);
  RobotSpec wider = window.document()->spec();
  wider.body.size[2] = 0.31;
  window.document()->replaceSpec(wider, "wider");
  EXPECT_EQ((*view.parts)[0].size[2], 0.31);
  EXPECT_TRUE(panel->designMode());

  // Replay of an individual picked in the run (as a click in the scatter does), then the champion.
  const std::string dir = tinyRun();
  ASSERT_TRUE(window.openRunFolder(QString::fromStdString(dir))) << window.lastMessage().toStdString();
  emit window.chartsPanel()->walkSelected(0, 2);
  panel->waitForReplay();
  ASSERT_TRUE(panel->recording());
  EXPECT_EQ(panel->replayRequest()->index, 2);
  EXPECT_TRUE(panel->recording()->matchesRecorded);
  ASSERT_TRUE(window.replayChampion());
  panel->waitForReplay();
  const ChampionFile champion = readChampionFile(dir + "/champion.json");
  EXPECT_EQ(panel->replayRequest()->index, static_cast<int>(champion.index));
  EXPECT_TRUE(panel->recording()->matchesRecorded);
  panel->player()->pause();
  panel->player()->seek(1.0);
  EXPECT_NEAR(view.frame->time, 1.0, 1e-9);  // the viewport shows the player's frame

  // Export the best gait: the genome file reads back to the champion's genes; the CSV has a row
  // per control period (2 s / 0.01 s) under its header.
  QTemporaryDir tmp;
  ASSERT_TRUE(window.exportBestGait(tmp.filePath("best.json"))) << window.lastMessage().toStdString();
  const GenomeFile genome = readGenomeFile(tmp.filePath("best.json").toStdString());
  ASSERT_EQ(genome.genes.size(), champion.genes.size());
  for (std::size_t i = 0; i < champion.genes.size(); ++i)
    EXPECT_EQ(genome.genes[i].second, champion.genes[i]);
  std::ifstream csv(tmp.filePath("best.csv").toStdString());
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 201);
  // And the joint schedule for a real robot beside them: a point per row.
  std::ifstream schedule(tmp.filePath("best.joint_trajectory.json").toStdString());
  EXPECT_EQ(nlohmann::json::parse(schedule)["points"].size(), 200u);

  // File → Export robot: the Robot panel's robot in each format, by the file's ending.
  ASSERT_TRUE(window.exportRobot(tmp.filePath("robot.urdf"), RobotFormat::Urdf))
      << window.lastMessage().toStdString();
  EXPECT_NE(testing::readFile(tmp.filePath("robot.urdf").toStdString()).find("<robot name=\""),
            std::string::npos);
  ASSERT_TRUE(window.exportRobot(tmp.filePath("robot.xml"), RobotFormat::Mjcf));
  EXPECT_NE(testing::readFile(tmp.filePath("robot.xml").toStdString()).find("<mujoco model="),
            std::string::npos);
  EXPECT_TRUE(window.lastMessage().contains("as MJCF"));

  // Export a video of the replay (PNG frames: as if ffmpeg were missing).
  qputenv("LEGGEN_FFMPEG", "");
  VideoSettings video;
  video.output = tmp.filePath("walk.mp4");
  video.size = QSize(160, 120);
  video.fps = 10;
  ASSERT_TRUE(window.exportVideo(video)) << window.lastMessage().toStdString();
  qunsetenv("LEGGEN_FFMPEG");
  EXPECT_EQ(QDir(tmp.filePath("walk_frames")).entryList({"*.png"}, QDir::Files).size(), 21);
  // A part of the walk: 0.5 s to 1.5 s at 10 frames/s is floor(1.0 × 10) + 1 frames, and the
  // message names the walk and the range.
  video.output = tmp.filePath("part");
  video.start = 0.5;
  video.end = 1.5;
  qputenv("LEGGEN_FFMPEG", "");
  ASSERT_TRUE(window.exportVideo(video)) << window.lastMessage().toStdString();
  qunsetenv("LEGGEN_FFMPEG");
  EXPECT_EQ(QDir(tmp.filePath("part")).entryList({"*.png"}, QDir::Files).size(), 11);
  EXPECT_THAT(window.lastMessage().toStdString(),
              ::testing::HasSubstr("frames of " + panel->replayRequest()->label + " (0.50 to 1.50 s)"));

  // The viewport as an image: the PNG holds exactly the view's pixels; a folder that does not
  // exist is refused and leaves nothing.
  ASSERT_TRUE(window.saveViewportImage(tmp.filePath("view.png"))) << window.lastMessage().toStdString();
  const QImage saved(tmp.filePath("view.png"));
  const QImage shown = panel->viewport()->grabFramebuffer();
  ASSERT_FALSE(saved.isNull());
  EXPECT_EQ(saved.size(), shown.size());
  EXPECT_EQ(saved.convertToFormat(QImage::Format_RGB32), shown.convertToFormat(QImage::Format_RGB32));
  EXPECT_FALSE(window.saveViewportImage(tmp.filePath("no/such/view.png")));
  EXPECT_FALSE(QFileInfo::exists(tmp.filePath("no/such/view.png")));

  // Editing the robot goes back to the design preview.
  window.document()->replaceSpec(wider, "again");
  EXPECT_TRUE(panel->designMode());
}

// The world chosen in the Evolution panel is drawn under the design preview: the first of the
// 2 cm steps (x 0.5 to 0.8 m, 10 m wide) is brown where the viewport's camera projects its top,
// where the flat ground's green was before; the robot stands at the walk's start on it.
TEST(ViewportGlTest, TheDesignPreviewStandsOnTheChosenWorld) {
  MainWindow window;
  window.setAskOnClose(false);
  window.resize(1280, 800);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ViewportPanel* panel = window.viewportPanel();
  ViewportWidget* viewport = panel->viewport();
  ASSERT_NE(viewport, nullptr) << panel->message().toStdString();
  auto* box = window.evolutionPanel()->findChild<QComboBox*>("world");
  ASSERT_NE(box, nullptr);
  const auto choose = [&](const QString& text) {
    const int i = box->findText(text);
    ASSERT_GE(i, 0) << text.toStdString();
    box->setCurrentIndex(i);
    emit box->activated(i);
  };
  const auto shown = [&] {
    viewport->camera().setTarget({0.5f, 0.1f, 0.0f});
    viewport->camera().setView(-30.0f, 35.0f, 2.2f);
    viewport->update();
    return viewport->grabFramebuffer();
  };
  const auto brown = [](QRgb c) { return qRed(c) > qGreen(c) + 10 && qGreen(c) > qBlue(c) + 5; };
  const QVector3D onStep(0.65f, 0.02f, 0.8f);
  QImage image = shown();
  QPoint p = viewport->camera().project(onStep, image.size()).toPoint();
  EXPECT_TRUE(isGroundColour(image.pixel(p))) << std::hex << image.pixel(p);
  EXPECT_EQ(viewport->terrain(), nullptr);

  choose("steps 2 cm");
  EXPECT_TRUE(panel->designMode());
  ASSERT_NE(viewport->terrain(), nullptr);
  EXPECT_EQ(viewport->terrain(), panel->designTerrain());
  image = shown();
  p = viewport->camera().project(onStep, image.size()).toPoint();
  EXPECT_TRUE(brown(image.pixel(p))) << std::hex << image.pixel(p);
  // (TetraL3J's footprint ends before the first step: it stands where it does on the flat ground.)
  EXPECT_EQ(viewport->view().frame->parts[0].p_W[1],
            restFrame(buildRobotModel(window.document()->spec(), "t")).parts[0].p_W[1]);

  // For looking at (LEGGEN_SCREENSHOT_DIR=DIR): the window with the World choice in view (its
  // list open for the first), the preview on the obstacles, the slope and the steps, seen from
  // farther than the design's camera so that the world shows.
  const QString dir = qEnvironmentVariable("LEGGEN_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  if (auto* scroll = window.evolutionPanel()->findChild<QScrollArea*>()) scroll->ensureWidgetVisible(box);
  const std::pair<const char*, const char*> worlds[] = {
      {"obstacles", "obstacles"}, {"slope up 5°", "slope_up_5"}, {"steps 2 cm", "steps_2cm"}};
  for (const auto& [text, name] : worlds) {
    choose(text);
    viewport->camera().setTarget({0.9f, 0.1f, 0.0f});
    viewport->camera().setView(-40.0f, 28.0f, 3.4f);
    viewport->update();
    if (std::string(name) == "obstacles") box->showPopup();
    QTest::qWait(300);  // time on purpose: the window repaints for the picture
    const QImage shot = window.screen()->grabWindow(window.winId()).toImage();
    ASSERT_TRUE(shot.save(QDir(dir).filePath(QStringLiteral("workbench-world-%1.png").arg(name))));
    box->hidePopup();
  }
  // A world file that does not read: the message box that refuses it.
  QTemporaryDir tmp;
  const QString bad = tmp.filePath("too_steep.json");
  std::ofstream(bad.toStdString())
      << R"({"schema": "leggen.world/1", "name": "too steep", "ground": {"kind": "slope", "angle_deg": 75}})";
  window.evolutionPanel()->setWorldFileChooser([bad] { return bad; });
  choose("Open world file…");
  QTest::qWait(300);  // time on purpose: the message box shows for the picture
  ASSERT_TRUE(window.screen()
                  ->grabWindow(window.winId())
                  .toImage()
                  .save(QDir(dir).filePath("workbench-world-bad-file.png")));
}

// After a replay, the first edit of the robot and the Design button both show the design robot
// at rest (t = 0, the rest pose of the robot as it is now), not the replay's last frame: while
// the replay plays, and after it was paused.
TEST(ViewportGlTest, AnEditOrTheDesignButtonAfterAReplayShowsTheRobotAtRest) {
  MainWindow window;
  window.setAskOnClose(false);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ViewportPanel* panel = window.viewportPanel();
  ASSERT_NE(panel->viewport(), nullptr) << panel->message().toStdString();
  const SceneView& view = panel->viewport()->view();
  const std::string dir = tinyRun();
  ASSERT_TRUE(window.openRunFolder(QString::fromStdString(dir))) << window.lastMessage().toStdString();
  auto expectRest = [&](const RobotSpec& spec, const char* when) {
    const SceneFrame rest = restFrame(buildRobotModel(spec, "test"));
    EXPECT_TRUE(panel->designMode()) << when;
    EXPECT_EQ(view.frame->time, 0.0) << when;
    ASSERT_EQ(view.frame->parts.size(), rest.parts.size()) << when;
    for (std::size_t i = 0; i < rest.parts.size(); ++i)
      EXPECT_EQ(view.frame->parts[i].p_W, rest.parts[i].p_W) << when;
    EXPECT_EQ(view.frame->touching, rest.touching) << when;
    EXPECT_EQ((*view.parts)[0].size, spec.body.size) << when;
  };

  // An edit while the replay plays.
  ASSERT_TRUE(window.replayChampion());
  panel->waitForReplay();
  panel->player()->seek(1.0);
  ASSERT_TRUE(panel->player()->playing());
  ASSERT_GE(view.frame->time, 1.0);
  RobotSpec wider = window.document()->spec();
  wider.body.size[2] = 0.31;
  window.document()->replaceSpec(wider, "wider");
  expectRest(wider, "after an edit during the replay");

  // The Design button, the replay paused 1 s in.
  ASSERT_TRUE(window.replayChampion());
  panel->waitForReplay();
  panel->player()->pause();
  panel->player()->seek(1.0);
  ASSERT_GE(view.frame->time, 1.0);
  QToolButton* design = nullptr;
  for (QToolButton* b : panel->bar()->findChildren<QToolButton*>())
    if (b->text() == "Design") design = b;
  ASSERT_NE(design, nullptr);
  design->click();
  expectRest(wider, "after the Design button");
}

// With the 3D view focused (clicked into), Space plays and pauses the replay.
TEST(ViewportGlTest, SpaceInTheViewPlaysAndPausesTheReplay) {
  MainWindow window;
  window.setAskOnClose(false);
  window.show();
  window.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  ViewportPanel* panel = window.viewportPanel();
  ASSERT_NE(panel->viewport(), nullptr) << panel->message().toStdString();
  ASSERT_TRUE(window.openRunFolder(QString::fromStdString(tinyRun()))) << window.lastMessage().toStdString();
  ASSERT_TRUE(window.replayChampion());
  panel->waitForReplay();
  panel->player()->pause();
  QWindow* view = panel->viewport()->glWindow();
  QTest::mouseClick(view, Qt::LeftButton, {}, QPoint(view->width() / 2, view->height() / 2));
  QTest::keyClick(view, Qt::Key_Space);
  EXPECT_TRUE(panel->player()->playing());
  QTest::keyClick(view, Qt::Key_Space);
  EXPECT_FALSE(panel->player()->playing());
}

// During a live run the replay follows the champion: when the run ends, the replay on screen is
// the run's champion, re-walked to its recorded figures.
TEST(ViewportGlTest, FollowTheChampionDuringALiveRun) {
  QTemporaryDir runs;
  MainWindow window;
  window.setAskOnClose(false);
  window.setRunsDirectory(runs.path());
  window.controller()->setWorkerProgram(QStringLiteral(LEG_CLI_PATH));
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  Params params = defaultParams();
  params.optimizer.ga.population = 6;
  params.optimizer.ga.generations = 3;
  params.walk.time = 2.0;
  window.evolutionPanel()->setSettings(params, GaitMethod::Angles, GaitPattern::Trot, 3);
  QSignalSpy ended(window.controller(), &EvolutionController::ended);
  ViewportPanel* panel = window.viewportPanel();
  ASSERT_TRUE(panel->followChampion());
  ASSERT_TRUE(window.startRun()) << window.lastMessage().toStdString();
  ASSERT_TRUE(ended.wait(60000));
  // The last generation's signal (generations 0 to 3: four points of best F) starts the
  // champion's replay.
  ASSERT_TRUE(QTest::qWaitFor([&] { return window.chartsPanel()->fitnessPointCount() == 4; }, 30000))
      << window.chartsPanel()->fitnessPointCount() << " generations shown";
  panel->waitForReplay();
  const ChampionFile champion = readChampionFile(window.currentRunDir().toStdString() + "/champion.json");
  ASSERT_TRUE(panel->replayRequest().has_value());
  EXPECT_EQ(panel->replayRequest()->generation, champion.generation);
  EXPECT_EQ(panel->replayRequest()->index, static_cast<int>(champion.index));
  ASSERT_TRUE(panel->recording());
  EXPECT_TRUE(panel->recording()->matchesRecorded);
}

// The README's screenshot: the window replaying the paper-budget trot, 8 s into the walk.
TEST(ViewportGlTest, Screenshot) {
  const QByteArray out = qgetenv("LEGGEN_SCREENSHOT_DIR");
  if (out.isEmpty()) GTEST_SKIP() << "set LEGGEN_SCREENSHOT_DIR to write docs/screenshot-viewport.png";
  MainWindow window;
  window.setAskOnClose(false);
  for (QDockWidget* d : window.findChildren<QDockWidget*>()) d->hide();  // the viewport alone
  window.resize(960, 640);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ViewportPanel* panel = window.viewportPanel();
  panel->startReplay(championReplay(kTrot));
  panel->waitForReplay();
  panel->player()->pause();
  panel->player()->seek(8.0);
  const qint64 painted = panel->viewport()->framesPainted();
  panel->viewport()->setPreset(OrbitCamera::Preset::ThreeQuarter);
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel->viewport()->framesPainted() > painted; }, 30000));
  // The screen's pixels (the viewport is a native OpenGL window: QWidget::grab would miss it).
  const QRect area(panel->mapTo(&window, QPoint(0, 0)), panel->size());
  const QImage shot = window.screen()->grabWindow(window.winId()).toImage().copy(area);
  ASSERT_EQ(shot.size(), panel->size());
  ASSERT_TRUE(shot.save(QDir(QString::fromLocal8Bit(out)).filePath("screenshot-viewport.png")));
}

// The window's screenshots: a tiny TetraL3J run at generation 8, the viewport following its
// champion, the window filling the screen (run under a 1280x800 and a 1920x1080 X server:
// docs/screenshot-workbench-1280x800.png, which is also the README's screenshot-workbench.png,
// and docs/screenshot-workbench-1920x1080.png).
TEST(ViewportGlTest, WorkbenchScreenshot) {
  const QByteArray out = qgetenv("LEGGEN_SCREENSHOT_DIR");
  if (out.isEmpty()) GTEST_SKIP() << "set LEGGEN_SCREENSHOT_DIR to write docs/screenshot-workbench-*.png";
  QTemporaryDir runs;
  MainWindow window;
  window.setAskOnClose(false);
  window.setRunsDirectory(runs.path());
  window.controller()->setWorkerProgram(QStringLiteral(LEG_CLI_PATH));
  Params params = defaultParams();
  params.optimizer.ga.population = 16;
  params.optimizer.ga.generations = 12;
  params.walk.time = 8.0;
  window.evolutionPanel()->setSettings(params, GaitMethod::Angles, GaitPattern::Trot, 7);
  const QSize size = QGuiApplication::primaryScreen()->size();
  window.resize(size);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy generations(window.controller(), &EvolutionController::generationFinished);
  ASSERT_TRUE(window.startRun()) << window.lastMessage().toStdString();
  while (generations.count() < 8) ASSERT_TRUE(generations.wait(60000));
  window.viewportPanel()->waitForReplay();
  // Time on purpose, for the picture: the replay walks a little, the charts repaint.
  QTest::qWait(1500);
  const QImage shot = window.screen()->grabWindow(window.winId()).toImage();
  const QDir dir(QString::fromLocal8Bit(out));
  const QString name = QStringLiteral("screenshot-workbench-%1x%2.png").arg(size.width()).arg(size.height());
  ASSERT_TRUE(shot.save(dir.filePath(name)));
  if (size == QSize(1280, 800)) {
    ASSERT_TRUE(shot.save(dir.filePath("screenshot-workbench.png")));
  }
  window.controller()->stopAndWait();
}

// The viewport's frame rate while a live run evolves (printed, not asserted).
TEST(ViewportGlTest, FrameRateDuringALiveRun) {
  if (qgetenv("LEGGEN_MEASURE_FPS").isEmpty()) GTEST_SKIP() << "set LEGGEN_MEASURE_FPS=1 to measure";
  QTemporaryDir runs;
  MainWindow window;
  window.setAskOnClose(false);
  window.setRunsDirectory(runs.path());
  window.controller()->setWorkerProgram(QStringLiteral(LEG_CLI_PATH));
  window.resize(1280, 800);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  // Baseline: the same window replaying the trot with no run going, for 4 s.
  {
    ViewportPanel* panel = window.viewportPanel();
    panel->startReplay(championReplay(kTrot));
    panel->waitForReplay();
    panel->player()->setLoop(true);
    const qint64 before = panel->viewport()->framesPainted();
    QElapsedTimer idle;
    idle.start();
    QTest::qWait(4000);  // time on purpose: the frames painted in 4 s are the measurement
    std::printf(
        "[ frame rate     ] viewport %.1f frames/s replaying with no run going (%dx%d pixels, %s, %d "
        "samples)\n",
        static_cast<double>(panel->viewport()->framesPainted() - before) / (idle.elapsed() / 1000.0),
        panel->viewport()->width(), panel->viewport()->height(), qPrintable(ViewportWidget::openGlRenderer()),
        panel->viewport()->format().samples());
  }
  Params params = defaultParams();
  params.optimizer.ga.population = 20;
  params.optimizer.ga.generations = 15;
  params.walk.time = 20.0;
  window.evolutionPanel()->setSettings(params, GaitMethod::Angles, GaitPattern::Trot, 1);
  // LEGGEN_MEASURE_FPS=still: the same run with nothing replaying (to compare walks per second).
  const bool still = qgetenv("LEGGEN_MEASURE_FPS") == "still";
  ViewportPanel* panel = window.viewportPanel();
  ViewportWidget* viewport = panel->viewport();
  panel->player()->setLoop(true);  // keep playing between new champions
  panel->player()->pause();
  panel->bar()->followChampionBox()->setChecked(!still);
  int replays = 0;
  QObject::connect(panel, &ViewportPanel::replayStarted, [&] { ++replays; });
  QElapsedTimer runClock;
  runClock.start();
  ASSERT_TRUE(window.startRun()) << window.lastMessage().toStdString();
  // From the first champion's replay to the end of the run (or 90 s).
  QElapsedTimer clock;
  clock.start();
  if (!still) {
    EXPECT_TRUE(QTest::qWaitFor([&] { return replays > 0; }, 60000)) << "no champion replayed";
  }
  clock.restart();
  const qint64 before = viewport->framesPainted();
  // Up to 90 s from the start: a run still going then is measured that far (and stopped below).
  static_cast<void>(QTest::qWaitFor([&] { return !window.controller()->busy(); },
                                    static_cast<int>(std::max<qint64>(0, 90000 - runClock.elapsed()))));
  const double seconds = clock.elapsed() / 1000.0;
  const double fps = static_cast<double>(viewport->framesPainted() - before) / seconds;
  const int walks = window.chartsPanel()->scatterPointCount();
  std::printf(
      "[ frame rate     ] viewport %.1f frames/s over %.1f s of a live run (%d champion replays "
      "followed); the run: %d walks in %.1f s, %.2f walks/s\n",
      fps, seconds, replays, walks, runClock.elapsed() / 1000.0, walks / (runClock.elapsed() / 1000.0));
  window.controller()->stopAndWait();
}

}  // namespace
}  // namespace leggen::ui

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // QSettings away from the user's
  QApplication::setOrganizationName("LegGenTest");
  QApplication::setApplicationName("viewport_gl_test");
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}

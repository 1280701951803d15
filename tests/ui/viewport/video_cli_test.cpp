// `leggen-cli replay FILE --video OUT` on a machine without a display: it runs itself under a
// private virtual X server and writes the requested number of frames — an MP4 that ffprobe
// accepts when ffmpeg is installed, PNG frames when it is not. Bad flags exit with status 2.
#include <QDir>
#include <QImage>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "leggen/robot/robot_model.h"
#include "leggen/sim/start_height.h"
#include "leggen/sim/terrain.h"
#include "shell_run.h"
#include "test_support.h"
#include "viewport/camera.h"

namespace leggen::ui {
namespace {

using ::testing::HasSubstr;

using CliRun = testing::ShellRun;

// Runs `command` through the shell with DISPLAY unset (a headless machine).
CliRun headless(const std::string& command) {
  return testing::runInShell("env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM " + command);
}

const std::string kCli = LEG_CLI_PATH;
const std::string kTrot = testing::repoPath("docs/results/tetra_l3j_angles_seed1/ga/champion.json");

bool haveXvfb() { return !QStandardPaths::findExecutable("xvfb-run").isEmpty(); }

TEST(VideoCliTest, WithoutFfmpegWritesTheRequestedNumberOfPngFrames) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  QTemporaryDir tmp;
  const std::string out = tmp.filePath("walk.mp4").toStdString();
  // LEGGEN_FFMPEG= (empty): as if ffmpeg were not installed. 0 to 1 s at 12 frames/s: 13 frames.
  const CliRun r = headless("LEGGEN_FFMPEG= " + kCli + " replay " + kTrot + " --video " + out +
                            " --size 160x120 --fps 12 --end 1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("The figures equal the recorded ones exactly."));
  EXPECT_THAT(r.output, HasSubstr("13 frames"));
  EXPECT_THAT(r.output, HasSubstr("ffmpeg is not installed"));
  const QDir frames(tmp.filePath("walk_frames"));
  EXPECT_EQ(frames.entryList({"frame_*.png"}, QDir::Files).size(), 13);
  EXPECT_FALSE(QFile::exists(tmp.filePath("walk.mp4")));
  const QImage first(frames.filePath("frame_00000.png"));
  EXPECT_EQ(first.size(), QSize(160, 120));
}

TEST(VideoCliTest, WithFfmpegWritesAnMp4ThatFfprobeAccepts) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  if (QStandardPaths::findExecutable("ffmpeg").isEmpty() ||
      QStandardPaths::findExecutable("ffprobe").isEmpty())
    GTEST_SKIP() << "ffmpeg is not installed";
  QTemporaryDir tmp;
  const std::string out = tmp.filePath("walk.mp4").toStdString();
  const CliRun r =
      headless(kCli + " replay " + kTrot + " --video " + out + " --size 320x240 --fps 10 --start 5 --end 7");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("21 frames"));
  EXPECT_FALSE(QFile::exists(QString::fromStdString(out + ".part")));
  const CliRun probe = headless(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " +
      out);
  ASSERT_EQ(probe.status, 0) << probe.output;
  EXPECT_EQ(probe.output, "h264,320,240,21\n");
}

TEST(VideoCliTest, BadSizeOrUnwritableOutputExitsWithTwoAndSaysWhy) {
  QTemporaryDir tmp;
  CliRun r =
      headless(kCli + " replay " + kTrot + " --video " + tmp.filePath("a.mp4").toStdString() + " --size big");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("--size: must be WIDTHxHEIGHT in pixels, e.g. 1280x720, got 'big'"));
  r = headless(kCli + " replay " + kTrot + " --video " + tmp.filePath("a.mp4").toStdString() +
               " --size 321x240");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("must be even"));
  r = headless(kCli + " replay " + kTrot + " --video /no/such/folder/a.mp4");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("/no/such/folder/a.mp4: the folder /no/such/folder does not exist"));
  r = headless(kCli + " replay " + kTrot + " --video " + tmp.filePath("a.mp4").toStdString() + " --fps 500");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.output, HasSubstr("--fps: must be 1 to 120, got 500"));
}

// A champion walked on the obstacles world is drawn on it: in the video's first frame (the robot at
// rest at the origin, the camera where the replay command puts it: ¾ view of the robot), an
// obstacle's top is brown (r > g > b) where that camera projects it; the same genome replayed on
// the flat ground shows the ground's green there.
TEST(VideoCliTest, AChampionOnAWorldIsDrawnOnItsTerrain) {
  if (!haveXvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  QTemporaryDir tmp;
  const std::string run = tmp.filePath("run").toStdString();
  CliRun r =
      headless(kCli + " evolve --robot tetra_l3j --world obstacles --workers 1 --out " + run +
               " --set ga.population=4 --set ga.generations=1 --set walk.time=1 --set verify.time_step=0");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string genome = tmp.filePath("gait.json").toStdString();
  r = headless("LEGGEN_FFMPEG= " + kCli + " replay " + run + "/champion.json --save-genome " + genome +
               " --video " + tmp.filePath("on").toStdString() + " --size 320x240 --fps 2 --end 0.5");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("The figures equal the recorded ones exactly."));
  r = headless("LEGGEN_FFMPEG= " + kCli + " replay " + genome + " --robot tetra_l3j --video " +
               tmp.filePath("flat").toStdString() + " --size 320x240 --fps 2 --end 0.5");
  ASSERT_EQ(r.status, 0) << r.output;
  const QImage on(tmp.filePath("on/frame_00000.png")), flat(tmp.filePath("flat/frame_00000.png"));
  ASSERT_EQ(on.size(), QSize(320, 240));
  ASSERT_EQ(flat.size(), QSize(320, 240));

  // The replay command's camera (replay_command.cpp): ¾ view, looking at 0.6 × the standing height
  // above the body at rest (x = z = 0), from 2.3 × max(0.8, body length + 1 m).
  const RobotModel model = loadRobot(testing::repoPath("robots/tetra_l3j.json"));
  OrbitCamera camera;
  camera.setPreset(OrbitCamera::Preset::ThreeQuarter,
                   QVector3D(0.0f, static_cast<float>(0.6 * model.standingHeight()), 0.0f),
                   static_cast<float>(std::max(0.8, model.spec().body.size[0] + 1.0)));
  const WorldSpec world = readWorldSpec(testing::repoPath("resources/worlds/obstacles.json"));
  const Terrain terrain(world);
  // The robot covers the middle of the picture: boxes projected well away from it (and from the
  // readout at the top left) are seen whole. The nearest such box is the largest on screen.
  const double h = walkStartHeight(model, world);
  QRectF robot;
  for (double x : {-0.31, 0.31})
    for (double y : {0.0, h + 0.1})
      for (double z : {-0.3, 0.3}) {
        const QPointF p = camera.project(QVector3D(float(x), float(y), float(z)), on.size());
        robot = robot.isNull() ? QRectF(p, QSizeF(1, 1)) : robot.united(QRectF(p, QSizeF(1, 1)));
      }
  robot.adjust(-10, -10, 10, 10);
  int checked = 0;
  const auto brown = [](QRgb c) { return qRed(c) > qGreen(c) + 10 && qGreen(c) > qBlue(c) + 5; };
  const auto green = [](QRgb c) { return qGreen(c) > qRed(c) && qGreen(c) > 100; };
  for (const TerrainBox& b : terrain.boxes()) {
    const QPointF p =
        camera.project(QVector3D(float(b.centre[0]), float(b.top()), float(b.centre[2])), on.size());
    if (p.x() < 10 || p.x() > 310 || p.y() < 70 || p.y() > 230 || robot.contains(p)) continue;
    if ((QVector3D(float(b.centre[0]), float(b.top()), float(b.centre[2])) - camera.eye()).length() > 3.0f)
      continue;  // far boxes are a few pixels: the grid's lines may cover them
    const QRgb onWorld = on.pixel(p.toPoint()), onFlat = flat.pixel(p.toPoint());
    EXPECT_TRUE(brown(onWorld)) << "box at " << b.centre[0] << ", " << b.centre[2] << ": " << std::hex
                                << onWorld;
    EXPECT_TRUE(green(onFlat)) << "box at " << b.centre[0] << ", " << b.centre[2] << ": " << std::hex
                               << onFlat;
    ++checked;
  }
  EXPECT_GT(checked, 0) << "no obstacle in view";
}

}  // namespace
}  // namespace leggen::ui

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

#include <cstdio>
#include <string>

#include "shell_run.h"
#include "test_support.h"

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

}  // namespace
}  // namespace leggen::ui

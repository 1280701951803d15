// Replays: a recorded champion re-walked ends with exactly its recorded figures; scrubbing to t
// shows the pose a direct walk had at t; the player's clock, speed, loop and steps; replays of
// individuals from a run folder; the viewport panel without OpenGL; video settings checks.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "leggen/replay/replay_source.h"
#include "leggen/run/evolution_run.h"
#include "test_support.h"
#include "tiny_run.h"
#include "viewport/readout.h"
#include "viewport/replay_bar.h"
#include "viewport/replay_player.h"
#include "viewport/video_export.h"
#include "viewport/viewport_panel.h"

namespace leggen::ui {
namespace {

using ::testing::HasSubstr;

const std::string kTrot = testing::repoPath("docs/results/tetra_l3j_angles_seed1/ga/champion.json");

// The champion's replay, walked once for all the tests here (about 0.4 s).
const ReplayRecording& trotReplay() {
  static const ReplayRecording rec = recordReplay(championReplay(kTrot));
  return rec;
}

TEST(ReplayRecordingTest, RecordedChampionEndsWithExactlyTheRecordedFigures) {
  const ReplayRequest request = championReplay(kTrot);
  ASSERT_TRUE(request.recorded.has_value());
  const ReplayRecording& rec = trotReplay();
  EXPECT_TRUE(rec.matchesRecorded);
  // One frame per control period (0.01 s) plus the rest pose at t = 0.
  ASSERT_EQ(rec.frames.size(), 6001u);
  EXPECT_EQ(rec.frames.front().time, 0.0);
  EXPECT_DOUBLE_EQ(rec.duration(), 60.0);
  // The running readout at the last frame is the recorded walk's, bit for bit.
  const RunningFigures& last = rec.frames.back().figures;
  EXPECT_EQ(last.distance, request.recorded->distance);
  EXPECT_EQ(last.instability, request.recorded->instability);
  EXPECT_EQ(last.contacts, request.recorded->contacts);
  EXPECT_EQ(last.fitness, request.recorded->fitness);
  EXPECT_THAT(readoutLines(rec, rec.frames.size() - 1).join("\n").toStdString(),
              HasSubstr("= the recorded figures, exactly"));
  // D grows from 0 as the trot walks forward (23 m in 60 s).
  EXPECT_EQ(rec.frames.front().figures.distance, 0.0);
  EXPECT_GT(rec.frames[3000].figures.distance, 5.0);
  EXPECT_LT(rec.frames[3000].figures.distance, last.distance);
}

TEST(ReplayRecordingTest, ScrubbingToTShowsThePoseADirectWalkHadAtT) {
  // A direct walk of the same genome, keeping the parts' poses at t = 12.34 s.
  const ReplayRequest request = championReplay(kTrot);
  const RobotModel model = buildRobotModel(request.setup.robot, request.setup.robotSource);
  constexpr double kT = 12.34;
  std::vector<PartPose> direct;
  double directTime = -1;
  WalkOptions options;
  options.onSample = [&](const WalkSample& s) {
    if (s.time <= kT + 1e-9) {
      direct.assign(s.parts.begin(), s.parts.end());
      directTime = s.time;
    }
  };
  runWalk(model, request.setup.params, request.setup.method, request.setup.pattern, request.genes, options);
  ASSERT_NEAR(directTime, kT, 1e-9);

  ReplayPlayer player;
  player.setRecording(std::make_shared<ReplayRecording>(trotReplay()));
  player.seek(kT);
  ASSERT_NE(player.frame(), nullptr);
  EXPECT_NEAR(player.frame()->time, kT, 1e-9);
  ASSERT_EQ(player.frame()->parts.size(), direct.size());
  for (std::size_t i = 0; i < direct.size(); ++i) {
    EXPECT_EQ(player.frame()->parts[i].p_W, direct[i].p_W) << "part " << i;
    EXPECT_EQ(player.frame()->parts[i].q_W, direct[i].q_W) << "part " << i;
  }
  // Halfway between two samples still shows the earlier one.
  player.seek(kT + 0.005);
  EXPECT_NEAR(player.frame()->time, kT, 1e-9);
}

TEST(ReplayPlayerTest, ClockSpeedLoopAndSteps) {
  ReplayPlayer player;
  player.setRecording(std::make_shared<ReplayRecording>(trotReplay()));
  EXPECT_EQ(player.frameIndex(), 0u);
  EXPECT_FALSE(player.playing());
  player.setSpeed(0.01);
  EXPECT_EQ(player.speed(), ReplayPlayer::kMinSpeed);
  player.setSpeed(50);
  EXPECT_EQ(player.speed(), ReplayPlayer::kMaxSpeed);
  player.setSpeed(2.0);
  player.advance(1.5);  // 1.5 s of wall time at 2× = 3 s of walk
  EXPECT_DOUBLE_EQ(player.time(), 3.0);
  EXPECT_NEAR(player.frame()->time, 3.0, 1e-9);
  player.stepForward();
  EXPECT_NEAR(player.frame()->time, 3.01, 1e-9);
  player.stepBack();
  player.stepBack();
  EXPECT_NEAR(player.frame()->time, 2.99, 1e-9);
  // Past the end: it stops on the last frame, or with loop comes round.
  player.play();
  EXPECT_TRUE(player.playing());
  player.advance(100.0);
  EXPECT_FALSE(player.playing());
  EXPECT_EQ(player.frameIndex(), trotReplay().frames.size() - 1);
  player.setLoop(true);
  player.seek(59.0);
  player.play();
  player.advance(1.5);  // 59 + 3 = 62 → 2 s into the next round
  EXPECT_TRUE(player.playing());
  EXPECT_NEAR(player.time(), 2.0, 1e-9);
  // Playing from the end starts again from 0.
  player.pause();
  player.setLoop(false);
  player.seek(60.0);
  player.play();
  EXPECT_EQ(player.time(), 0.0);
}

TEST(ReplayRecordingTest, TrailsHoldTheRecentEndpointsOfEachLeg) {
  const ReplayRecording& rec = trotReplay();
  const auto trails = rec.trailsBefore(1000, 3.0);  // t = 10 s: from t = 7 s on, 301 frames
  ASSERT_EQ(trails.size(), 4u);
  ASSERT_EQ(trails[0].size(), 301u);
  EXPECT_EQ(trails[2].back(), rec.frames[1000].p_WEndpoint[2]);
  EXPECT_EQ(trails[2].front(), rec.frames[700].p_WEndpoint[2]);
}

// A tiny run folder (tests/tiny_run.h).
std::string tinyRun() {
  static const std::string dir =
      testing::makeTinyRunFolder(::testing::TempDir() + "/leggen_viewport_run", 11);
  return dir;
}

TEST(ReplaySourceTest, AnIndividualOfARunReplaysToItsRecordedFigures) {
  const std::string dir = tinyRun();
  for (int index = 0; index < 4; ++index) {
    const ReplayRequest request = individualReplay(dir, 0, index);
    EXPECT_EQ(request.label, "generation 0, individual " + std::to_string(index));
    ASSERT_EQ(request.genes.size(), 18u);  // Angles, 2 states × (4 legs × 2 joints + k)
    const ReplayRecording rec = recordReplay(request);
    EXPECT_TRUE(rec.matchesRecorded) << "individual " << index;
    EXPECT_EQ(rec.frames.back().figures.fitness, request.recorded->fitness);
  }
  EXPECT_THAT(testing::inputErrorOf([&] { individualReplay(dir, 0, 99); }),
              HasSubstr("no walk of generation 0, individual 99"));
  EXPECT_THAT(testing::inputErrorOf([&] { individualReplay(::testing::TempDir() + "/no_such_run", 0, 0); }),
              HasSubstr("no champion.json yet"));
}

TEST(ViewportPanelTest, WithoutOpenGlShowsAMessageAndStillReplays) {
  ViewportPanel panel;  // the offscreen platform: no OpenGL
  EXPECT_EQ(panel.viewport(), nullptr);
  EXPECT_THAT(panel.message().toStdString(), HasSubstr("offscreen"));
  // The panel never widens the window: its controls fold away (the window's centre is narrow).
  EXPECT_LE(panel.minimumSizeHint().width(), 300) << panel.bar()->minimumSizeHint().width();
  panel.showDesign(loadRobot(testing::repoPath("robots/hexa_l3j.json")).spec());
  EXPECT_TRUE(panel.designMode());
  panel.startReplay(championReplay(kTrot));
  panel.waitForReplay();
  ASSERT_TRUE(panel.recording());
  EXPECT_FALSE(panel.designMode());
  EXPECT_TRUE(panel.recording()->matchesRecorded);
  panel.player()->pause();
  panel.player()->seek(60.0);
  EXPECT_EQ(panel.player()->frameIndex(), panel.recording()->frames.size() - 1);
}

// A replay walked to its end before anyone waits for it (a short walk on an idle core) is still
// shown; of two asked for in a row, the newer is.
TEST(ViewportPanelTest, AReplayWalkedBeforeItIsWaitedForIsShownAndTheNewestRequestWins) {
  ViewportPanel panel;
  ReplayRequest trot = championReplay(kTrot);
  panel.startReplay(trot);
  while (panel.replayWalking()) std::this_thread::sleep_for(std::chrono::milliseconds(5));  // no events
  panel.waitForReplay();
  ASSERT_TRUE(panel.recording());
  ASSERT_TRUE(panel.replayRequest());
  EXPECT_EQ(panel.replayRequest()->label, trot.label);

  ReplayRequest shorter = trot;
  shorter.label = "the same trot, 5 s";
  shorter.setup.params.walk.time = 5.0;
  panel.startReplay(trot);
  panel.startReplay(shorter);  // waits for the first to end, which is then not shown
  while (panel.replayWalking()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  panel.waitForReplay();
  ASSERT_TRUE(panel.replayRequest());
  EXPECT_EQ(panel.replayRequest()->label, shorter.label);
  EXPECT_NEAR(panel.recording()->frames.back().time, 5.0, 0.05);
  // The signals of both walks, delivered now, change nothing.
  QCoreApplication::processEvents();
  EXPECT_EQ(panel.replayRequest()->label, shorter.label);
}

// While a replay plays, the bar's readout changes at most every 250 ms (the viewport's own readout
// follows every frame); paused, it reads the frame shown, as readoutLines says.
TEST(ViewportPanelTest, TheBarsReadoutFollowsPlaybackAtMostFourTimesASecondAndExactlyWhenPaused) {
  ViewportPanel panel;
  panel.startReplay(championReplay(kTrot));
  panel.waitForReplay();
  ASSERT_TRUE(panel.recording());
  auto* readout = panel.bar()->findChild<QLabel*>("replayReadout");
  auto* play = panel.bar()->findChild<QToolButton*>("replayPlay");
  ASSERT_TRUE(readout && play);
  ReplayPlayer* player = panel.player();
  player->pause();
  player->seek(0.0);
  player->setSpeed(8.0);  // 60 s of walk in 7.5 s: the frame changes at every tick
  int frames = 0, changes = 0;
  QString last = readout->text();
  QObject::connect(player, &ReplayPlayer::frameChanged, [&] {
    ++frames;
    if (readout->text() != last) ++changes, last = readout->text();
  });
  QElapsedTimer clock;
  clock.start();
  player->play();
  EXPECT_EQ(play->text(), "Pause");
  // Time on purpose: a second of playback, over which the readout's rate of change is measured.
  QTest::qWait(1000);
  player->pause();
  const double seconds = clock.elapsed() / 1000.0;
  EXPECT_EQ(play->text(), "Play");
  EXPECT_GT(frames, 20);  // a tick every 15 ms
  EXPECT_LE(changes, static_cast<int>(seconds / 0.25) + 1) << frames << " frames";
  EXPECT_GE(changes, 2);
  EXPECT_EQ(readout->text(), readoutLines(*panel.recording(), player->frameIndex()).join("   "));
  // A step while paused shows at once.
  player->stepForward();
  EXPECT_EQ(readout->text(), readoutLines(*panel.recording(), player->frameIndex()).join("   "));
}

TEST(VideoSettingsTest, BadSizesRatesAndOutputsGiveClearMessages) {
  QSize size;
  EXPECT_EQ(parseVideoSize("640x360", &size), QString());
  EXPECT_EQ(size, QSize(640, 360));
  EXPECT_THAT(parseVideoSize("640by360", &size).toStdString(), HasSubstr("--size: must be WIDTHxHEIGHT"));
  QTemporaryDir tmp;
  VideoSettings s;
  s.output = tmp.filePath("out.mp4");
  s.size = QSize(641, 360);
  EXPECT_THAT(checkVideoSettings(s, 10.0).toStdString(), HasSubstr("must be even"));
  s.size = QSize(8, 8);
  EXPECT_THAT(checkVideoSettings(s, 10.0).toStdString(), HasSubstr("16 to 4096"));
  s.size = QSize(320, 240);
  EXPECT_EQ(checkVideoSettings(s, 10.0), QString());
  s.fps = 0;
  EXPECT_THAT(checkVideoSettings(s, 10.0).toStdString(), HasSubstr("--fps"));
  s.fps = 25;
  EXPECT_EQ(videoFrameCount(s, 10.0), 251);  // 0, 0.04, ..., 10 s
  s.start = 2.0;
  s.end = 4.0;
  EXPECT_EQ(videoFrameCount(s, 10.0), 51);
  s.output = "/no/such/folder/out.mp4";
  EXPECT_THAT(checkVideoSettings(s, 10.0).toStdString(), HasSubstr("does not exist"));
  // A frames folder that already holds files is refused (nothing of the user's is overwritten).
  QFile keep(tmp.filePath("frames/keep.txt"));
  QDir(tmp.path()).mkdir("frames");
  ASSERT_TRUE(keep.open(QIODevice::WriteOnly));
  keep.close();
  s.output = tmp.filePath("frames");
  EXPECT_THAT(checkVideoSettings(s, 10.0).toStdString(), HasSubstr("is not empty"));
}

}  // namespace
}  // namespace leggen::ui

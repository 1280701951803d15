// Following from the desktop what another process writes: a `leggen-cli batch` or `evolve` started
// beside the window (as a cluster job writing to a shared disk would be), its folder opened while
// it is written. Real processes, real folders, the window under the offscreen platform.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <fstream>

#include "leggen/run/batch_report.h"
#include "test_support.h"
#include "workbench/charts_panel.h"
#include "workbench/folder_follower.h"
#include "workbench/main_window.h"
#include "workbench/runs_panel.h"

namespace leggen::ui {
namespace {

// Walks slow enough (5 s at a 1 ms step, one worker) that the window sees the batch grow, and no
// reference check, so that a run is done when its last generation is in.
constexpr const char* kSlowTinyParameters =
    R"("ga.population": 4, "ga.generations": 2, "walk.time": 5, "physics.time_step": 0.001,
       "physics.control_period": 0.01, "verify.time_step": 0)";

QString writeSet(const QTemporaryDir& tmp) {
  const QString set = tmp.filePath("set.json");
  const std::string robot = testing::repoPath("robots/tetra_l2j.json");
  std::ofstream(set.toStdString()) << R"({"schema": "leggen.experiments/1", "name": "followed", "seeds": 2,
    "set": {)" << kSlowTinyParameters
                                   << R"(},
    "experiments": [{"label": "A", "robot": ")"
                                   << robot << R"(", "method": "angles"},
                    {"label": "B", "robot": ")"
                                   << robot << R"(", "method": "locus"}]})";
  return set;
}

class FollowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QSettings().clear();
    m_window = std::make_unique<MainWindow>();
    m_window->setAskOnClose(false);
    m_window->folderFollower()->setPause(100);
  }
  void TearDown() override {
    if (m_writer.state() != QProcess::NotRunning) {
      m_writer.kill();
      m_writer.waitForFinished();
    }
  }
  // Until the writer ends, the window's event loop turning (it follows the folder meanwhile).
  void waitForTheWriter() {
    ASSERT_TRUE(QTest::qWaitFor([&] { return m_writer.state() == QProcess::NotRunning; }, 180000));
    ASSERT_EQ(m_writer.exitStatus(), QProcess::NormalExit);
    ASSERT_EQ(m_writer.exitCode(), 0);
  }
  // A run of 4 generations (0 to 3) that `leggen-cli evolve` writes while the window follows it:
  // the fitness chart only grows, is seen part-way, and ends with every generation.
  void followARunToItsEnd(int seed) {
    QTemporaryDir tmp;
    const QString dir = tmp.filePath("run");
    startWriter({"evolve", "--robot", QString::fromStdString(testing::repoPath("robots/tetra_l2j.json")),
                 "--out", dir, "--seed", QString::number(seed), "--workers", "1", "--set", "ga.population=4",
                 "--set", "ga.generations=3", "--set", "walk.time=5", "--set", "physics.time_step=0.001",
                 "--set", "verify.time_step=0"});
    ASSERT_TRUE(QTest::qWaitFor([&] { return QFileInfo::exists(dir + "/config.json"); }, 30000));
    ASSERT_TRUE(m_window->openRunFolder(dir)) << m_window->lastMessage().toStdString();
    std::vector<int> generations;
    bool finished = false;
    QObject::connect(m_window->folderFollower(), &FolderFollower::changed, m_window.get(),
                     [&](const QString&, bool done) {
                       generations.push_back(m_window->chartsPanel()->fitnessPointCount());
                       finished = finished || done;
                     });
    waitForTheWriter();
    ASSERT_TRUE(QTest::qWaitFor([&] { return finished; }, 30000));
    ASSERT_FALSE(generations.empty());
    EXPECT_TRUE(std::is_sorted(generations.begin(), generations.end()));
    EXPECT_EQ(generations.back(), 4);
    EXPECT_LT(generations.front(), 4) << "the run was over before the window saw it grow";
  }
  // Starts `leggen-cli ARGS` beside the window.
  void startWriter(const QStringList& args) {
    m_writer.setProgram(QStringLiteral(LEG_CLI_PATH));
    m_writer.setArguments(args);
    m_writer.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    m_writer.start();
    ASSERT_TRUE(m_writer.waitForStarted());
  }

  std::unique_ptr<MainWindow> m_window;
  QProcess m_writer;
};

// A batch written by another process, opened as soon as its batch.json is there: its runs appear
// in the Runs panel and its champions in the charts as they land, it is followed until it is
// finished, and then the window shows what a window opening the finished folder shows.
TEST_F(FollowTest, ABatchAnotherProcessWritesGrowsInTheWindowUntilItIsFinished) {
  QTemporaryDir tmp;
  const QString dir = tmp.filePath("batch");
  startWriter({"batch", writeSet(tmp), "--out", dir, "--workers", "1", "--no-report"});
  ASSERT_TRUE(QTest::qWaitFor([&] { return QFileInfo::exists(dir + "/batch.json"); }, 30000));
  ASSERT_TRUE(m_window->openRunFolder(dir)) << m_window->lastMessage().toStdString();
  EXPECT_TRUE(m_window->folderFollower()->followed().contains(dir));

  // What the window shows each time the folder changed: the champions charted, the runs listed.
  std::vector<int> champions, runs;
  bool finished = false;
  QObject::connect(m_window->folderFollower(), &FolderFollower::changed, m_window.get(),
                   [&](const QString& changed, bool done) {
                     EXPECT_EQ(changed, dir);
                     champions.push_back(m_window->chartsPanel()->batchChampionCount());
                     runs.push_back(static_cast<int>(m_window->runsPanel()->batchRuns(dir).size()));
                     finished = finished || done;
                   });
  waitForTheWriter();
  ASSERT_TRUE(QTest::qWaitFor([&] { return finished; }, 30000));

  ASSERT_FALSE(champions.empty());
  EXPECT_TRUE(std::is_sorted(champions.begin(), champions.end()));  // it only grows
  EXPECT_TRUE(std::is_sorted(runs.begin(), runs.end()));
  EXPECT_EQ(champions.back(), 4);
  EXPECT_EQ(runs.back(), 4);
  // Seen part-way: some change showed fewer than all four champions.
  EXPECT_LT(champions.front(), 4) << "the batch was over before the window saw it grow";
  EXPECT_FALSE(m_window->folderFollower()->followed().contains(dir));  // finished: no longer followed
  EXPECT_TRUE(m_window->replayChampion()) << m_window->lastMessage().toStdString();

  MainWindow fresh;
  fresh.setAskOnClose(false);
  ASSERT_TRUE(fresh.openRunFolder(dir));
  EXPECT_EQ(fresh.chartsPanel()->batchChampionCount(), m_window->chartsPanel()->batchChampionCount());
  EXPECT_FALSE(fresh.folderFollower()->followed().contains(dir));  // finished: nothing to follow
}

// A run written by another process: its fitness chart gains a generation each time one lands,
// up to the last one.
TEST_F(FollowTest, ARunAnotherProcessWritesGainsItsGenerationsInTheCharts) { followARunToItsEnd(3); }

// On a file system that passes on no notifications (a network disk written by other hosts), a look
// at the folder's files every so often sees the generations land all the same.
TEST_F(FollowTest, WithoutNotificationsALookAtTheFilesSeesTheGenerationsLand) {
  m_window->folderFollower()->setNotifications(false);
  m_window->folderFollower()->setLookInterval(150);
  followARunToItsEnd(4);
}

}  // namespace
}  // namespace leggen::ui

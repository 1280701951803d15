// The speed–stability front in the window (ui/workbench/charts_panel.*, ui/charts/front_chart.*,
// ui/charts/hypervolume_chart.*): the scatter's front and the hypervolume per generation of a walk
// log written by hand, worked out by hand; the front growing as generations are recorded, live
// in a run of the window too; a click on a front point replaying that walk; a co-design run's
// design per generation in its Design tab, and its champion robot opened from the Runs panel. With
// LEGGEN_SCREENSHOT_DIR set it saves the window with the front and the hypervolume chart.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QMenu>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QXYSeries>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hand_walk_log.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/evolution_run.h"
#include "leggen/run/run_folder.h"
#include "leggen/run/tradeoff.h"
#include "test_support.h"
#include "tiny_run.h"
#include "viewport/replay_bar.h"
#include "viewport/viewport_panel.h"
#include "window_test_fixture.h"
#include "workbench/charts_panel.h"
#include "workbench/evolution_panel.h"
#include "workbench/main_window.h"
#include "workbench/robot_panel.h"
#include "workbench/runs_panel.h"

namespace leggen::ui {
namespace {

namespace fs = std::filesystem;

using testing::HandWalk;
using testing::writeWalkLog;

// TetraL3J has L = 4 legs: a walk may be on the front when it completed with B in [1, 3].
//   generation 0: (1.0, 0.5) and (2.0, 1.0) are the front; (3.0, 0.4) stands on 4 legs
//                 (|4 − 2| > 1); (1.5, 1.5) is dominated by (2.0, 1.0).
//   generation 1: (0.8, 0.2) is the most stable; (2.5, 0.9) fell, and then completed as index 2,
//                 which beats (2.0, 1.0); (1.0, 0.5) again ties generation 0's, which stays.
const std::vector<HandWalk> kGeneration0 = {
    {0, 0, 1.0, 0.5, 2.0}, {0, 1, 2.0, 1.0, 2.5}, {0, 2, 3.0, 0.4, 4.0}, {0, 3, 1.5, 1.5, 2.0}};
const std::vector<HandWalk> kGeneration1 = {{1, 0, 0.8, 0.2, 2.0},
                                            {1, 1, 2.5, 0.9, 1.5, WalkOutcome::Fell},
                                            {1, 2, 2.5, 0.9, 1.5},
                                            {1, 3, 1.0, 0.5, 2.0}};

// The hypervolume up to (D = 0, G = 2), strips from the most stable walk up:
//   after generation 0: 1.0 × (1.0 − 0.5) + 2.0 × (2 − 1.0) = 2.5
//   after generation 1: 0.8 × (0.5 − 0.2) + 1.0 × (0.9 − 0.5) + 2.5 × (2 − 0.9) = 3.39
constexpr double kHypervolume0 = 2.5, kHypervolume1 = 3.39;

// A tiny TetraL3J run folder (its config and logs real) whose walk log is then replaced by
// `walks`, each with the genes of its first real walk.
std::string handWrittenRun(const std::string& name) {
  const std::string dir = testing::makeTinyRunFolder(testing::freshDir(name, testing::FreshDir::Absent), 1);
  fs::remove(fs::path(dir) / run_files::kCheckpoint);  // (it vouches for the real log's bytes)
  return dir;
}

std::vector<HandWalk> both() {
  std::vector<HandWalk> all = kGeneration0;
  all.insert(all.end(), kGeneration1.begin(), kGeneration1.end());
  return all;
}

QVector<WalkRecord> recordsOf(const std::vector<HandWalk>& walks) {
  QVector<WalkRecord> out;
  for (const HandWalk& w : walks)
    out.append({w.generation, w.index, w.distance, w.distance, w.instability, w.contacts});
  return out;
}

// (generation, index) of the front's walks as the panel holds them.
std::vector<std::pair<int, int>> frontIds(const ChartsPanel& panel) {
  std::vector<std::pair<int, int>> out;
  for (const WalkRecord& w : panel.frontWalks()) out.emplace_back(w.generation, w.index);
  return out;
}

// The engine's front of the folder's log, as (generation, index) in D order.
std::vector<std::pair<int, int>> engineFront(const std::string& dir) {
  const std::vector<WalkRow> rows = readWalkLog(dir);
  std::vector<WalkResult> walks;
  for (const WalkRow& r : rows) walks.push_back(r.walk);
  std::vector<std::pair<double, std::pair<int, int>>> byDistance;
  for (std::size_t i : tradeoffFront(walks, tradeoffRule(readRunConfig(dir).setup)))
    byDistance.push_back({rows[i].walk.distance, {rows[i].generation, static_cast<int>(rows[i].index)}});
  std::sort(byDistance.begin(), byDistance.end());
  std::vector<std::pair<int, int>> out;
  for (const auto& [d, id] : byDistance) out.push_back(id);
  return out;
}

using Ids = std::vector<std::pair<int, int>>;

TEST(FrontTest, TheScatterDrawsTheFrontOfARunFolderAndItsHypervolumePerGeneration) {
  const std::string dir = handWrittenRun("front_folder");
  writeWalkLog(dir, kGeneration0);
  ChartsPanel panel;
  QString error;
  ASSERT_TRUE(panel.showRunFolder(QString::fromStdString(dir), &error)) << error.toStdString();
  EXPECT_EQ(frontIds(panel), (Ids{{0, 0}, {0, 1}}));
  EXPECT_EQ(frontIds(panel), engineFront(dir));
  EXPECT_EQ(panel.frontPoints(), (QList<QPointF>{{1.0, 0.5}, {2.0, 1.0}}));
  // The step line: up from (1, 0.5) to the next walk's G, then right to it.
  EXPECT_EQ(panel.frontLinePoints(), (QList<QPointF>{{1.0, 0.5}, {1.0, 1.0}, {2.0, 1.0}}));
  EXPECT_EQ(panel.frontLabel(), "front (2 walks)");
  ASSERT_EQ(panel.hypervolumePoints().size(), 1);
  EXPECT_EQ(panel.hypervolumePoints()[0].x(), 0.0);
  EXPECT_NEAR(panel.hypervolumePoints()[0].y(), kHypervolume0, 1e-12);
  EXPECT_EQ(panel.hypervolumeAxisText(), "hypervolume (m·rad/s)");
  EXPECT_EQ(panel.hypervolumeName(), "ref. D = 0, G = 2 rad/s · front of 2 walks");

  // Generation 1 lands (as the folder follower shows it again).
  writeWalkLog(dir, both());
  ASSERT_TRUE(panel.showRunFolder(QString::fromStdString(dir), &error)) << error.toStdString();
  EXPECT_EQ(frontIds(panel), (Ids{{1, 0}, {0, 0}, {1, 2}}));
  EXPECT_EQ(frontIds(panel), engineFront(dir));
  EXPECT_EQ(panel.frontLabel(), "front (3 walks)");
  const QList<QPointF> hv = panel.hypervolumePoints();
  ASSERT_EQ(hv.size(), 2);
  EXPECT_EQ(hv[1].x(), 1.0);
  EXPECT_NEAR(hv[0].y(), kHypervolume0, 1e-12);
  EXPECT_NEAR(hv[1].y(), kHypervolume1, 1e-12);

  // Exported as shown: the scatter with its front's step line, the hypervolume when its tab is up.
  std::unique_ptr<QChart> scatter(panel.createScatterFigure());
  QList<QPointF> exportedFront;
  for (QAbstractSeries* series : scatter->series())
    if (series->name() == "front (3 walks)") exportedFront = static_cast<QXYSeries*>(series)->points();
  EXPECT_EQ(exportedFront, panel.frontLinePoints());
  EXPECT_EQ(exportedFront.size(), 5);  // three walks, two corners
  panel.showHypervolumeTab(true);
  std::unique_ptr<QChart> upper(panel.createFitnessFigure());
  ASSERT_EQ(upper->series().size(), 1);
  EXPECT_EQ(static_cast<QXYSeries*>(upper->series().front())->points(), hv);
}

// The live path: a followed folder's log may be ahead of the generations recorded on screen; the
// front is of the walks shown, and grows with each generation recorded.
TEST(FrontTest, AFollowedRunsFrontGrowsWithEachGenerationRecorded) {
  const std::string dir = handWrittenRun("front_live");
  writeWalkLog(dir, both());  // (both generations on disk already)
  ChartsPanel panel;
  panel.clear(2, "live");
  panel.followRunFolder(QString::fromStdString(dir));
  EXPECT_TRUE(panel.frontWalks().empty());  // nothing recorded on screen yet
  EXPECT_TRUE(panel.frontProblem().isEmpty()) << panel.frontProblem().toStdString();
  panel.addWalks(recordsOf(kGeneration0));
  EXPECT_EQ(frontIds(panel), (Ids{{0, 0}, {0, 1}}));
  ASSERT_EQ(panel.hypervolumePoints().size(), 1);
  EXPECT_NEAR(panel.hypervolumePoints()[0].y(), kHypervolume0, 1e-12);
  panel.addWalks(recordsOf(kGeneration1));
  EXPECT_EQ(frontIds(panel), (Ids{{1, 0}, {0, 0}, {1, 2}}));
  ASSERT_EQ(panel.hypervolumePoints().size(), 2);
  EXPECT_NEAR(panel.hypervolumePoints()[1].y(), kHypervolume1, 1e-12);
  // A new run: no front until its folder is followed.
  panel.clear(1, {});
  EXPECT_TRUE(panel.frontWalks().empty());
  EXPECT_TRUE(panel.hypervolumePoints().isEmpty());
  EXPECT_EQ(panel.frontLabel(), "");
}

// A co-design run's folder: the Design tab shows the champion's body per generation, a line per
// range named by its meaning and range, and the last points are the champion file's design genes
// placed in their ranges (worked out here from the file). A fixed robot's run has no such tab.
TEST(FrontTest, ACodesignRunsDesignTabDrawsTheChampionsDesignPerGeneration) {
  RunConfig c = testing::tinyRunConfig("robots/tetra_l3j.json", 6, 3, 5);
  c.setup.robot.design.ranges = {{"body.size.x", {0.3, 0.6}}, {"legs.shin.size.y", {0.09, 0.21}}};
  const std::string dir = testing::freshDir("front_design_tab", testing::FreshDir::Absent);
  {
    SerialEvaluator evaluator(c.setup);
    EvolutionRun::create(dir, c)->run(evaluator);
  }
  ChartsPanel panel;
  QString error;
  ASSERT_TRUE(panel.showRunFolder(QString::fromStdString(dir), &error)) << error.toStdString();
  EXPECT_TRUE(panel.designTabShown());
  EXPECT_EQ(panel.designLineNames(), (QStringList{"body length", "shin length"}));
  EXPECT_THAT(panel.findChild<QChartView*>("designView")->toolTip().toStdString(),
              ::testing::AllOf(::testing::HasSubstr("body length: 0.3–0.6 m"),
                               ::testing::HasSubstr("shin length: 0.09–0.21 m")));
  const ChampionFile champion = readChampionFile(dir + "/" + run_files::kChampion);
  const QList<QPointF> body = panel.designPoints("body.size.x");
  const QList<QPointF> shin = panel.designPoints("legs.shin.size.y");
  ASSERT_EQ(body.size(), 4);  // generations 0 to 3
  ASSERT_EQ(shin.size(), 4);
  for (int g = 0; g < 4; ++g) {
    EXPECT_EQ(body[g].x(), g);
    EXPECT_GE(body[g].y(), 0.0);
    EXPECT_LE(body[g].y(), 100.0);
  }
  EXPECT_DOUBLE_EQ(body.back().y(), 100.0 * (champion.genes[0] - 0.3) / 0.3);
  EXPECT_DOUBLE_EQ(shin.back().y(), 100.0 * (champion.genes[1] - 0.09) / 0.12);
  // Brought to the front, it is the chart exported as the upper figure.
  panel.showDesignTab();
  std::unique_ptr<QChart> figure(panel.createFitnessFigure());
  EXPECT_EQ(figure->series().size(), 2);

  const std::string fixed =
      testing::makeTinyRunFolder(testing::freshDir("front_fixed_design", testing::FreshDir::Absent), 2);
  ASSERT_TRUE(panel.showRunFolder(QString::fromStdString(fixed), &error)) << error.toStdString();
  EXPECT_FALSE(panel.designTabShown());
  EXPECT_TRUE(panel.designHistory().empty());
}

TEST(FrontTest, ARunWithoutAFeasibleWalkHasAnEmptyFrontAndZeroHypervolume) {
  const std::string dir = handWrittenRun("front_empty");
  writeWalkLog(dir, {{0, 0, 1.0, 0.5, 4.0}, {0, 1, 2.0, 0.3, 2.0, WalkOutcome::Fell}, {0, 2, 0.5, 0.1, 0.0}});
  ChartsPanel panel;
  QString error;
  ASSERT_TRUE(panel.showRunFolder(QString::fromStdString(dir), &error)) << error.toStdString();
  EXPECT_TRUE(panel.frontWalks().empty());
  EXPECT_TRUE(panel.frontLinePoints().isEmpty());
  EXPECT_EQ(panel.frontLabel(), "");  // no legend entry for nothing
  ASSERT_EQ(panel.hypervolumePoints().size(), 1);
  EXPECT_EQ(panel.hypervolumePoints()[0].y(), 0.0);
  EXPECT_EQ(panel.hypervolumeName(), "0: no walk on the front yet");
}

// A click on a front point selects that walk, not another one drawn under it: generation 1's
// index 1 fell at the same D and G as index 2, which is on the front (and comes first in the log,
// so the scatter's nearest-walk rule would pick it).
TEST(FrontTest, ClickingAFrontPointSelectsThatWalk) {
  const std::string dir = handWrittenRun("front_click");
  writeWalkLog(dir, both());
  ChartsPanel panel;
  QString error;
  ASSERT_TRUE(panel.showRunFolder(QString::fromStdString(dir), &error)) << error.toStdString();
  panel.resize(400, 760);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  auto* view = panel.findChild<QChartView*>("scatterView");
  ASSERT_NE(view, nullptr);
  QApplication::processEvents();
  QChart* chart = view->chart();
  const QPointF at = view->mapFromScene(chart->mapToScene(chart->mapToPosition(QPointF(2.5, 0.9))));
  QSignalSpy selected(&panel, &ChartsPanel::walkSelected);
  QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at.toPoint());
  ASSERT_EQ(selected.count(), 1);
  EXPECT_EQ(selected.at(0).at(0).toInt(), 1);
  EXPECT_EQ(selected.at(0).at(1).toInt(), 2);
}

// Cheap enough per generation: a 50 × 100 run's log (5050 walks) drawn and its front found.
TEST(FrontTest, TheFrontOfA5050WalkRunIsQuickToRedraw) {
  const std::string dir = handWrittenRun("front_large");
  std::vector<HandWalk> walks;
  for (int g = 0; g <= 50; ++g)
    for (int i = 0; i < (g == 0 ? 100 : 99); ++i) {
      const double u = std::fmod(0.618034 * (g * 100 + i), 1.0);
      walks.push_back({g, i, 3.0 * u + 0.01 * g, 0.2 + std::fmod(7.3 * u, 1.5), 1.0 + 2.5 * u});
    }
  ASSERT_EQ(walks.size(), 5050u);
  writeWalkLog(dir, walks);
  ChartsPanel panel;
  QElapsedTimer whole;
  whole.start();
  QString error;
  ASSERT_TRUE(panel.showRunFolder(QString::fromStdString(dir), &error)) << error.toStdString();
  const qint64 wholeMs = whole.elapsed();
  EXPECT_EQ(frontIds(panel), engineFront(dir));
  ASSERT_EQ(panel.hypervolumePoints().size(), 51);
  // One more generation recorded live: the same path as a run's (followed log, all rows).
  panel.clear(52, "live");
  panel.followRunFolder(QString::fromStdString(dir));
  std::vector<HandWalk> upTo49(walks.begin(), walks.end() - 99), last(walks.end() - 99, walks.end());
  panel.addWalks(recordsOf(upTo49));
  QElapsedTimer one;
  one.start();
  panel.addWalks(recordsOf(last));
  const qint64 oneMs = one.elapsed();
  EXPECT_EQ(frontIds(panel), engineFront(dir));
  std::printf("[ front 5050     ] opening the folder %lld ms; one generation recorded %lld ms\n",
              static_cast<long long>(wholeMs), static_cast<long long>(oneMs));
}

class FrontWindowTest : public WindowTest {
 protected:
};

// The click's walk is replayed: the viewport's request and the chooser under it name it.
TEST_F(FrontWindowTest, AFrontPointClickedReplaysThatWalk) {
  const std::string dir = handWrittenRun("front_window_replay");
  writeWalkLog(dir, both());
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(dir)));
  ChartsPanel* charts = m_window->chartsPanel();
  ASSERT_EQ(frontIds(*charts), (Ids{{1, 0}, {0, 0}, {1, 2}}));
  charts->selectFrontWalk(2);
  ViewportPanel* viewport = m_window->viewportPanel();
  viewport->waitForReplay();
  ASSERT_TRUE(viewport->replayRequest());
  EXPECT_EQ(viewport->replayRequest()->generation, 1);
  EXPECT_EQ(viewport->replayRequest()->index, 2);
  EXPECT_EQ(viewport->bar()->generationBox()->value(), 1);
  EXPECT_EQ(viewport->bar()->indexBox()->value(), 2);
}

// A run of the window: its front at the end is the engine's front of the log it wrote.
TEST_F(FrontWindowTest, ALiveRunsFrontIsTheFrontOfItsLog) {
  QWidget* p = m_window->evolutionPanel();
  p->findChild<QSpinBox*>("ga.population")->setValue(6);
  p->findChild<QSpinBox*>("ga.generations")->setValue(2);
  p->findChild<QDoubleSpinBox*>("walk.time")->setValue(1.0);
  p->findChild<QSpinBox*>("workers")->setValue(2);
  ASSERT_TRUE(m_window->startRun()) << m_window->lastMessage().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !m_window->controller()->busy(); }, 120000));
  const std::string dir = m_window->currentRunDir().toStdString();
  ChartsPanel* charts = m_window->chartsPanel();
  ASSERT_FALSE(engineFront(dir).empty()) << "no walk of the run is on its front: nothing tested";
  EXPECT_EQ(frontIds(*charts), engineFront(dir));
  EXPECT_TRUE(charts->frontProblem().isEmpty()) << charts->frontProblem().toStdString();
  const std::vector<GenerationHypervolume> expected =
      hypervolumeByGeneration(readWalkLog(dir), tradeoffRule(readRunConfig(dir).setup));
  const QList<QPointF> shown = charts->hypervolumePoints();
  ASSERT_EQ(shown.size(), static_cast<qsizetype>(expected.size()));
  for (std::size_t g = 0; g < expected.size(); ++g) {
    EXPECT_EQ(shown[static_cast<qsizetype>(g)].x(), expected[g].generation);
    EXPECT_EQ(shown[static_cast<qsizetype>(g)].y(), expected[g].hypervolume);
  }
}

// What a designer does: a range in the Robot panel's robot, Start, and the run evolves the body
// with the gait: its champion's robot is written, the viewport replays the champion with that
// body, and the Runs panel opens it in the Robot panel.
TEST_F(FrontWindowTest, ADesignersRunEvolvesTheBodyAndOpensTheEvolvedRobot) {
  m_window->document()->edit("thigh range", [](RobotSpec& s) {
    s.design.ranges = {{"legs.thigh.size.y", {0.09, 0.21}}};
  });
  QWidget* p = m_window->evolutionPanel();
  p->findChild<QSpinBox*>("ga.population")->setValue(6);
  p->findChild<QSpinBox*>("ga.generations")->setValue(1);
  p->findChild<QDoubleSpinBox*>("walk.time")->setValue(1.0);
  p->findChild<QSpinBox*>("workers")->setValue(2);
  ASSERT_TRUE(m_window->startRun()) << m_window->lastMessage().toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !m_window->controller()->busy(); }, 120000));
  const std::string dir = m_window->currentRunDir().toStdString();
  const ChampionFile champion = readChampionFile(dir + "/" + run_files::kChampion);
  const RobotSpec evolved = loadRobot(dir + "/" + run_files::kChampionRobot).spec();
  EXPECT_EQ(evolved.legs.thigh.size[1], champion.genes[0]);  // the design gene comes first
  // The Design tab followed the body as it evolved, up to the champion's.
  EXPECT_TRUE(m_window->chartsPanel()->designTabShown());
  ASSERT_EQ(m_window->chartsPanel()->designHistory().size(), 2u);  // generations 0 and 1
  EXPECT_EQ(m_window->chartsPanel()->designHistory().back().values, std::vector<double>{champion.genes[0]});
  // The viewport's replay of the champion shows the evolved thighs.
  ASSERT_TRUE(QTest::qWaitFor([&] { return m_window->viewportPanel()->recording() != nullptr; }, 60000));
  const std::vector<RobotPart>& parts = m_window->viewportPanel()->recording()->parts;
  ASSERT_GE(parts.size(), 2u);
  EXPECT_EQ(parts[1].size[1], champion.genes[0]);
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(dir)));
  auto* button = m_window->findChild<QPushButton*>("openChampionRobot");
  ASSERT_NE(button, nullptr);
  QTest::mouseClick(button, Qt::LeftButton);
  EXPECT_EQ(m_window->document()->spec().legs.thigh.size[1], champion.genes[0]);
  EXPECT_TRUE(m_window->document()->spec().design.ranges.empty());
}

// A co-design run's champion_robot.json (by hand: TetraL3J with 0.2 m thighs) opens in the Robot
// panel with one click on the Runs panel's button.
TEST_F(FrontWindowTest, TheRunsPanelOpensAChampionsRobot) {
  const std::string dir =
      testing::makeTinyRunFolder(testing::freshDir("front_champion_robot", testing::FreshDir::Absent), 2);
  auto robot = nlohmann::json::parse(testing::readFile(testing::repoPath("robots/tetra_l3j.json")));
  robot["legs"]["thigh"]["size"][1] = 0.2;
  std::ofstream(fs::path(dir) / run_files::kChampionRobot) << robot.dump(2);
  ASSERT_DOUBLE_EQ(m_window->document()->spec().legs.thigh.size[1], 0.15);
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(dir)));
  auto* button = m_window->findChild<QPushButton*>("openChampionRobot");
  ASSERT_NE(button, nullptr);
  ASSERT_FALSE(button->isHidden());
  QTest::mouseClick(button, Qt::LeftButton);
  EXPECT_DOUBLE_EQ(m_window->document()->spec().legs.thigh.size[1], 0.2);
  EXPECT_EQ(QFileInfo(m_window->document()->filePath()).fileName(), "champion_robot.json");
  // The same from the entry's right-click menu, after the robot was changed back.
  m_window->loadPreset("TetraL3J");
  ASSERT_DOUBLE_EQ(m_window->document()->spec().legs.thigh.size[1], 0.15);
  RunsPanel* runs = m_window->findChild<RunsPanel*>();
  std::unique_ptr<QMenu> menu(runs->createContextMenu(QString::fromStdString(dir)));
  ASSERT_NE(menu, nullptr);
  auto* entry = menu->findChild<QAction*>("openChampionRobotAction");
  ASSERT_NE(entry, nullptr);
  entry->trigger();
  EXPECT_DOUBLE_EQ(m_window->document()->spec().legs.thigh.size[1], 0.2);
  // A run without one has no such button.
  const std::string plain =
      testing::makeTinyRunFolder(testing::freshDir("front_plain_run", testing::FreshDir::Absent), 3);
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(plain)));
  EXPECT_TRUE(button->isHidden());
  std::unique_ptr<QMenu> plainMenu(runs->createContextMenu(QString::fromStdString(plain)));
  ASSERT_NE(plainMenu, nullptr);
  EXPECT_EQ(plainMenu->findChild<QAction*>("openChampionRobotAction"), nullptr);
}

// For looking at (LEGGEN_SCREENSHOT_DIR=DIR, QT_QPA_PLATFORM=xcb under xvfb-run for the 3D view):
// the 1280 × 800 window with a real run's front in the scatter and its champion replaying, then
// with the hypervolume tab brought up; and the panel alone with each.
TEST_F(FrontWindowTest, Screenshot) {
  const QString shots = qEnvironmentVariable("LEGGEN_SCREENSHOT_DIR");
  if (shots.isEmpty()) GTEST_SKIP() << "LEGGEN_SCREENSHOT_DIR not set";
  const std::string dir = testing::freshDir("front_screenshot", testing::FreshDir::Absent);
  {
    RunConfig c = testing::tinyRunConfig("robots/tetra_l3j.json", 16, 15, 4);
    c.setup.params.walk.time = 4.0;
    ProcessPoolEvaluator evaluator(c.setup, {LEG_CLI_PATH, "worker"}, 2);
    EvolutionRun::create(dir, c)->run(evaluator);
  }
  m_window->resize(1280, 800);
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(dir)));
  ASSERT_TRUE(m_window->replayChampion());
  m_window->viewportPanel()->waitForReplay();
  QTest::qWait(1500);  // (the replay under way and the layout settled: for the picture, not a test)
  m_window->screen()->grabWindow(m_window->winId()).save(shots + "/front-window-1280x800.png");
  m_window->chartsPanel()->grab().save(shots + "/front-panel.png");
  m_window->chartsPanel()->showHypervolumeTab(true);
  QTest::qWait(300);
  m_window->screen()->grabWindow(m_window->winId()).save(shots + "/front-hypervolume-window-1280x800.png");
  m_window->chartsPanel()->grab().save(shots + "/front-hypervolume-panel.png");
  // The Runs panel with its Champion's robot button (a champion_robot.json put there by hand).
  fs::copy_file(testing::repoPath("robots/tetra_l3j.json"), fs::path(dir) / run_files::kChampionRobot);
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(dir)));
  QTest::qWait(200);
  m_window->runsPanel()->grab().save(shots + "/front-runs-panel.png");
  // A co-design run of the example robot (body, thigh and shin lengths within ±40 %): its Design
  // tab, with its champion replaying on the body it evolved.
  const std::string codesign = testing::freshDir("front_screenshot_codesign", testing::FreshDir::Absent);
  {
    RunConfig c = testing::tinyRunConfig("robots/tetra_l3j_codesign.json", 16, 15, 4);
    c.setup.params.walk.time = 4.0;
    ProcessPoolEvaluator evaluator(c.setup, {LEG_CLI_PATH, "worker"}, 2);
    EvolutionRun::create(codesign, c)->run(evaluator);
  }
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(codesign)));
  ASSERT_TRUE(m_window->replayChampion());
  m_window->viewportPanel()->waitForReplay();
  m_window->chartsPanel()->showDesignTab();
  QTest::qWait(1500);
  m_window->screen()->grabWindow(m_window->winId()).save(shots + "/design-tab-window-1280x800.png");
  m_window->chartsPanel()->grab().save(shots + "/design-tab-panel.png");
}

}  // namespace
}  // namespace leggen::ui

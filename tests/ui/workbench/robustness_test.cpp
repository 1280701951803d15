// The Robustness panel (under the offscreen platform): a champion evolved here at a tiny budget,
// measured in the panel on `leggen-cli worker` processes, gives what runRobustness gives on a
// SerialWalkPool and the rows `leggen-cli robustness` writes; the table has a row per group the
// world varies; Stop ends the walk processes and leaves the panel ready; a world without a
// perturbation set and a damaged world file are refused with a message naming the file. With
// LEGGEN_SCREENSHOT_DIR set it saves the window with the panel, and the panel with each figure.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>

#include <cctype>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "leggen/replay/replay_source.h"
#include "leggen/run/evolution_run.h"
#include "leggen/run/robustness.h"
#include "leggen/run/walk_pool.h"
#include "leggen/sim/world_spec.h"
#include "shell_run.h"
#include "test_support.h"
#include "viewport/elided_label.h"
#include "viewport/viewport_panel.h"
#include "window_test_fixture.h"
#include "workbench/charts_panel.h"
#include "workbench/evolution_panel.h"
#include "workbench/main_window.h"
#include "workbench/robot_presets.h"
#include "workbench/robustness_panel.h"
#include "workbench/robustness_worker.h"

namespace leggen::ui {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string worldPath(const char* name) {
  return testing::repoPath(std::string("resources/worlds/") + name + ".json");
}

// A process that has ended and been reaped is gone; one still running (or a zombie) is not.
bool processGone(qint64 pid) { return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

class WorkbenchRobustnessTest : public WindowTest {
 protected:
  // One tiny champion for every test: TetraL3J, Angles, 4 × 2 generations of 3 s walks.
  static void SetUpTestSuite() {
    // (cleaned, as the window names a folder it opens). CTest runs each test in a process of its
    // own, several at once: the folder is named after the tests this process runs (the filter).
    std::string tests = ::testing::GTEST_FLAG(filter);
    for (char& ch : tests)
      if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    s_run = QDir::cleanPath(QString::fromStdString(testing::freshDir("workbench_robustness_run_" + tests,
                                                                     testing::FreshDir::Absent)))
                .toStdString();
    RunConfig c;
    c.setup.robot = robotPreset("TetraL3J");
    c.setup.robotSource = "robots/tetra_l3j.json";
    c.setup.params = defaultParams();
    c.setup.params.optimizer.ga.population = 4;
    c.setup.params.optimizer.ga.generations = 1;
    c.setup.params.walk.time = 3.0;
    c.seed = 3;
    auto run = EvolutionRun::create(s_run, c);
    SerialEvaluator evaluator(c.setup);
    run->run(evaluator);
  }

  void SetUp() override {
    WindowTest::SetUp();
    if (HasFatalFailure()) return;
    m_panel = m_window->robustnessPanel();
    ASSERT_NE(m_panel, nullptr);
    m_panel->controller()->setWorkerProgram(QStringLiteral(LEG_CLI_PATH));
    m_window->evolutionPanel()->findChild<QSpinBox*>("workers")->setValue(2);
  }

  template <class W>
  W* child(const char* name) {
    auto* w = m_panel->findChild<W*>(name);
    EXPECT_NE(w, nullptr) << name;
    return w;
  }
  // For looking at (LEGGEN_SCREENSHOT_DIR=DIR): the panel as it is now, at the width it has in a
  // 1280 × 800 window.
  void screenshot(const QString& name) {
    const QString dir = qEnvironmentVariable("LEGGEN_SCREENSHOT_DIR");
    if (dir.isEmpty()) return;
    m_window->resize(1280, 800);
    m_window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
    m_window->findChild<QDockWidget*>("robustnessDock")->raise();
    QTest::qWait(200);
    m_panel->grab().save(dir + "/" + name + ".png");
  }
  bool waitUntilIdle(int ms) {
    return QTest::qWaitFor([&] { return !m_panel->busy(); }, ms);
  }
  QStringList tableColumn(int column, int role = Qt::DisplayRole) {
    auto* table = child<QTableWidget>("summary");
    QStringList texts;
    for (int r = 0; r < table->rowCount(); ++r) texts << table->item(r, column)->data(role).toString();
    return texts;
  }

  static std::string s_run;
  RobustnessPanel* m_panel = nullptr;
};
std::string WorkbenchRobustnessTest::s_run;

TEST_F(WorkbenchRobustnessTest, OffersThePerturbedPresetsAndTenTrials) {
  auto* world = child<QComboBox>("robustnessWorld");
  QStringList texts;
  for (int i = 0; i < world->count(); ++i) texts << world->itemText(i);
  EXPECT_EQ(texts, QStringList({"perturbed", "rough perturbed", "Open world file…"}));
  EXPECT_EQ(m_panel->worldFile(),
            QFileInfo(QString::fromStdString(worldPath("perturbed"))).canonicalFilePath());
  EXPECT_EQ(child<QSpinBox>("trials")->value(), 10);
  EXPECT_TRUE(child<QPushButton>("run")->isEnabled());
  EXPECT_FALSE(child<QPushButton>("stop")->isEnabled());
  EXPECT_FALSE(child<QPushButton>("save")->isEnabled());
  // The panel is a dock of its own, listed in the View menu, beside the Run menu's action.
  auto* dock = m_window->findChild<QDockWidget*>("robustnessDock");
  ASSERT_NE(dock, nullptr);
  EXPECT_EQ(dock->widget(), m_panel);
  ASSERT_NE(m_window->robustnessAction(), nullptr);
  EXPECT_EQ(m_window->robustnessAction()->text(), "&Robustness…");
}

// Nothing shown: Robustness… says why, and Run refuses.
TEST_F(WorkbenchRobustnessTest, WithoutAChampionItSaysWhy) {
  EXPECT_FALSE(m_window->measureRobustness());
  EXPECT_TRUE(m_panel->messageIsError());
  EXPECT_THAT(m_panel->message().toStdString(), HasSubstr("No run yet"));
  EXPECT_FALSE(m_panel->run());
  EXPECT_THAT(m_panel->message().toStdString(), HasSubstr("No champion to measure"));
  EXPECT_FALSE(m_panel->busy());
  screenshot("robustness-panel-no-champion");
}

// The panel's measurement is the engine's: the same subject (the run's champion, named by its
// folder as `leggen-cli robustness DIR` names it), world and trials give the same walks, summary
// and table as runRobustness on a SerialWalkPool, and Save… writes the rows the command writes.
TEST_F(WorkbenchRobustnessTest, MeasuresTheChampionAsTheCommandDoes) {
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(s_run)));
  ASSERT_TRUE(m_window->measureRobustness()) << m_panel->message().toStdString();
  ASSERT_TRUE(m_panel->subject());
  EXPECT_EQ(m_panel->subject()->name, s_run);
  // Shown by the folder's name (the whole path in its tooltip), with its robot and method.
  auto* shown = m_panel->findChild<ElidedLabel*>("subject");
  EXPECT_EQ(shown->text(), QFileInfo(QString::fromStdString(s_run)).fileName() + " · TetraL3J angles");
  EXPECT_EQ(shown->toolTip(), QString::fromStdString(s_run));
  child<QSpinBox>("trials")->setValue(2);
  QSignalSpy pids(m_panel->controller(), &RobustnessController::workersStarted);
  QTest::mouseClick(child<QPushButton>("run"), Qt::LeftButton);
  EXPECT_TRUE(m_panel->busy());
  EXPECT_FALSE(child<QPushButton>("run")->isEnabled());
  EXPECT_TRUE(child<QPushButton>("stop")->isEnabled());
  ASSERT_TRUE(waitUntilIdle(120000));
  ASSERT_FALSE(m_panel->messageIsError()) << m_panel->message().toStdString();
  ASSERT_EQ(pids.count(), 1);
  EXPECT_EQ(pids.at(0).at(0).value<QVector<qint64>>().size(), 2);  // the Evolution panel's workers

  // The same measurement, made here independently.
  const std::vector<RobustnessSubject> subjects = robustnessSubjects(s_run);
  RobustnessRequest request;
  request.world = readWorldSpec(worldPath("perturbed"));
  request.trials = 2;
  SerialWalkPool serial;
  const std::vector<RobustnessWalk> walks = runRobustness(subjects, request, serial);
  EXPECT_EQ(robustnessWalksCsv(subjects, m_panel->walks()), robustnessWalksCsv(subjects, walks));
  const std::vector<RobustnessSummary> summaries = summarizeRobustness(subjects, walks);
  EXPECT_EQ(robustnessSummaryCsv(m_panel->summaries()), robustnessSummaryCsv(summaries));

  // A row per group the world varies: nominal, each kind, all.
  QStringList groups;
  for (const std::string& g : robustnessGroups(request.world)) groups << QString::fromStdString(g);
  EXPECT_EQ(tableColumn(0, Qt::UserRole), groups);  // (shown short, as on the figure's axis)
  EXPECT_TRUE(tableColumn(0).contains("torque"));
  EXPECT_EQ(groups.first(), "nominal");
  EXPECT_EQ(groups.last(), "all");
  EXPECT_GT(groups.size(), 3);
  ASSERT_EQ(summaries.size(), static_cast<std::size_t>(groups.size()));
  for (int r = 0; r < groups.size(); ++r) {
    const RobustnessSummary& s = summaries[static_cast<std::size_t>(r)];
    EXPECT_EQ(tableColumn(1)[r], QString::number(s.walks));
    EXPECT_EQ(tableColumn(3)[r], QString::number(s.fitness.median, 'f', 3));
    EXPECT_EQ(tableColumn(5)[r], QString::number(s.fitness.worst, 'f', 3));
    EXPECT_EQ(tableColumn(6)[r], QString::number(s.distance.median, 'f', 3));
    EXPECT_EQ(tableColumn(7)[r], QString::number(s.instability.median, 'f', 3));
  }
  EXPECT_EQ(tableColumn(1).first(), "1");
  EXPECT_EQ(tableColumn(1).last(), "2");

  // The figures: F per group, then F against each kind's size (the terrain's seed has none).
  auto* figure = child<QComboBox>("figure");
  ASSERT_GE(figure->count(), 2);
  EXPECT_THAT(figure->itemText(0).toStdString(), HasSubstr("F per group"));
  auto* view = child<QChartView>("chartView");
  for (int i = 0; i < figure->count(); ++i) {
    figure->setCurrentIndex(i);
    EXPECT_FALSE(view->chart()->series().isEmpty()) << figure->itemText(i).toStdString();
  }

  // Save… as the command writes: walks.csv byte for byte, summary.csv, world.json and figures.
  const QString out = m_tmp.filePath("saved");
  m_panel->setFolderChooser([out] { return out; });
  QTest::mouseClick(child<QPushButton>("save"), Qt::LeftButton);
  EXPECT_FALSE(m_panel->messageIsError()) << m_panel->message().toStdString();
  const std::string cliOut = testing::freshDir("workbench_robustness_cli", testing::FreshDir::Absent);
  const testing::ShellRun cli =
      testing::runInShell(std::string(LEG_CLI_PATH) + " robustness " + s_run + " --world " +
                          worldPath("perturbed") + " --trials 2 --workers 1 --no-figures --out " + cliOut);
  ASSERT_EQ(cli.status, 0) << cli.output;
  const fs::path saved = out.toStdString();
  EXPECT_EQ(testing::readFile(saved / "walks.csv"), testing::readFile(fs::path(cliOut) / "walks.csv"));
  EXPECT_EQ(testing::readFile(saved / "summary.csv"), testing::readFile(fs::path(cliOut) / "summary.csv"));
  EXPECT_EQ(testing::readFile(saved / "world.json"), testing::readFile(fs::path(cliOut) / "world.json"));
  int pngs = 0, svgs = 0;
  for (const auto& f : fs::directory_iterator(saved / "figures"))
    (f.path().extension() == ".png" ? pngs : svgs) += 1;
  EXPECT_EQ(pngs, figure->count());
  EXPECT_EQ(svgs, figure->count());
  EXPECT_TRUE(fs::exists(saved / "figures" / "fitness_by_perturbation_TetraL3J_angles.png"));

  // For looking at (LEGGEN_SCREENSHOT_DIR=DIR): the window with the panel, and the panel with
  // each figure.
  const QString dir = qEnvironmentVariable("LEGGEN_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  m_window->resize(1280, 800);
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  m_window->findChild<QDockWidget*>("robustnessDock")->raise();
  for (int i = 0; i < figure->count(); ++i) {
    figure->setCurrentIndex(i);
    QTest::qWait(200);
    if (i == 0) {
      // The champion replaying in the viewport beside it; the screen's pixels (the viewport's
      // OpenGL frame included).
      ASSERT_TRUE(m_window->replayChampion());
      m_window->viewportPanel()->waitForReplay();
      QTest::qWait(1500);
      m_window->screen()->grabWindow(m_window->winId()).save(dir + "/robustness-window-1280x800.png");
    }
    m_panel->grab().save(dir + QString("/robustness-panel-figure%1.png").arg(i));
  }
}

// The walk picked in the scatter (or by generation and index) is what Robustness… measures.
TEST_F(WorkbenchRobustnessTest, MeasuresTheWalkPickedInTheScatter) {
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(s_run)));
  ASSERT_FALSE(m_window->chartsPanel()->walks().empty());
  const WalkRecord picked = m_window->chartsPanel()->walks().back();  // (a walk with a row)
  emit m_window->chartsPanel()->walkSelected(picked.generation, picked.index);
  ASSERT_TRUE(m_window->measureRobustness()) << m_panel->message().toStdString();
  const ReplayRequest walk = individualReplay(s_run, picked.generation, picked.index);
  ASSERT_TRUE(m_panel->subject());
  EXPECT_THAT(
      m_panel->subject()->name,
      HasSubstr(
          QString("generation %1 individual %2").arg(picked.generation).arg(picked.index).toStdString()));
  EXPECT_EQ(m_panel->subject()->genes, walk.genes);
  EXPECT_EQ(m_panel->subject()->label, "TetraL3J angles");
  // The champion again, once it is replayed.
  ASSERT_TRUE(m_window->replayChampion());
  ASSERT_TRUE(m_window->measureRobustness());
  EXPECT_EQ(m_panel->subject()->name, s_run);
}

// Stop in the middle: the walk processes end at once and the panel can measure again.
TEST_F(WorkbenchRobustnessTest, StopEndsTheWalkProcessesAndLeavesThePanelReady) {
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(s_run)));
  ASSERT_TRUE(m_window->measureRobustness());
  child<QSpinBox>("trials")->setValue(300);  // some 2700 walks: tens of seconds
  QSignalSpy pids(m_panel->controller(), &RobustnessController::workersStarted);
  ASSERT_TRUE(m_panel->run());
  auto* progress = child<QProgressBar>("progress");
  ASSERT_TRUE(QTest::qWaitFor([&] { return progress->value() >= 3; }, 60000));
  screenshot("robustness-panel-running");
  ASSERT_EQ(pids.count(), 1);
  const QVector<qint64> workers = pids.at(0).at(0).value<QVector<qint64>>();
  ASSERT_EQ(workers.size(), 2);
  for (const qint64 pid : workers) EXPECT_FALSE(processGone(pid)) << pid;
  // Stop does not wait for the walks in flight (a 2700-walk measurement would take tens of
  // seconds more); the bound here is only a timeout for a loaded machine.
  QTest::mouseClick(child<QPushButton>("stop"), Qt::LeftButton);
  ASSERT_TRUE(waitUntilIdle(30000));
  for (const qint64 pid : workers) EXPECT_TRUE(processGone(pid)) << pid;
  EXPECT_LT(progress->value(), progress->maximum());
  EXPECT_THAT(m_panel->message().toStdString(), HasSubstr("Stopped"));
  EXPECT_TRUE(m_panel->walks().empty());
  EXPECT_TRUE(child<QPushButton>("run")->isEnabled());
  EXPECT_FALSE(child<QPushButton>("stop")->isEnabled());
  EXPECT_FALSE(child<QPushButton>("save")->isEnabled());
  screenshot("robustness-panel-stopped");
  // Ready: a small measurement now runs to its end.
  child<QSpinBox>("trials")->setValue(1);
  ASSERT_TRUE(m_panel->run());
  ASSERT_TRUE(waitUntilIdle(60000));
  EXPECT_FALSE(m_panel->messageIsError()) << m_panel->message().toStdString();
  EXPECT_EQ(tableColumn(0, Qt::UserRole).first(), "nominal");
}

// A world to measure on must have a perturbation set; a damaged file is refused with its problem.
TEST_F(WorkbenchRobustnessTest, RefusesAWorldWithoutPerturbationsAndABadFile) {
  const QString before = m_panel->worldFile();
  auto* world = child<QComboBox>("robustnessWorld");
  m_panel->setWorldFileChooser([] { return QString::fromStdString(worldPath("rough_1cm")); });
  world->setCurrentIndex(world->count() - 1);
  emit world->activated(world->count() - 1);
  EXPECT_TRUE(m_panel->messageIsError());
  EXPECT_THAT(m_panel->message().toStdString(), HasSubstr("resources/worlds/rough_1cm.json"));
  EXPECT_THAT(m_panel->message().toStdString(), HasSubstr("no perturbation set"));
  EXPECT_EQ(m_panel->worldFile(), before);  // unchanged

  const QString bad = m_tmp.filePath("bad_world.json");
  std::ofstream(bad.toStdString())
      << R"({"schema": "leggen.world/1", "name": "x", "ground": {"kind": "hill"}})";
  EXPECT_FALSE(m_panel->chooseWorldFile(bad));
  EXPECT_TRUE(m_panel->messageIsError());
  EXPECT_THAT(m_panel->message().toStdString(), HasSubstr("bad_world.json"));
  EXPECT_THAT(m_panel->message().toStdString(), HasSubstr("ground.kind"));
  EXPECT_EQ(m_panel->worldFile(), before);
  screenshot("robustness-panel-bad-world");

  // A file of one's own with a perturbation set is taken, and listed.
  const QString own = m_tmp.filePath("own.json");
  std::ofstream(own.toStdString()) << R"({"schema": "leggen.world/1", "name": "my pushes",
    "perturbations": {"seed": 4, "friction_scale": [0.7, 1.0]}})";
  EXPECT_TRUE(m_panel->chooseWorldFile(own)) << m_panel->message().toStdString();
  EXPECT_EQ(world->currentText(), "my pushes");
  EXPECT_EQ(m_panel->worldFile(), QFileInfo(own).canonicalFilePath());

  // The file changed to one without a set between the choice and Run: refused at Run.
  ASSERT_TRUE(m_window->openRunFolder(QString::fromStdString(s_run)));
  ASSERT_TRUE(m_window->measureRobustness());
  std::ofstream(own.toStdString()) << R"({"schema": "leggen.world/1", "name": "my pushes"})";
  EXPECT_FALSE(m_panel->run());
  EXPECT_FALSE(m_panel->busy());
  EXPECT_THAT(m_panel->message().toStdString(), HasSubstr("no perturbation set"));
}

}  // namespace
}  // namespace leggen::ui

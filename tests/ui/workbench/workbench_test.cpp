// The workbench (ui/workbench) under QT_QPA_PLATFORM=offscreen: the robot form edits the document
// through undo commands, invalid values are shown at their field and block Start, a bad robot
// file changes nothing, and runs started through EvolutionController fill the charts, keep the
// event loop turning, stop into resumable folders and write the same files as EvolutionRun.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyleOptionComboBox>
#include <QTabBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QToolTip>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBoxPlotSeries>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <map>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>

#include <iterator>
#include <sstream>
#include "leggen/control/genome_file.h"
#include "leggen/run/champion_file.h"

#include "charts/chart_style.h"
#include "leggen/robot/param_catalog.h"
#include "leggen/robot/robot_model.h"
#include "leggen/run/batch_report.h"
#include "leggen/run/evolution_run.h"
#include "shell_run.h"
#include "test_support.h"
#include "viewport/elided_label.h"
#include "viewport/readout.h"
#include "viewport/replay_bar.h"
#include "viewport/replay_player.h"
#include "viewport/viewport_panel.h"
#include "window_test_fixture.h"
#include "workbench/batch_dialog.h"
#include "workbench/charts_panel.h"
#include "workbench/command_line.h"
#include "workbench/documentation.h"
#include "workbench/evolution_controller.h"
#include "workbench/evolution_panel.h"
#include "workbench/figure_view.h"
#include "workbench/legend_strip.h"
#include "workbench/main_window.h"
#include "workbench/robot_panel.h"
#include "workbench/robot_presets.h"
#include "workbench/run_status_bar.h"
#include "workbench/runs_panel.h"
#include "workbench/shortcuts_dialog.h"

namespace leggen::ui {
namespace {

std::string readBytes(const QString& path) { return testing::readFile(path.toStdString()); }

int lineCount(const QString& path) {
  const std::string text = readBytes(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// The entry of `dir` in the Runs panel (its tooltip is the folder), or empty.
QString runsEntry(RunsPanel* panel, const QString& dir) {
  auto* tree = panel->findChild<QTreeWidget*>("runList");
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    if ((*it)->toolTip(0) == QDir(dir).absolutePath()) return (*it)->text(0);
  return {};
}

// Whether a Runs entry says its run is running, at generation `atLeast` or later (the folder is
// read when the entry is brought up to date, and the run may have walked on since the signal
// that asked for it), or walking its champion at the reference steps after its last generation.
bool saysRunning(const QString& entry, int atLeast) {
  if (entry.contains("running: the champion walked at the reference steps")) return true;
  const QRegularExpressionMatch m =
      QRegularExpression("running: generation (\\d+) being walked").match(entry);
  return m.hasMatch() && m.captured(1).toInt() >= atLeast;
}

class WorkbenchTest : public WindowTest {
 protected:
  // The window shown and active (it takes the keys), replaying a reference run's champion.
  void replayTheReferenceChampionInTheActiveWindow() {
    ASSERT_TRUE(m_window->openRunFolder(referenceRun(expectedConfig(4, 1, 1.0))));
    m_window->show();
    m_window->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(m_window.get()));
    ASSERT_TRUE(m_window->replayChampion());
    m_window->viewportPanel()->waitForReplay();
  }

  template <class Spin>
  Spin* field(QWidget* panel, const char* name) {
    auto* spin = panel->findChild<Spin*>(name);
    EXPECT_NE(spin, nullptr) << name;
    return spin;
  }
  // A tiny run: `population` individuals, `generations` bred after the first, 1 s walks.
  void setTinyRun(int population, int generations, double walkTime = 1.0, int workers = 2) {
    QWidget* p = m_window->evolutionPanel();
    field<QSpinBox>(p, "ga.population")->setValue(population);
    field<QSpinBox>(p, "ga.generations")->setValue(generations);
    field<QDoubleSpinBox>(p, "walk.time")->setValue(walkTime);
    field<QSpinBox>(p, "workers")->setValue(workers);
    field<QSpinBox>(p, "seed")->setValue(7);
  }
  // The configuration the window's run used, rebuilt independently of the window.
  RunConfig expectedConfig(int population, int generations, double walkTime) {
    RunConfig c;
    c.setup.robot = robotPreset("TetraL3J");
    c.setup.robotSource = "robots/tetra_l3j.json";
    c.setup.params = defaultParams();
    c.setup.params.optimizer.ga.population = population;
    c.setup.params.optimizer.ga.generations = generations;
    c.setup.params.walk.time = walkTime;
    c.setup.method = GaitMethod::Angles;
    c.setup.pattern = GaitPattern::Trot;
    c.seed = 7;
    return c;
  }
  // The same run made directly with EvolutionRun (in this thread, one walk at a time).
  QString referenceRun(const RunConfig& config) {
    const QString dir = m_tmp.filePath("reference");
    auto run = EvolutionRun::create(dir.toStdString(), config);
    SerialEvaluator evaluator(config.setup);
    run->run(evaluator);
    return dir;
  }
  bool waitForIdle(int timeoutMs) {
    return QTest::qWaitFor([&] { return !m_window->controller()->busy(); }, timeoutMs);
  }
};

TEST_F(WorkbenchTest, StartsWithTheDefaultRobotAndThePapersParameters) {
  EXPECT_EQ(m_window->document()->spec().name, "TetraL3J");
  EXPECT_EQ(robotToJsonText(m_window->document()->spec()), robotToJsonText(robotPreset("TetraL3J")));
  EXPECT_EQ(m_window->evolutionPanel()->params().optimizer, defaultParams().optimizer);
  EXPECT_TRUE(m_window->startProblems().isEmpty()) << m_window->startProblems().join("\n").toStdString();
  EXPECT_TRUE(m_window->startAction()->isEnabled());
  EXPECT_FALSE(m_window->document()->isModified());
}

TEST_F(WorkbenchTest, EditingAFieldChangesTheSpecAndUndoRestoresIt) {
  auto* mass = field<QDoubleSpinBox>(m_window->robotPanel(), "body.mass");
  ASSERT_NE(mass, nullptr);
  mass->setValue(5.5);
  EXPECT_DOUBLE_EQ(m_window->document()->spec().body.mass, 5.5);
  EXPECT_TRUE(m_window->document()->isModified());
  EXPECT_TRUE(m_window->isWindowModified());
  m_window->document()->undoStack()->undo();
  EXPECT_DOUBLE_EQ(m_window->document()->spec().body.mass, 4.0);
  EXPECT_DOUBLE_EQ(mass->value(), 4.0);  // the form follows the document
  EXPECT_FALSE(m_window->document()->isModified());
  m_window->document()->undoStack()->redo();
  EXPECT_DOUBLE_EQ(m_window->document()->spec().body.mass, 5.5);
}

// Every key is bound once (a key bound twice is ambiguous: Qt fires neither), Esc ends no run,
// and Undo/Redo work by keyboard while a robot field has the focus.
TEST_F(WorkbenchTest, ShortcutsAreUniqueAndUndoWorksFromAField) {
  std::map<QString, QString> owner;
  for (QAction* action : m_window->findChildren<QAction*>())
    for (const QKeySequence& key : action->shortcuts()) {
      const QString text = key.toString();
      EXPECT_EQ(owner.count(text), 0u)
          << text.toStdString() << " is bound to both " << owner[text].toStdString() << " and "
          << action->text().toStdString();
      owner[text] = action->text();
    }
  EXPECT_EQ(owner.count("Esc"), 0u);
  EXPECT_EQ(owner["Shift+F5"], m_window->stopAction()->text());
  EXPECT_EQ(owner["Ctrl+Shift+S"], QString("Save robot &as…"));

  m_window->show();
  m_window->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(m_window.get()));
  auto* mass = field<QDoubleSpinBox>(m_window->robotPanel(), "body.mass");
  m_window->findChild<QDockWidget*>("robotDock")->raise();
  mass->setFocus();
  ASSERT_TRUE(QTest::qWaitFor([&] { return mass->hasFocus(); }, 2000));
  mass->setValue(5.5);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_DOUBLE_EQ(m_window->document()->spec().body.mass, 4.0);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_DOUBLE_EQ(m_window->document()->spec().body.mass, 5.5);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Y, Qt::ControlModifier);
  EXPECT_DOUBLE_EQ(m_window->document()->spec().body.mass, 5.5);
}

TEST_F(WorkbenchTest, AnInvalidValueIsShownAtItsFieldAndBlocksStart) {
  auto* hipMin = field<QDoubleSpinBox>(m_window->robotPanel(), "legs.hip.limits_deg[0]");
  ASSERT_NE(hipMin, nullptr);
  hipMin->setValue(10.0);  // the range must include 0, the rest pose
  const QString error = m_window->robotPanel()->errorAt("legs.hip.limits_deg");
  EXPECT_TRUE(error.contains("must include 0")) << error.toStdString();
  EXPECT_FALSE(m_window->startRun());
  EXPECT_FALSE(m_window->controller()->busy());
  EXPECT_TRUE(m_window->lastMessage().contains("legs.hip.limits_deg"))
      << m_window->lastMessage().toStdString();
  // The status bar says why, not only that it cannot.
  EXPECT_THAT(m_window->statusBar()->currentMessage().toStdString(),
              ::testing::HasSubstr("The run cannot start: • robot: legs.hip.limits_deg: must include 0"));
  auto* box = m_window->findChild<QMessageBox*>("errorBox");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  box->close();
  // Undo makes it valid again.
  m_window->document()->undoStack()->undo();
  EXPECT_TRUE(m_window->robotPanel()->errorAt("legs.hip.limits_deg").isEmpty());
  EXPECT_TRUE(m_window->startProblems().isEmpty());
}

// A mass of 0 typed into its box stays there and is named at the field (it is not silently
// replaced by the old value), and Start is refused.
TEST_F(WorkbenchTest, AZeroMassIsKeptAndNamedAtItsField) {
  auto* mass = field<QDoubleSpinBox>(m_window->robotPanel(), "body.mass");
  mass->setValue(0.0);
  EXPECT_EQ(mass->value(), 0.0);
  EXPECT_EQ(m_window->document()->spec().body.mass, 0.0);
  EXPECT_THAT(m_window->robotPanel()->errorAt("body.mass").toStdString(),
              ::testing::HasSubstr("must be within [0.001, 10000] kg"));
  EXPECT_FALSE(m_window->startRun());
}

// The paper's method and physics are what the panel starts with; each variant is one choice away,
// and a reference step whose halves do not divide the control period blocks Start.
TEST_F(WorkbenchTest, MethodVariantsFrictionAndTheReferenceCheckAreChoices) {
  EvolutionPanel* panel = m_window->evolutionPanel();
  EXPECT_EQ(panel->params().gait.speedRule, SpeedRule::Paper);
  EXPECT_EQ(panel->params().gait.ellipseLayout, EllipseLayout::Paper);
  EXPECT_EQ(panel->params().physics.frictionDirections, FrictionDirections::Slip);
  EXPECT_EQ(panel->params().verify.timeStep, 0.002);
  field<QComboBox>(panel, "gait.speed_rule")->setCurrentIndex(1);
  field<QComboBox>(panel, "gait.ellipse_layout")->setCurrentIndex(1);
  field<QComboBox>(panel, "physics.friction_directions")->setCurrentIndex(1);
  EXPECT_EQ(panel->params().gait.speedRule, SpeedRule::ServoFraction);
  EXPECT_EQ(panel->params().gait.ellipseLayout, EllipseLayout::Assisted);
  EXPECT_EQ(panel->params().physics.frictionDirections, FrictionDirections::Fixed);
  auto* check = field<QDoubleSpinBox>(panel, "verify.time_step");
  check->setValue(0.0);
  EXPECT_EQ(check->text(), "off");
  EXPECT_TRUE(panel->problems().isEmpty());
  check->setValue(0.003);
  EXPECT_THAT(panel->problems().join("\n").toStdString(), ::testing::HasSubstr("verify.time_step"));
  EXPECT_FALSE(m_window->startRun());
  // Settings set from a file show in the boxes.
  Params first = firstSchemaDefaults();
  panel->setSettings(first, GaitMethod::Angles, GaitPattern::Trot, 1);
  EXPECT_EQ(field<QComboBox>(panel, "gait.speed_rule")->currentIndex(), 1);
  EXPECT_EQ(field<QComboBox>(panel, "physics.friction_directions")->currentIndex(), 1);
  EXPECT_EQ(check->text(), "off");
}

// The panel's limits, units and tooltips are the engine's (from the parameter docs, by hand).
TEST_F(WorkbenchTest, EvolutionFieldsTakeTheirRangesAndHelpFromTheEngine) {
  EvolutionPanel* panel = m_window->evolutionPanel();
  auto* sigma = field<QDoubleSpinBox>(panel, "cmaes.sigma0");
  EXPECT_EQ(sigma->maximum(), 0.5);
  EXPECT_EQ(sigma->minimum(), 0.001);  // (0, 0.5] shown with 3 decimals: the open 0 kept out
  EXPECT_EQ(sigma->toolTip(), "Initial step size as a fraction of each gene's range");
  auto* time = field<QDoubleSpinBox>(panel, "walk.time");
  EXPECT_EQ(time->maximum(), 86400.0);
  EXPECT_EQ(time->suffix(), " s");
  auto* generations = field<QSpinBox>(panel, "ga.generations");
  EXPECT_EQ(generations->maximum(), 1000000);
  EXPECT_EQ(field<QSpinBox>(panel, "gait.states")->minimum(), 2);
  EXPECT_EQ(field<QComboBox>(panel, "gait.speed_rule")->toolTip().toStdString(),
            paramInfo("gait.speed_rule").help);
}

TEST_F(WorkbenchTest, InvalidEvolutionSettingsBlockStart) {
  field<QDoubleSpinBox>(m_window->evolutionPanel(), "physics.control_period")->setValue(0.015);
  EXPECT_FALSE(m_window->evolutionPanel()->problems().isEmpty());
  EXPECT_FALSE(m_window->startRun());
  EXPECT_FALSE(m_window->controller()->busy());
}

TEST_F(WorkbenchTest, ImpossibleGaitCombinationsAreDisabledWithTheReason) {
  auto* pattern = m_window->evolutionPanel()->findChild<QComboBox*>("gait.pattern");
  auto* method = m_window->evolutionPanel()->findChild<QComboBox*>("gait.method");
  ASSERT_TRUE(pattern && method);
  auto* model = qobject_cast<QStandardItemModel*>(pattern->model());
  EXPECT_FALSE(model->item(1)->isEnabled());  // Angles takes no walk pattern
  EXPECT_FALSE(model->item(1)->toolTip().isEmpty());
  method->setCurrentIndex(2);  // Ellipse
  EXPECT_TRUE(model->item(1)->isEnabled());
}

// A preset is a new document: it never keeps the path of the file that was open, so Save can
// not write one robot over another's file; the preset box shows which preset the robot is.
TEST_F(WorkbenchTest, APresetDetachesTheDocumentFromTheOpenFile) {
  const QString path = m_tmp.filePath("hexa_l3j.json");
  ASSERT_TRUE(QFile::copy(QString::fromStdString(testing::repoPath("robots/hexa_l3j.json")), path));
  const std::string original = readBytes(path);
  auto* presets = m_window->robotPanel()->findChild<QComboBox*>("robotPreset");
  auto* load = m_window->robotPanel()->findChild<QPushButton*>("loadPreset");
  ASSERT_NE(presets, nullptr);
  ASSERT_NE(load, nullptr);
  ASSERT_TRUE(m_window->openRobot(path));
  EXPECT_EQ(presets->currentText(), "HexaL3J");  // the file is the preset, exactly
  EXPECT_EQ(m_window->robotSource(), path);
  field<QDoubleSpinBox>(m_window->robotPanel(), "body.mass")->setValue(4.5);
  EXPECT_EQ(presets->currentIndex(), -1);  // edited: a robot of its own
  EXPECT_FALSE(load->isEnabled());
  m_window->document()->undoStack()->undo();
  EXPECT_EQ(presets->currentText(), "HexaL3J");

  m_window->loadPreset("TetraL3J");
  EXPECT_TRUE(m_window->document()->filePath().isEmpty());
  EXPECT_FALSE(m_window->document()->isModified());
  EXPECT_EQ(m_window->document()->spec().name, "TetraL3J");
  EXPECT_FALSE(m_window->windowTitle().contains("hexa_l3j.json")) << m_window->windowTitle().toStdString();
  EXPECT_EQ(m_window->robotSource(), "robots/tetra_l3j.json");
  EXPECT_EQ(presets->currentText(), "TetraL3J");
  EXPECT_EQ(readBytes(path), original);
}

TEST_F(WorkbenchTest, OpeningABadRobotFileShowsTheErrorAndKeepsTheRobot) {
  field<QDoubleSpinBox>(m_window->robotPanel(), "body.mass")->setValue(4.5);
  const std::string before = robotToJsonText(m_window->document()->spec());
  std::string bad = robotToJsonText(robotPreset("HexaL3J"));
  const std::size_t mass = bad.find("\"mass\": ");  // the body's, the first one
  ASSERT_NE(mass, std::string::npos);
  bad.insert(mass + 8, "-");
  const QString path = m_tmp.filePath("bad_robot.json");
  {
    std::ofstream out(path.toStdString());
    out << bad;
  }
  EXPECT_FALSE(m_window->openRobot(path));
  EXPECT_TRUE(m_window->lastMessage().contains(path)) << m_window->lastMessage().toStdString();
  EXPECT_TRUE(m_window->lastMessage().contains("body.mass")) << m_window->lastMessage().toStdString();
  auto* box = m_window->findChild<QMessageBox*>("errorBox");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  EXPECT_EQ(robotToJsonText(m_window->document()->spec()), before);
  EXPECT_TRUE(m_window->document()->isModified());  // the unsaved edit is still there
  EXPECT_EQ(m_window->document()->undoStack()->count(), 1);
}

TEST_F(WorkbenchTest, ATinyRunFillsTheChartsAndWritesTheSameFolderAsEvolutionRun) {
  setTinyRun(4, 1);
  // Responsiveness: a 10 ms timer in the GUI thread keeps ticking while the run goes.
  int ticks = 0;
  QTimer timer;
  timer.setInterval(10);
  QObject::connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
  QSignalSpy generations(m_window->controller(), &EvolutionController::generationFinished);
  QSignalSpy ended(m_window->controller(), &EvolutionController::ended);
  QSignalSpy walkDone(m_window->controller(), &EvolutionController::walkDone);
  QSignalSpy checked(m_window->controller(), &EvolutionController::championChecked);
  // Walks the charts hold when each walk is reported (the window's own handler has run by then).
  std::vector<int> walksAtWalk;
  QObject::connect(m_window->controller(), &EvolutionController::walkDone, m_window.get(),
                   [&] { walksAtWalk.push_back(static_cast<int>(m_window->chartsPanel()->walks().size())); });
  QElapsedTimer clock;
  timer.start();
  clock.start();
  ASSERT_TRUE(m_window->startRun()) << m_window->lastMessage().toStdString();
  ASSERT_TRUE(ended.wait(120000)) << m_window->lastMessage().toStdString();
  const double ms = static_cast<double>(clock.elapsed());
  timer.stop();
  EXPECT_EQ(generations.count(), 2);
  const RunStatus status = ended.at(0).at(0).value<RunStatus>();
  EXPECT_TRUE(status.finished);

  // One fitness point per generation, one scatter point per walk (individuals.csv rows).
  const QString dir = m_window->currentRunDir();
  EXPECT_EQ(m_window->chartsPanel()->fitnessPointCount(), 2);
  const int walks = lineCount(dir + "/individuals.csv") - 1;
  EXPECT_GE(walks, 4);
  EXPECT_EQ(m_window->chartsPanel()->scatterPointCount(), walks);
  EXPECT_EQ(m_window->chartsPanel()->provisionalWalkCount(), 0);
  // The status bar ends full, on the folder's walks (at most 4 individuals × 2 generations: the
  // unchanged copies of generation 1 are not walked), though it follows the walks only every
  // 250 ms; the live rate is gone, the end message has the run's own.
  const auto* progress = m_window->findChild<QProgressBar*>("runProgress");
  ASSERT_NE(progress, nullptr);
  EXPECT_EQ(progress->value(), walks);
  EXPECT_EQ(progress->maximum(), walks);
  EXPECT_EQ(m_window->findChild<QLabel*>("walkRate")->text(), QString());
  EXPECT_EQ(m_window->findChild<QLabel*>("runEta")->text(), QString());
  EXPECT_THAT(m_window->statusBar()->currentMessage().toStdString(),
              ::testing::ContainsRegex("Run finished \\(" + std::to_string(walks) +
                                       " walks in [0-9a-z ]+, [0-9]+\\.[0-9] walks/s\\)"));
  // Every walk reached the charts as it finished: the first one before its generation was
  // recorded, and each later walk added one.
  ASSERT_EQ(walksAtWalk.size(), static_cast<std::size_t>(walks));
  for (std::size_t i = 0; i < walksAtWalk.size(); ++i) EXPECT_EQ(walksAtWalk[i], static_cast<int>(i) + 1);
  // Every walk was reported as it finished, with the figures recorded for it.
  ASSERT_EQ(walkDone.count(), walks);
  const std::vector<WalkRecord>& recorded = m_window->chartsPanel()->walks();
  for (const QList<QVariant>& signal : walkDone) {
    const WalkRecord w = signal.at(4).value<WalkRecord>();
    const auto same = std::find_if(recorded.begin(), recorded.end(), [&](const WalkRecord& r) {
      return r.generation == w.generation && r.index == w.index;
    });
    ASSERT_NE(same, recorded.end()) << w.generation << "/" << w.index;
    EXPECT_EQ(same->fitness, w.fitness);
    EXPECT_EQ(same->distance, w.distance);
    EXPECT_EQ(same->instability, w.instability);
    EXPECT_EQ(same->contacts, w.contacts);
  }

  // The event loop turned during the run: the worker thread does the walking, the GUI thread
  // only receives queued copies. How often it turns is a rate, measured by
  // leggen-workbench-bench (its event-loop gaps), not asserted here: under a sanitizer on a
  // busy machine it varies.
  std::printf("[ responsiveness ] %d ticks of a 10 ms timer in %.0f ms\n", ticks, ms);
  EXPECT_GT(ticks, 0) << ms << " ms";

  // Byte for byte the folder EvolutionRun writes with the same settings (the champion's
  // reference check included).
  const QString ref = referenceRun(expectedConfig(4, 1, 1.0));
  for (const char* file : {"individuals.csv", "champion.json", "config.json"})
    EXPECT_EQ(readBytes(dir + "/" + file), readBytes(ref + "/" + file)) << file;

  // The finished run's champion was walked at the reference steps once; the scatter marks where
  // it landed (the figures champion.json records), and the status bar says both.
  ASSERT_EQ(checked.count(), 1);
  const ChampionFile champion = readChampionFile((dir + "/champion.json").toStdString());
  ASSERT_TRUE(champion.reference.has_value());
  const WalkResult& r = champion.reference->reference().result;
  EXPECT_EQ(checked.at(0).at(0).toDouble(), champion.reference->reference().timeStep);
  EXPECT_EQ(checked.at(0).at(1).value<WalkRecord>().distance, r.distance);
  EXPECT_EQ(m_window->chartsPanel()->referencePointCount(), 1);
  EXPECT_THAT(m_window->chartsPanel()->referenceName().toStdString(),
              ::testing::HasSubstr(QString("F %1").arg(r.fitness, 0, 'f', 3).toStdString()));
  EXPECT_THAT(m_window->lastMessage().toStdString(),
              ::testing::HasSubstr(QString("D %1 m").arg(r.distance, 0, 'f', 3).toStdString()));
}

// Before any run the status bar shows no walk count ("0 / 1 walks" said nothing).
TEST_F(WorkbenchTest, TheProgressIsHiddenBeforeTheFirstRun) {
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  const auto* progress = m_window->findChild<QProgressBar*>("runProgress");
  ASSERT_NE(progress, nullptr);
  EXPECT_FALSE(progress->isVisible());
  EXPECT_EQ(m_window->findChild<QLabel*>("walkRate")->text(), QString());
}

// The status bar's figures with its clock driven by hand: a run of 3 generations of 20 (budget 60)
// whose later generations walk 15 and 12 (their unchanged copies are not walked), paused for 6 s
// in the middle. The rate counts the running time only; the bar's end is the walks that will be
// made, so the finished run ends full; the live rate and time left go at the end.
TEST(RunStatusBarTest, PausesAreLeftOutAndTheBarEndsFull) {
  QStatusBar bar;
  RunStatusBar status(&bar);
  qint64 now = 0;
  status.setTimeSource([&] { return now; });
  auto* progress = bar.findChild<QProgressBar*>("runProgress");
  auto* rate = bar.findChild<QLabel*>("walkRate");
  auto* eta = bar.findChild<QLabel*>("runEta");
  ASSERT_TRUE(progress && rate && eta);
  RunStatus start;
  start.evaluationBudget = 60;
  start.generationSize = 20;
  status.showState(EvolutionController::State::Running);
  status.runStarted(start);
  EXPECT_EQ(progress->maximum(), 60);

  now = 4000;
  status.generationDone(20, 0);  // 20 walks in 4 s
  EXPECT_EQ(rate->text(), "5.0 walks/s");
  EXPECT_EQ(eta->text(), "ETA ≤ 8 s");  // 40 walks at most, at 5/s

  status.showState(EvolutionController::State::Paused);
  now = 10000;
  status.showState(EvolutionController::State::Running);
  now = 12000;
  status.walkDone(21, 1, 1, 15);  // generation 1 walks 15 of its 20
  ASSERT_TRUE(QTest::qWaitFor([&] { return progress->value() == 21; }, 10000));
  EXPECT_EQ(progress->maximum(), 20 + 15 + 20);
  EXPECT_EQ(rate->text(), "3.5 walks/s");  // 21 walks in 6 s of running (not 12 s)
  now = 14000;
  status.generationDone(35, 1);  // 35 walks in 8 s of running: 4.375/s
  EXPECT_EQ(rate->text(), "4.4 walks/s");
  EXPECT_EQ(progress->maximum(), 55);
  EXPECT_EQ(eta->text(), "ETA ≤ 5 s");  // 20 walks at most, at 4.375/s: 4.6 s

  now = 15000;
  status.walkDone(36, 2, 1, 12);  // generation 2 walks 12 of its 20
  ASSERT_TRUE(QTest::qWaitFor([&] { return progress->value() == 36; }, 10000));
  EXPECT_EQ(progress->maximum(), 35 + 12);
  now = 16000;
  RunStatus end = start;
  end.evaluationsUsed = 47;
  end.nextGeneration = 3;
  end.finished = true;
  status.runEnded(end);
  EXPECT_EQ(progress->value(), 47);
  EXPECT_EQ(progress->maximum(), 47);
  EXPECT_EQ(rate->text(), QString());
  EXPECT_EQ(eta->text(), QString());
  EXPECT_EQ(status.summary(), "47 walks in 10 s, 4.7 walks/s");
}

// Walks plotted as they finish are provisional: the generation's recorded rows replace them (in
// row order), and a generation stopped before it was recorded takes them away again.
TEST(ChartsPanelTest, ProvisionalWalksGiveWayToRecordedRows) {
  ChartsPanel panel;
  panel.clear(3, "test");
  const WalkRecord a{0, 0, 0.1, 0.2, 0.3, 2.0}, b{0, 1, 0.4, 0.5, 0.6, 2.0}, c{0, 2, -0.1, -0.2, 0.7, 1.0};
  for (const WalkRecord& w : {c, a, b}) panel.addWalk(w);  // in the order they finished
  EXPECT_EQ(panel.provisionalWalkCount(), 3);
  EXPECT_EQ(panel.scatterPointCount(), 0);  // drawn in a bunch, a moment later
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel.scatterPointCount() == 3; }, 10000));
  EXPECT_EQ(panel.scatterPointCount(), 3);
  panel.addWalks({a, b, c});
  EXPECT_EQ(panel.scatterPointCount(), 3);
  EXPECT_EQ(panel.provisionalWalkCount(), 0);
  ASSERT_EQ(panel.walks().size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(panel.walks()[i].index, i);
  panel.addWalk({1, 0, 0.9, 0.9, 0.1, 2.0});
  panel.addWalk({1, 1, 0.8, 0.8, 0.1, 2.0});
  ASSERT_TRUE(QTest::qWaitFor([&] { return panel.scatterPointCount() == 5; }, 10000));
  EXPECT_EQ(panel.scatterPointCount(), 5);
  panel.addWalk({1, 2, 0.7, 0.7, 0.1, 2.0});  // not drawn yet when the generation is dropped
  panel.discardProvisionalWalks();
  EXPECT_EQ(panel.scatterPointCount(), 3);
  EXPECT_EQ(panel.walks().size(), 3u);
  // Time on purpose: longer than the plot interval, so that a draw the discard failed to cancel
  // would have happened (nothing to wait for when all goes well).
  QTest::qWait(ChartsPanel::kWalkPlotIntervalMs + 150);
  EXPECT_EQ(panel.scatterPointCount(), 3);
  EXPECT_EQ(panel.walks().back().index, 2);
}

// The chart of `panel` whose title starts with `title`, and its axis in `orientation`.
QChart* chartTitled(ChartsPanel& panel, const QString& title) {
  for (QChartView* view : panel.findChildren<QChartView*>())
    if (view->chart()->title().startsWith(title)) return view->chart();
  return nullptr;
}
// The tick labels of `chart`'s axis in `orientation`, made as Qt Charts makes them for dynamic
// ticks (ChartAxisElement::createValueLabels): from the lowest tick at or above the minimum
// (anchor − ⌊(anchor − min) / interval⌋ × interval), the interval added each time up to the
// maximum, each printed with the axis's label format.
QStringList tickLabels(QChart* chart, Qt::Orientation orientation) {
  const auto* axis = qobject_cast<QValueAxis*>(chart->axes(orientation).at(0));
  if (!axis || axis->tickType() != QValueAxis::TicksDynamic) return {"no dynamic ticks"};
  const double interval = axis->tickInterval();
  QStringList labels;
  for (double v = axis->tickAnchor() - std::floor((axis->tickAnchor() - axis->min()) / interval) * interval;
       v <= axis->max(); v += interval)
    labels << QString::asprintf(axis->labelFormat().toLatin1().constData(), v);
  return labels;
}

// Hovering a point of the scatter (within kHoverRadiusPx of it, not only on its small marker)
// shows its walk's figures; away from the points, nothing.
TEST(ChartsPanelTest, HoveringAPointShowsItsWalksFigures) {
  ChartsPanel panel;
  panel.resize(600, 700);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  panel.clear(3, "test");
  const WalkRecord a{0, 0, 0.5, 1.0, 0.4, 2.0}, b{0, 1, 0.2, -0.5, 0.8, 1.5}, c{1, 0, 1.2, 2.0, 0.3, 2.5};
  panel.addWalks({a, b});
  panel.addWalks({c});
  QApplication::processEvents();
  QChart* chart = chartTitled(panel, "Instability against distance");
  ASSERT_NE(chart, nullptr);
  QChartView* view = nullptr;
  for (QChartView* v : panel.findChildren<QChartView*>())
    if (v->chart() == chart) view = v;
  const QPoint at = view->mapFromScene(
      chart->mapToScene(chart->mapToPosition(QPointF(b.distance, b.instability), chart->series().at(0))));
  ASSERT_TRUE(view->viewport()->rect().contains(at));
  // 6.4 px from its centre: beside the 7-px marker, within the hover radius.
  QTest::mouseMove(view->viewport(), at + QPoint(5, -4));
  ASSERT_TRUE(QTest::qWaitFor([] { return QToolTip::isVisible(); }, 5000));
  EXPECT_EQ(QToolTip::text().toStdString(),
            "generation 0, individual 1\nF 0.2000\nD -0.5000 m\nG 0.8000 rad/s\nB 1.500");
  QTest::mouseMove(view->viewport(), QPoint(3, 3));
  EXPECT_TRUE(QTest::qWaitFor([] { return !QToolTip::isVisible(); }, 5000));
}

// The live charts' ticks are round, as the exported figures' are: steps of 1, 2 or 5 × 10^k
// (at most 5 of them), 0 read "0" or "0.0", never "-0.0"; generations in steps of 1, 2, 5, 10, ...
// (the values below worked out by hand).
TEST(ChartsPanelTest, TheAxesHaveRoundTicks) {
  ChartsPanel panel;
  panel.clear(101, "test");
  GenerationStats g;
  g.min = -0.25;
  g.mean = 0.0;
  g.max = 0.15;
  g.best = 0.15;
  panel.addGeneration(g);
  panel.addWalks({{0, 0, 0.1, -1.5, 0.2, 2.0}, {0, 1, 0.3, 2.3, 0.9, 2.0}});
  QChart* scatter = chartTitled(panel, "Instability against distance");
  QChart* fitness = chartTitled(panel, "Fitness per generation");
  ASSERT_TRUE(scatter && fitness);
  // D −1.5 … 2.3 with 5 % margins (−1.69 … 2.49): steps of 1.
  EXPECT_EQ(tickLabels(scatter, Qt::Horizontal), (QStringList{"-2", "-1", "0", "1", "2", "3"}));
  // G 0 … 0.9 × 1.05 = 0.945: steps of 0.2.
  EXPECT_EQ(tickLabels(scatter, Qt::Vertical), (QStringList{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
  // F −0.25 … 0.15 with 5 % margins (−0.27 … 0.17): steps of 0.1, from −0.3 (added up from
  // there, plain multiples of 0.1 reach 0 as −2.8e-17, "-0.0").
  EXPECT_EQ(tickLabels(fitness, Qt::Vertical), (QStringList{"-0.3", "-0.2", "-0.1", "0.0", "0.1", "0.2"}));
  auto* generations = qobject_cast<QValueAxis*>(fitness->axes(Qt::Horizontal).at(0));
  ASSERT_NE(generations, nullptr);
  EXPECT_EQ(generations->tickInterval(), 10.0);  // 0 … 100 (it was 17)
}

// The scatter's generations are coloured and named as in the exported figure: up to 8 bunches of
// consecutive generations along the whole colour ramp, each with a legend entry, over the
// generations shown so far (two generations of a 101-generation run were both near-black purple).
TEST(ChartsPanelTest, TheGenerationLegendNamesBunchesInDistinctColours) {
  ChartsPanel panel;
  panel.resize(700, 1000);  // room for the legend (entries that do not fit are hidden)
  panel.show();             // (and its markers are visible only in a shown chart)
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  panel.clear(101, "test");
  const auto legend = [&] {
    QApplication::processEvents();  // the legend lays its markers out when the event loop turns
    QStringList names;
    QChart* chart = chartTitled(panel, "Instability against distance");
    for (QAbstractSeries* s : chart->series())
      if (s->name().startsWith("generation"))
        for (QLegendMarker* m : chart->legend()->markers(s))
          if (m->isVisible()) names << s->name();
    return names;
  };
  const auto colourOf = [&](const QString& name) {
    for (QAbstractSeries* s : chartTitled(panel, "Instability against distance")->series())
      if (s->name() == name) return qobject_cast<QScatterSeries*>(s)->color();
    return QColor();
  };
  panel.addWalks({{0, 0, 0.1, 0.5, 0.2, 2.0}, {1, 0, 0.2, 0.7, 0.3, 2.0}});
  EXPECT_EQ(legend().join(", ").toStdString(), "generation 0, generation 1");
  EXPECT_EQ(colourOf("generation 0"), rampColor(0, 2));
  EXPECT_EQ(colourOf("generation 1"), rampColor(1, 2));
  for (int generation = 2; generation < 12; ++generation)
    panel.addWalks({{generation, 0, 0.1, 0.4, 0.2, 2.0}});
  // 12 generations in 8 bunches: generation g in bunch ⌊8g / 12⌋.
  const QStringList bunches{"generation 0–1", "generation 2", "generation 3–4",  "generation 5",
                            "generation 6–7", "generation 8", "generation 9–10", "generation 11"};
  EXPECT_EQ(legend().join(", ").toStdString(), bunches.join(", ").toStdString());
  EXPECT_EQ(colourOf("generation 5"), rampColor(3, 8));
  EXPECT_EQ(colourOf("generation 11"), rampColor(7, 8));
  std::unique_ptr<QChart> exported(panel.createScatterFigure());
  QStringList exportedNames;
  for (QAbstractSeries* s : exported->series())
    if (s->name().startsWith("generation")) exportedNames << s->name();
  EXPECT_EQ(exportedNames.join(", ").toStdString(), bunches.join(", ").toStdString());
}

// A batch folder made by leggen-cli batch (2 experiments × 2 seeds, a tiny budget) in the Runs
// panel: one entry with its four runs under it; selecting it announces a batch, selecting a run
// announces that run. The charts panel shows its two boxes and four champions, then a run again.
// Two experiments × two seeds of TetraL2J, `generations` bred after the first, 1 s walks.
QString writeTinySet(const QTemporaryDir& tmp, int generations) {
  const QString set = tmp.filePath("set.json");
  std::ofstream out(set.toStdString());
  const std::string robot = testing::repoPath("robots/tetra_l2j.json");
  out << R"({"schema": "leggen.experiments/1", "name": "tiny", "seeds": 2,
    "set": {"ga.population": 4, "ga.generations": )"
      << generations << R"(, "walk.time": 1},
    "experiments": [
      {"label": "A", "robot": ")"
      << robot << R"(", "method": "angles"},
      {"label": "B", "robot": ")"
      << robot << R"(", "method": "locus"}]})";
  return set;
}

void runCliBatch(const QString& set, const QString& dir) {
  const testing::ShellRun batch =
      testing::runInShell(std::string(LEG_CLI_PATH) + " batch " + set.toStdString() + " --out " +
                          dir.toStdString() + " --workers 2 --no-report");
  ASSERT_EQ(batch.status, 0) << batch.output;
}

TEST(BatchInWorkbenchTest, RunsPanelListsABatchAndChartsShowIt) {
  QTemporaryDir tmp;
  const QString set = writeTinySet(tmp, 1);
  const QString dir = tmp.filePath("batch");
  runCliBatch(set, dir);

  RunsPanel panel;
  QSignalSpy batchSelected(&panel, &RunsPanel::batchSelected);
  QSignalSpy runSelected(&panel, &RunsPanel::runSelected);
  ASSERT_TRUE(RunsPanel::isBatchFolder(dir));
  ASSERT_TRUE(panel.addRun(dir));
  EXPECT_EQ(panel.runs(), QStringList{dir});
  EXPECT_TRUE(panel.selectedIsBatch());
  ASSERT_EQ(batchSelected.count(), 1);
  EXPECT_EQ(batchSelected.at(0).at(0).toString(), dir);
  const QStringList runs = panel.batchRuns(dir);
  EXPECT_EQ(runs, (QStringList{dir + "/A/seed-1", dir + "/A/seed-2", dir + "/B/seed-1", dir + "/B/seed-2"}));
  auto* tree = panel.findChild<QTreeWidget*>("runList");
  ASSERT_NE(tree, nullptr);
  tree->setCurrentItem(tree->topLevelItem(0)->child(2));
  ASSERT_EQ(runSelected.count(), 1);
  EXPECT_EQ(runSelected.at(0).at(0).toString(), dir + "/B/seed-1");
  EXPECT_FALSE(panel.selectedIsBatch());
  panel.refresh();  // keeps the selection, announces nothing
  EXPECT_EQ(panel.selectedRun(), dir + "/B/seed-1");
  EXPECT_EQ(runSelected.count(), 1);
  QString error;
  EXPECT_FALSE(panel.addRun(tmp.filePath("nothing-here"), &error));
  EXPECT_FALSE(error.isEmpty());

  ChartsPanel charts;
  charts.showBatch(readBatchReport(dir.toStdString()));
  EXPECT_TRUE(charts.showingBatch());
  EXPECT_EQ(charts.batchBoxCount(), 2);
  EXPECT_EQ(charts.batchChampionCount(), 4);
  std::unique_ptr<QChart> figure(charts.createFitnessFigure());
  int boxes = 0;
  for (QAbstractSeries* series : figure->series())
    if (auto* b = qobject_cast<QBoxPlotSeries*>(series)) boxes += b->count();
  EXPECT_EQ(boxes, 2);
  charts.clear(2, "a run");
  EXPECT_FALSE(charts.showingBatch());
  EXPECT_EQ(charts.batchBoxCount(), 0);
}

// A batch run from the GUI's controller, stopped after its first generation and started again,
// ends with the same run folders, byte for byte, as `leggen-cli batch` makes in one go.
TEST(BatchInWorkbenchTest, ControllerBatchStoppedAndContinuedEqualsTheCliBatch) {
  QTemporaryDir tmp;
  const QString set = writeTinySet(tmp, 3);
  const QString cliDir = tmp.filePath("cli");
  runCliBatch(set, cliDir);

  EvolutionController controller;
  controller.setWorkerProgram(QStringLiteral(LEG_CLI_PATH));
  QSignalSpy generations(&controller, &EvolutionController::generationFinished);
  QSignalSpy runStarted(&controller, &EvolutionController::batchRunStarted);
  QSignalSpy ended(&controller, &EvolutionController::batchEnded);
  const QString dir = tmp.filePath("gui");
  ASSERT_TRUE(controller.startBatch(set, dir, 2));
  ASSERT_TRUE(generations.wait(60000));
  controller.stop();
  ASSERT_TRUE(ended.wait(30000));
  EXPECT_TRUE(ended.at(0).at(0).value<BatchStatus>().stopped);
  EXPECT_FALSE(controller.busy());

  ended.clear();
  runStarted.clear();
  ASSERT_TRUE(controller.startBatch(set, dir, 2));
  ASSERT_TRUE(ended.wait(120000));
  const BatchStatus status = ended.at(0).at(0).value<BatchStatus>();
  EXPECT_FALSE(status.stopped);
  EXPECT_EQ(status.runs, 4);
  EXPECT_EQ(status.failed, 0);
  ASSERT_EQ(runStarted.count(), 4);
  EXPECT_EQ(runStarted.at(3).at(2).toString(), "B");
  EXPECT_EQ(runStarted.at(3).at(3).toLongLong(), 2);
  for (const char* run : {"A/seed-1", "A/seed-2", "B/seed-1", "B/seed-2"})
    for (const char* file : {"individuals.csv", "champion.json", "config.json"})
      EXPECT_EQ(readBytes(dir + "/" + run + "/" + file), readBytes(cliDir + "/" + run + "/" + file))
          << run << "/" << file;
  // A set that cannot be read fails with its name in the message.
  QSignalSpy failed(&controller, &EvolutionController::failed);
  ASSERT_TRUE(controller.startBatch(tmp.filePath("missing.json"), tmp.filePath("x"), 1));
  ASSERT_TRUE(failed.wait(10000));
  EXPECT_THAT(failed.at(0).at(0).toString().toStdString(), ::testing::HasSubstr("missing.json"));
}

// While a batch runs from the window, neither it nor any of its runs (a finished one included)
// can be moved to the trash: refused with the reason, nothing asked, the folders stay.
TEST_F(WorkbenchTest, TheBatchBeingRunCannotBeMovedToTheTrash) {
  QTemporaryDir tmp;
  const QString set = writeTinySet(tmp, 1);
  const QString dir = QDir(tmp.filePath("batch")).absolutePath();
  QStringList questions;
  m_window->runsPanel()->setAsker([&](const QString&, const QString& q) {
    questions << q;
    return false;
  });
  m_window->runsPanel()->setTeller([](const QString&, const QString&) {});
  QSignalSpy ended(m_window->controller(), &EvolutionController::batchEnded);
  QSignalSpy runStarted(m_window->controller(), &EvolutionController::batchRunStarted);
  ASSERT_TRUE(m_window->startBatch(set, dir));
  ASSERT_TRUE(QTest::qWaitFor([&] { return runStarted.count() >= 2; }, 60000));  // A seed 1 done
  ASSERT_TRUE(m_window->runsPanel()->runs().contains(dir));
  ASSERT_TRUE(m_window->runsPanel()->batchRuns(dir).contains(dir + "/A/seed-1"));
  EXPECT_FALSE(m_window->runsPanel()->moveToTrash(dir + "/A/seed-1"));
  EXPECT_THAT(m_window->runsPanel()->lastMessage().toStdString(),
              ::testing::HasSubstr("is part of the batch being run"));
  EXPECT_FALSE(m_window->runsPanel()->moveToTrash(dir));
  EXPECT_THAT(m_window->runsPanel()->lastMessage().toStdString(),
              ::testing::HasSubstr("is the batch being run"));
  EXPECT_TRUE(questions.isEmpty());
  EXPECT_TRUE(QFileInfo(dir + "/A/seed-1/champion.json").isFile());
  m_window->controller()->stop();
  ASSERT_TRUE(ended.wait(30000));
}

// A batch run from the window: Runs lists it with its runs, the charts show its F box plots and
// champions; a new window opening the same folder shows the same.
TEST_F(WorkbenchTest, ABatchFromTheWindowEndsInTheRunsPanelAndTheCharts) {
  QTemporaryDir tmp;
  const QString set = writeTinySet(tmp, 1);
  const QString dir = tmp.filePath("batch");
  QSignalSpy ended(m_window->controller(), &EvolutionController::batchEnded);
  // The entry of the run shown when each of its generations is recorded: listed under the batch,
  // running. The runs share one queue of walks: the window shows the earliest in flight, every
  // generation of it (those it recorded before it was shown too, read from its folder), and the
  // next earliest when it ends; a run that ends before its turn is not shown (it is listed).
  QStringList atGeneration;
  QStringList shown;
  std::vector<int> generations;
  QObject::connect(m_window->controller(), &EvolutionController::generationFinished, m_window.get(),
                   [&](const GenerationStats& stats, const WalkRecord&) {
                     atGeneration << runsEntry(m_window->runsPanel(), m_window->currentRunDir());
                     generations.push_back(stats.generation);
                     if (!shown.contains(m_window->currentRunDir())) shown << m_window->currentRunDir();
                   });
  ASSERT_TRUE(m_window->startBatch(set, dir));
  ASSERT_TRUE(ended.wait(120000)) << m_window->lastMessage().toStdString();
  EXPECT_FALSE(ended.at(0).at(0).value<BatchStatus>().stopped);
  ASSERT_FALSE(shown.isEmpty());
  EXPECT_EQ(shown.front(), dir + "/A/seed-1");       // the first run is shown first
  ASSERT_EQ(atGeneration.size(), 2 * shown.size());  // each run shown: generations 0 and 1
  for (int i = 0; i < atGeneration.size(); i += 2) {
    EXPECT_EQ(generations[i], 0);
    EXPECT_EQ(generations[i + 1], 1);
    EXPECT_TRUE(saysRunning(atGeneration[i], 1)) << atGeneration[i].toStdString();
    EXPECT_THAT(atGeneration[i + 1].toStdString(),
                ::testing::HasSubstr("running: the champion walked at the reference steps"));
  }
  EXPECT_THAT(runsEntry(m_window->runsPanel(), dir + "/B/seed-2").toStdString(),
              ::testing::HasSubstr("· finished"));
  EXPECT_TRUE(m_window->runsPanel()->runs().contains(dir));
  EXPECT_EQ(m_window->runsPanel()->batchRuns(dir).size(), 4);
  ASSERT_TRUE(m_window->chartsPanel()->showingBatch());
  EXPECT_EQ(m_window->chartsPanel()->batchBoxCount(), 2);
  EXPECT_EQ(m_window->chartsPanel()->batchChampionCount(), 4);
  EXPECT_THAT(m_window->lastMessage().toStdString(), ::testing::HasSubstr("Batch finished"));

  m_window = std::make_unique<MainWindow>();
  m_window->setAskOnClose(false);
  ASSERT_TRUE(m_window->openRunFolder(dir));
  EXPECT_TRUE(m_window->chartsPanel()->showingBatch());
  EXPECT_EQ(m_window->chartsPanel()->batchChampionCount(), 4);
}

// The Run batch dialog takes a new folder typed by name (made when the batch starts, under the runs
// folder when no path is given), continues a batch folder, and refuses a folder of other files.
TEST(BatchDialogTest, TakesATypedNewFolderAndSaysWhatItWillDo) {
  QTemporaryDir tmp;
  const QString set = writeTinySet(tmp, 1);
  const QString runs = tmp.filePath("runs");
  ASSERT_TRUE(QDir().mkpath(runs));
  BatchDialog dialog(tmp.path(), runs);
  dialog.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
  auto* setField = dialog.findChild<QLineEdit*>("batchSetFile");
  auto* folder = dialog.findChild<QLineEdit*>("batchFolder");
  ASSERT_TRUE(setField && folder);
  EXPECT_FALSE(dialog.okButton()->isEnabled());
  QTest::keyClicks(setField, set);
  QTest::keyClicks(folder, "my-new-batch");
  dialog.checkNow();  // (else a moment after the typing)
  EXPECT_TRUE(dialog.okButton()->isEnabled()) << dialog.note().toStdString();
  EXPECT_EQ(dialog.folder(), runs + "/my-new-batch");
  EXPECT_THAT(dialog.note().toStdString(), ::testing::HasSubstr("A new batch folder"));

  // A folder of other files is refused; a batch folder continues.
  const QString other = tmp.filePath("other");
  ASSERT_TRUE(QDir().mkpath(other));
  QFile(other + "/notes.txt").open(QIODevice::WriteOnly);
  folder->clear();
  QTest::keyClicks(folder, other);
  dialog.checkNow();
  EXPECT_FALSE(dialog.okButton()->isEnabled());
  EXPECT_THAT(dialog.note().toStdString(), ::testing::HasSubstr("holds files but no batch"));
  QFile(other + "/batch.json").open(QIODevice::WriteOnly);
  folder->setText(other + "/");  // the same folder, retyped
  dialog.checkNow();
  EXPECT_TRUE(dialog.okButton()->isEnabled());
  EXPECT_THAT(dialog.note().toStdString(), ::testing::HasSubstr("Continues the batch"));

  folder->clear();
  QTest::keyClicks(folder, tmp.filePath("new/nested"));
  dialog.okButton()->click();
  EXPECT_EQ(dialog.result(), QDialog::Accepted);
  EXPECT_EQ(dialog.setFile(), set);
  EXPECT_EQ(dialog.folder(), tmp.filePath("new/nested"));
  EXPECT_FALSE(QFileInfo::exists(tmp.filePath("new")));  // made by the batch, not by the dialog
}

// The committed batch docs/results/paper-small keeps batch.json, summary.csv and figures/ but not
// its run folders: it opens as a published summary of its 60 runs (12 experiments × seeds 1–5)
// with the figures it was reported with, suggests nothing that would write into it, and Champion
// says why there is nothing to replay. Its first-method/ batch keeps its runs' champions:
// Champion replays the best of them.
TEST_F(WorkbenchTest, APublishedBatchShowsItsSummaryAndFigures) {
  const QString dir = QString::fromStdString(testing::repoPath("docs/results/paper-small"));
  ASSERT_TRUE(m_window->openRunFolder(dir)) << m_window->lastMessage().toStdString();
  const QString entry = runsEntry(m_window->runsPanel(), dir);
  EXPECT_THAT(entry.toStdString(), ::testing::HasSubstr("12 experiments · published summary of 60 runs"));
  EXPECT_THAT(entry.toStdString(), ::testing::Not(::testing::HasSubstr("runs finished")));
  const QString details = m_window->runsPanel()->details();
  EXPECT_THAT(details.toStdString(), ::testing::HasSubstr("A published batch"));
  EXPECT_THAT(details.toStdString(), ::testing::Not(::testing::HasSubstr("--out")));
  EXPECT_EQ(m_window->chartsPanel()->shownFigures(),
            (QStringList{dir + "/figures/fitness_by_experiment.png", dir + "/figures/champions.png"}));
  auto* figure = m_window->chartsPanel()->findChild<FigureView*>("fitnessFigure");
  ASSERT_NE(figure, nullptr);
  EXPECT_EQ(figure->imageSize(), QImage(dir + "/figures/fitness_by_experiment.png").size());
  EXPECT_FALSE(m_window->replayChampion());
  EXPECT_THAT(m_window->lastMessage().toStdString(), ::testing::HasSubstr("has no run folders here"));

  const QString first = dir + "/first-method";
  ASSERT_TRUE(m_window->openRunFolder(first)) << m_window->lastMessage().toStdString();
  EXPECT_THAT(runsEntry(m_window->runsPanel(), first).toStdString(),
              ::testing::HasSubstr("36 of 36 runs finished"));
  EXPECT_THAT(m_window->runsPanel()->details().toStdString(),
              ::testing::HasSubstr("Every run of the batch has finished"));
  EXPECT_TRUE(m_window->chartsPanel()->shownFigures().isEmpty());
  EXPECT_TRUE(m_window->chartsPanel()->showingBatch());
  // Its 12 experiments' labels stand upright under the boxes (side by side they were cut to "…").
  QChart* boxes = chartTitled(*m_window->chartsPanel(), "Champions' F per experiment");
  ASSERT_NE(boxes, nullptr);
  auto* experiments = qobject_cast<QBarCategoryAxis*>(boxes->axes(Qt::Horizontal).at(0));
  ASSERT_NE(experiments, nullptr);
  EXPECT_EQ(experiments->count(), 12);
  EXPECT_EQ(experiments->labelsAngle(), -90);
  // The best champion of its 36 runs, read here from their champion files.
  double best = -1e300;
  QString bestRun;
  for (const QString& experiment : QDir(first).entryList(QDir::Dirs | QDir::NoDotAndDotDot))
    for (const QString& seed : QDir(first + "/" + experiment).entryList({"seed-*"}, QDir::Dirs)) {
      const QString run = first + "/" + experiment + "/" + seed;
      const ChampionFile c = readChampionFile((run + "/champion.json").toStdString());
      if (c.figures.fitness > best) std::tie(best, bestRun) = std::pair{c.figures.fitness, run};
    }
  ASSERT_FALSE(bestRun.isEmpty());
  ASSERT_TRUE(m_window->replayChampion()) << m_window->lastMessage().toStdString();
  m_window->viewportPanel()->waitForReplay();
  ASSERT_TRUE(m_window->viewportPanel()->recording());
  const ChampionFile c = readChampionFile((bestRun + "/champion.json").toStdString());
  EXPECT_EQ(m_window->viewportPanel()->replayRequest()->recorded->fitness, c.figures.fitness);
  EXPECT_EQ(m_window->viewportPanel()->replayRequest()->generation, c.generation);
}

TEST_F(WorkbenchTest, StopLeavesAResumableFolderThatEndsLikeAnUninterruptedRun) {
  setTinyRun(4, 3);
  QSignalSpy generations(m_window->controller(), &EvolutionController::generationFinished);
  QSignalSpy ended(m_window->controller(), &EvolutionController::ended);
  // (Held after its first generation by the run itself: this tiny run can end, all of it, before
  // the window has handled its first generation's signal.)
  m_window->controller()->pauseAfterGeneration(0);
  ASSERT_TRUE(m_window->startRun());
  ASSERT_TRUE(generations.wait(60000));
  QElapsedTimer stopClock;
  stopClock.start();
  m_window->controller()->stop();
  ASSERT_TRUE(ended.wait(30000));
  std::printf("[ stop latency   ] %lld ms from stop() to the run's end\n",
              static_cast<long long>(stopClock.elapsed()));
  const RunStatus stopped = ended.at(0).at(0).value<RunStatus>();
  EXPECT_FALSE(stopped.finished);
  const QString dir = m_window->currentRunDir();
  {
    auto run = EvolutionRun::open(dir.toStdString());  // resumable
    EXPECT_FALSE(run->finished());
    EXPECT_EQ(run->generation(), stopped.nextGeneration);
  }
  // Resume through the controller, to the end.
  ended.clear();
  ASSERT_TRUE(m_window->controller()->resumeRun(dir, 2));
  ASSERT_TRUE(ended.wait(120000)) << m_window->lastMessage().toStdString();
  EXPECT_TRUE(ended.at(0).at(0).value<RunStatus>().finished);
  const QString ref = referenceRun(expectedConfig(4, 3, 1.0));
  for (const char* file : {"individuals.csv", "champion.json"})
    EXPECT_EQ(readBytes(dir + "/" + file), readBytes(ref + "/" + file)) << file;
}

// The Runs panel lists the run in progress from its start, with the generation it walks; a
// resumed run's entry says it runs (not where it had stopped), and each ends as it ended.
TEST_F(WorkbenchTest, TheRunsPanelShowsTheRunInProgress) {
  setTinyRun(4, 3);
  QSignalSpy ended(m_window->controller(), &EvolutionController::ended);
  QStringList atGeneration;  // the entry when each generation is recorded (after the window's handler)
  QObject::connect(m_window->controller(), &EvolutionController::generationFinished, m_window.get(),
                   [&] { atGeneration << runsEntry(m_window->runsPanel(), m_window->currentRunDir()); });
  QString atFirstWalk;
  QObject::connect(m_window->controller(), &EvolutionController::walkDone, m_window.get(), [&] {
    if (atFirstWalk.isEmpty()) atFirstWalk = runsEntry(m_window->runsPanel(), m_window->currentRunDir());
  });
  m_window->controller()->pauseAfterGeneration(0);  // (a tiny run can end before its signals are handled)
  ASSERT_TRUE(m_window->startRun());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !atGeneration.isEmpty(); }, 60000))
      << "ended: " << ended.count() << "; " << m_window->lastMessage().toStdString();
  m_window->controller()->stop();
  ASSERT_TRUE(ended.wait(30000));
  EXPECT_EQ(atGeneration.size(), 1);  // it held after generation 0
  const QString dir = m_window->currentRunDir();
  EXPECT_TRUE(saysRunning(atFirstWalk, 0)) << atFirstWalk.toStdString();
  EXPECT_TRUE(saysRunning(atGeneration.at(0), 1)) << atGeneration.at(0).toStdString();
  const int next = ended.at(0).at(0).value<RunStatus>().nextGeneration;
  EXPECT_THAT(runsEntry(m_window->runsPanel(), dir).toStdString(),
              ::testing::HasSubstr("stopped before generation " + std::to_string(next)));

  // Resumed from the panel: running again, to the end.
  atGeneration.clear();
  ended.clear();
  auto* resume = m_window->findChild<QPushButton*>("resumeRun");
  ASSERT_TRUE(resume->isEnabled());
  resume->click();
  ASSERT_TRUE(ended.wait(120000));
  ASSERT_FALSE(atGeneration.isEmpty());
  for (const QString& entry : atGeneration) {
    EXPECT_TRUE(saysRunning(entry, next + 1)) << entry.toStdString();
    EXPECT_THAT(entry.toStdString(), ::testing::Not(::testing::HasSubstr("stopped before")));
  }
  // After its last generation, the run walks its champion at the reference steps.
  EXPECT_THAT(atGeneration.back().toStdString(),
              ::testing::HasSubstr("running: the champion walked at the reference steps"));
  EXPECT_THAT(runsEntry(m_window->runsPanel(), dir).toStdString(), ::testing::HasSubstr("· finished"));
}

// The run going cannot be moved to the trash from the Runs panel (nor asked about): the window's
// guard and the panel refuse it, with the reason; the folder stays. Stopped, it could be.
TEST_F(WorkbenchTest, TheRunInProgressCannotBeMovedToTheTrash) {
  setTinyRun(4, 3);
  QStringList questions, told;
  m_window->runsPanel()->setAsker([&](const QString&, const QString& q) {
    questions << q;
    return false;
  });
  m_window->runsPanel()->setTeller([&](const QString&, const QString& m) { told << m; });
  QSignalSpy ended(m_window->controller(), &EvolutionController::ended);
  QSignalSpy generations(m_window->controller(), &EvolutionController::generationFinished);
  m_window->controller()->pauseAfterGeneration(0);  // in progress while it is looked at
  ASSERT_TRUE(m_window->startRun());
  ASSERT_TRUE(QTest::qWaitFor([&] { return generations.count() >= 1; }, 60000));
  const QString dir = QDir(m_window->currentRunDir()).absolutePath();
  EXPECT_FALSE(m_window->runsPanel()->moveToTrash(dir));
  EXPECT_TRUE(QFileInfo(dir + "/config.json").isFile());
  EXPECT_TRUE(questions.isEmpty());
  ASSERT_EQ(told.size(), 1);
  EXPECT_THAT(told[0].toStdString(), ::testing::HasSubstr("the run in progress"));
  m_window->runsPanel()->setRunInProgress({});  // (as if the panel had lost track: the guard still knows)
  EXPECT_FALSE(m_window->runsPanel()->moveToTrash(dir));
  EXPECT_THAT(m_window->runsPanel()->lastMessage().toStdString(),
              ::testing::HasSubstr("is the run in progress: stop it first"));
  EXPECT_TRUE(questions.isEmpty());
  m_window->controller()->stop();
  ASSERT_TRUE(ended.wait(30000));
  // Stopped: asked (and answered No, so it stays).
  EXPECT_FALSE(m_window->runsPanel()->moveToTrash(dir));
  EXPECT_EQ(questions.size(), 1);
  EXPECT_TRUE(QFileInfo(dir).isDir());
}

TEST_F(WorkbenchTest, PauseHoldsTheRunAndResumeGoesOn) {
  setTinyRun(6, 2);
  QSignalSpy state(m_window->controller(), &EvolutionController::stateChanged);
  QSignalSpy ended(m_window->controller(), &EvolutionController::ended);
  ASSERT_TRUE(m_window->startRun());
  QAction* pause = m_window->pauseAction();
  EXPECT_EQ(pause->text(), "&Pause");
  pause->setChecked(true);
  EXPECT_EQ(pause->text(), "&Resume");  // what pressing it again does
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return m_window->controller()->state() == EvolutionController::State::Paused; }, 30000));
  ASSERT_EQ(m_window->controller()->state(), EvolutionController::State::Paused);
  // Time on purpose: a paused run must not go on to its end meanwhile.
  QTest::qWait(300);
  EXPECT_EQ(ended.count(), 0);
  EXPECT_EQ(pause->text(), "&Resume");
  pause->setChecked(false);
  EXPECT_EQ(pause->text(), "&Pause");
  ASSERT_TRUE(ended.wait(120000));
  EXPECT_TRUE(ended.at(0).at(0).value<RunStatus>().finished);
  EXPECT_FALSE(pause->isChecked());
  EXPECT_EQ(pause->text(), "&Pause");
}

TEST_F(WorkbenchTest, ClosingTheWindowDuringARunStopsItCleanly) {
  setTinyRun(8, 20);
  QSignalSpy generations(m_window->controller(), &EvolutionController::generationFinished);
  ASSERT_TRUE(m_window->startRun());
  ASSERT_TRUE(generations.wait(60000));
  const QString dir = m_window->currentRunDir();
  EXPECT_TRUE(m_window->close());
  EXPECT_FALSE(m_window->controller()->busy());
  auto run = EvolutionRun::open(dir.toStdString());
  EXPECT_FALSE(run->finished());
}

// Closing during a run asks first: "No" keeps the window and the run going; "Yes" stops the run
// cleanly (a resumable folder) and closes.
TEST_F(WorkbenchTest, AskOnCloseLetsTheUserKeepTheRunGoing) {
  setTinyRun(8, 20);
  m_window->setAskOnClose(true);
  QSignalSpy generations(m_window->controller(), &EvolutionController::generationFinished);
  ASSERT_TRUE(m_window->startRun());
  ASSERT_TRUE(generations.wait(60000));
  // Answers the question box once it is up.
  auto answerWith = [](QMessageBox::StandardButton button, QString* text) {
    QTimer::singleShot(50, [=] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box) return;
      *text = box->text();
      box->button(button)->click();
    });
  };
  QString asked;
  answerWith(QMessageBox::No, &asked);
  EXPECT_FALSE(m_window->close());
  EXPECT_THAT(asked.toStdString(), ::testing::HasSubstr("Stop the run"));
  EXPECT_TRUE(m_window->controller()->busy());
  const QString dir = m_window->currentRunDir();
  asked.clear();
  answerWith(QMessageBox::Yes, &asked);
  EXPECT_TRUE(m_window->close());
  EXPECT_FALSE(asked.isEmpty());
  EXPECT_FALSE(m_window->controller()->busy());
  EXPECT_FALSE(EvolutionRun::open(dir.toStdString())->finished());  // stopped, resumable
}

// What the window keeps between sessions: its size and the runs it made.
TEST_F(WorkbenchTest, SizeAndRecentRunsAreRestoredInTheNextSession) {
  m_window->resize(1111, 777);
  setTinyRun(4, 1);
  QSignalSpy ended(m_window->controller(), &EvolutionController::ended);
  ASSERT_TRUE(m_window->startRun());
  ASSERT_TRUE(ended.wait(120000));
  const QString dir = QDir(m_window->currentRunDir()).absolutePath();
  ASSERT_TRUE(m_window->close());
  m_window = std::make_unique<MainWindow>();
  EXPECT_EQ(m_window->size(), QSize(1111, 777));
  auto* runs = m_window->findChild<RunsPanel*>();
  ASSERT_NE(runs, nullptr);
  EXPECT_TRUE(runs->runs().contains(dir)) << runs->runs().join(", ").toStdString();
}

TEST_F(WorkbenchTest, OpeningARunFolderFillsTheCharts) {
  const QString ref = referenceRun(expectedConfig(4, 2, 1.0));
  ASSERT_TRUE(m_window->openRunFolder(ref));
  EXPECT_EQ(m_window->chartsPanel()->fitnessPointCount(), 3);
  EXPECT_EQ(m_window->chartsPanel()->scatterPointCount(), lineCount(ref + "/individuals.csv") - 1);
  EXPECT_EQ(m_window->chartsPanel()->referencePointCount(), 1);  // its champion was checked
  QSignalSpy selected(m_window->chartsPanel(), &ChartsPanel::walkSelected);
  const WalkRecord first = m_window->chartsPanel()->walks().front();
  m_window->chartsPanel()->selectNearest(first.distance, first.instability);
  ASSERT_EQ(selected.count(), 1);
  EXPECT_EQ(selected.at(0).at(0).toInt(), first.generation);
  EXPECT_FALSE(m_window->openRunFolder(m_tmp.filePath("no-such-run")));
}

// A folder opened while Ctrl is still held (the shortcut that opened it) is selected alone: the
// list does not take the held key for a Ctrl-click that adds to the selection.
TEST_F(WorkbenchTest, ARunOpenedWithCtrlHeldIsSelectedAlone) {
  const QString ref = referenceRun(expectedConfig(4, 1, 1.0));
  const QString published =
      QString::fromStdString(testing::repoPath("docs/results/tetra_l3j_angles_seed1/ga"));
  ASSERT_TRUE(m_window->openRunFolder(published));
  QTest::keyPress(m_window.get(), Qt::Key_Control, Qt::ControlModifier);
  ASSERT_EQ(QGuiApplication::keyboardModifiers(), Qt::ControlModifier);
  ASSERT_TRUE(m_window->openRunFolder(ref));
  const QStringList selected = m_window->runsPanel()->selectedRuns();
  QTest::keyRelease(m_window.get(), Qt::Key_Control, Qt::ControlModifier);
  EXPECT_EQ(selected.join(" | ").toStdString(), QDir(ref).absolutePath().toStdString());
}

// A published run keeps config.json, generations.csv and champion.json only (the committed
// showcase run): it opens as a finished run, with its 101 generations and its champion.
TEST_F(WorkbenchTest, APublishedRunWithoutCheckpointOrWalkLogOpens) {
  const QString dir = QString::fromStdString(testing::repoPath("docs/results/tetra_l3j_angles_seed1/ga"));
  ASSERT_FALSE(QFileInfo::exists(dir + "/checkpoint.json"));
  ASSERT_TRUE(m_window->openRunFolder(dir));
  EXPECT_EQ(m_window->chartsPanel()->fitnessPointCount(), lineCount(dir + "/generations.csv") - 1);
  EXPECT_EQ(m_window->chartsPanel()->scatterPointCount(), 0);
  const ChampionFile champion = readChampionFile((dir + "/champion.json").toStdString());
  ASSERT_TRUE(m_window->chartsPanel()->champion());
  EXPECT_EQ(m_window->chartsPanel()->champion()->distance, champion.figures.distance);
  EXPECT_EQ(m_window->chartsPanel()->referencePointCount(), champion.reference ? 1 : 0);
  auto* resume = m_window->findChild<QPushButton*>("resumeRun");
  ASSERT_NE(resume, nullptr);
  EXPECT_FALSE(resume->isEnabled());  // finished: nothing to continue
}

// A walk picked in the scatter replays with the generation + index chooser showing it (so Walk
// replays it again), and so does the champion.
TEST_F(WorkbenchTest, TheChooserShowsTheWalkBeingReplayed) {
  const QString ref = referenceRun(expectedConfig(4, 2, 1.0));
  ASSERT_TRUE(m_window->openRunFolder(ref));
  ViewportPanel* panel = m_window->viewportPanel();
  ReplayBar* bar = panel->bar();
  const WalkRecord last = m_window->chartsPanel()->walks().back();  // a walk of generation 2
  ASSERT_EQ(last.generation, 2);
  ASSERT_GT(last.index, 0);
  emit m_window->chartsPanel()->walkSelected(last.generation, last.index);
  panel->waitForReplay();
  ASSERT_TRUE(panel->replayRequest());
  EXPECT_EQ(panel->replayRequest()->index, last.index);
  EXPECT_EQ(bar->generationBox()->value(), 2);
  EXPECT_EQ(bar->indexBox()->value(), last.index);

  const ChampionFile champion = readChampionFile((ref + "/champion.json").toStdString());
  ASSERT_TRUE(m_window->replayChampion());
  panel->waitForReplay();
  EXPECT_EQ(bar->generationBox()->value(), champion.generation);
  EXPECT_EQ(bar->indexBox()->value(), static_cast<int>(champion.index));
}

// Walks per second with the window shown and its charts live (a figure to compare with
// `leggen-cli evolve` on the same settings; printed, not asserted: the machine's load varies).
// A walk clicked in the scatter while its generation is still walked has no row yet: the window
// says so and replays it as soon as the generation is recorded.
TEST_F(WorkbenchTest, AWalkClickedBeforeItsGenerationIsRecordedReplaysOnceItIs) {
  setTinyRun(4, 2);
  m_window->viewportPanel()->bar()->followChampionBox()->setChecked(false);
  QSignalSpy replays(m_window->viewportPanel(), &ViewportPanel::replayStarted);
  QSignalSpy generations(m_window->controller(), &EvolutionController::generationFinished);
  std::optional<std::pair<int, int>> clicked;
  QString messageAtClick;
  QObject::connect(m_window->controller(), &EvolutionController::walkDone, m_window.get(),
                   [&](int generation, int, int, qint64, const WalkRecord& walk) {
                     if (clicked || generation != 1) return;
                     clicked = {walk.generation, walk.index};
                     emit m_window->chartsPanel()->walkSelected(walk.generation, walk.index);
                     messageAtClick = m_window->lastMessage();
                   });
  ASSERT_TRUE(m_window->startRun());
  ASSERT_TRUE(waitForIdle(120000));
  ASSERT_TRUE(clicked);
  EXPECT_THAT(messageAtClick.toStdString(), ::testing::HasSubstr("Generation 1 is still being walked"));
  m_window->viewportPanel()->waitForReplay();
  ASSERT_EQ(replays.count(), 1);  // not before generation 1 was recorded, then once
  EXPECT_EQ(replays.at(0).at(0).toString().toStdString(),
            "generation 1, individual " + std::to_string(clicked->second));
  EXPECT_EQ(generations.count(), 3);
}

// Stop does not wait for the walks in progress: with walks of an hour (about 40 s of CPU each
// unless the robot falls), the run ends within a moment of stop(), its generation unrecorded.
TEST_F(WorkbenchTest, StopAbandonsTheWalksInProgressAtOnce) {
  setTinyRun(6, 1, 3600.0);
  QSignalSpy walkDone(m_window->controller(), &EvolutionController::walkDone);
  QSignalSpy ended(m_window->controller(), &EvolutionController::ended);
  ASSERT_TRUE(m_window->startRun());
  // Time on purpose: the walks get going (the workers start and walk for a while) before stop().
  QTest::qWait(1500);
  const int walked = walkDone.count();
  ASSERT_LT(walked, 6) << "every walk fell within 1.5 s: none left to abandon";
  QElapsedTimer clock;
  clock.start();
  m_window->controller()->stop();
  ASSERT_TRUE(ended.wait(30000));
  const qint64 ms = clock.elapsed();
  std::printf(
      "[ stop latency   ] %lld ms from stop() to the run's end (walks of an hour; %d of 6 had ended)\n",
      static_cast<long long>(ms), static_cast<int>(walkDone.count()));
  EXPECT_LT(ms, 3000) << "waited for a walk of an hour to end?";
  const RunStatus stopped = ended.at(0).at(0).value<RunStatus>();
  EXPECT_FALSE(stopped.finished);
  EXPECT_EQ(stopped.nextGeneration, 0);
  EXPECT_EQ(stopped.evaluationsUsed, 0);
}

// The window's walk workers run at nice 5 (below it, so it never waits behind them for a core);
// read from /proc while a run goes.
TEST_F(WorkbenchTest, WalkWorkersRunBelowTheWindowsPriority) {
  setTinyRun(8, 3, 2.0);
  QSignalSpy walkDone(m_window->controller(), &EvolutionController::walkDone);
  ASSERT_TRUE(m_window->startRun());
  ASSERT_TRUE(walkDone.wait(60000));
  std::vector<int> nices;
  for (const QString& pid : QDir("/proc").entryList(QDir::Dirs)) {
    const std::string stat = readBytes("/proc/" + pid + "/stat");
    const auto close = stat.rfind(')');
    if (close == std::string::npos || stat.find("(leggen-cli)") == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    std::vector<std::string> f{std::istream_iterator<std::string>(rest), {}};
    // f[1]: the parent (stat field 4); f[16]: the nice value (field 19).
    if (f.size() > 16 && std::stol(f[1]) == static_cast<long>(::getpid())) nices.push_back(std::stoi(f[16]));
  }
  m_window->controller()->stop();
  EXPECT_TRUE(waitForIdle(30000));
  EXPECT_EQ(nices, std::vector<int>(2, 5));  // two workers (setTinyRun), both at nice 5
}

TEST_F(WorkbenchTest, ThroughputWithTheWindowOpen) {
  setTinyRun(16, 6, 8.0);
  m_window->resize(1280, 800);
  m_window->show();
  QSignalSpy ended(m_window->controller(), &EvolutionController::ended);
  QElapsedTimer clock;
  clock.start();
  ASSERT_TRUE(m_window->startRun());
  ASSERT_TRUE(ended.wait(300000));
  const double s = clock.elapsed() / 1000.0;
  const int walks = lineCount(m_window->currentRunDir() + "/individuals.csv") - 1;
  std::printf("[ throughput     ] %d walks of 8 s in %.2f s with the window open: %.1f walks/s\n", walks, s,
              walks / s);
}

// At 1280×800 logical pixels, on any scale (CTest runs this also with QT_SCALE_FACTOR=2, as on a
// high-DPI screen): the window's minimum fits, every docked panel keeps a usable size, the
// forms' fields are not squeezed below their own minimum, and the picture has the screen's pixels.
TEST_F(WorkbenchTest, FitsAt1280By800OnAnyScale) {
  m_window->resize(1280, 800);
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  const qreal dpr = m_window->devicePixelRatioF();
  std::printf("[ scale          ] device pixel ratio %.1f\n", dpr);
  EXPECT_EQ(m_window->size(), QSize(1280, 800));
  EXPECT_LE(m_window->minimumSizeHint().width(), 1280);
  EXPECT_LE(m_window->minimumSizeHint().height(), 800);
  int docks = 0;
  for (const QDockWidget* dock : m_window->findChildren<QDockWidget*>()) {
    if (!dock->isVisible()) continue;  // behind another dock's tab
    ++docks;
    EXPECT_GE(dock->widget()->width(), 200) << dock->windowTitle().toStdString();
    EXPECT_GE(dock->widget()->height(), 120) << dock->windowTitle().toStdString();
  }
  EXPECT_GE(docks, 3);  // Evolution (tabbed with Robot), Charts, Runs
  for (const char* name : {"ga.population", "walk.time", "seed"}) {
    const QWidget* field = m_window->evolutionPanel()->findChild<QWidget*>(name);
    ASSERT_NE(field, nullptr) << name;
    EXPECT_GE(field->width(), field->minimumSizeHint().width()) << name;
  }
  const QImage image = m_window->grab().toImage();
  EXPECT_EQ(image.size(), (QSizeF(1280, 800) * dpr).toSize());
}

// At the default 1280 × 800 the scatter's plot keeps most of its chart's width: the charts panel
// is narrow (400 px), so the legend (12 generations in 8 bunches, champion, reference) is in rows
// under the plot, every entry in its colour. At its side, entries such as "generation 9–10" and
// "champion (F 0.481)" took 150 of the chart's 400 px, leaving the plot 40 %.
TEST_F(WorkbenchTest, AtTheDefaultSizeTheScattersLegendLeavesThePlotItsWidth) {
  m_window->resize(1280, 800);
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  ChartsPanel* charts = m_window->chartsPanel();
  charts->clear(12, "TetraL3J (a run)");
  for (int generation = 0; generation < 12; ++generation)
    charts->addWalks({{generation, 0, 0.1 * generation, 0.05 * generation, 0.5, 2.0},
                      {generation, 1, 0.2, 0.3, 0.4, 2.0}});
  charts->setChampion({11, 0, 1.1, 0.55, 0.5, 2.0});
  charts->setReferenceCheck(0.002, {-1, -1, 1.0, 0.5, 0.6, 2.0});
  QApplication::processEvents();
  QChart* scatter = chartTitled(*charts, "Instability against distance");
  ASSERT_NE(scatter, nullptr);
  EXPECT_FALSE(scatter->legend()->isVisible());
  const LegendStrip* strip = charts->legendStrip();
  ASSERT_TRUE(strip->isVisible());
  QStringList labels;
  for (const LegendStrip::Entry& e : strip->entries()) labels << e.label;
  // 12 generations in 8 bunches (⌊8g / 12⌋), the champion and where it lands at the reference step.
  EXPECT_EQ(labels, (QStringList{"gen 0–1", "gen 2", "gen 3–4", "gen 5", "gen 6–7", "gen 8", "gen 9–10",
                                 "gen 11", "champion", "reference"}));
  EXPECT_EQ(strip->entries().at(3).color, rampColor(3, 8));
  EXPECT_TRUE(strip->entries().at(9).hollow);
  // Every entry inside the strip (the rows wrap, none is cut off at the panel's edge).
  for (const QLabel* label : strip->findChildren<QLabel*>("legendLabel"))
    EXPECT_TRUE(strip->rect().contains(QRect(label->mapTo(strip, QPoint(0, 0)), label->size())))
        << label->text().toStdString();
  const double share = scatter->plotArea().width() / scatter->size().width();
  std::printf("[ plot           ] %.0f of %.0f px\n", scatter->plotArea().width(), scatter->size().width());
  EXPECT_GE(share, 0.7);
  // And neither chart is squeezed: the fitness chart and the scatter's box (its legend under it)
  // share the column's height about evenly, each at least 40 % of it.
  QChart* fitness = chartTitled(*charts, "Fitness per generation");
  ASSERT_NE(fitness, nullptr);
  const double column = charts->height();
  EXPECT_GE(fitness->size().height(), 0.4 * column) << fitness->size().height() << " of " << column;
  EXPECT_GE(scatter->size().height() + strip->height(), 0.4 * column);
}

// At the default 1280 × 800 the Runs list shows a batch's runs one line each: the 36 runs of
// docs/results/paper-small/first-method under their batch fit the list at once, each entry one
// text line high (at two lines each, as before, about 17 fitted its 594 px).
TEST_F(WorkbenchTest, AtTheDefaultSizeTheRunsListShowsABatchsRunsOneLineEach) {
  m_window->resize(1280, 800);
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  const QString dir = QString::fromStdString(testing::repoPath("docs/results/paper-small/first-method"));
  ASSERT_TRUE(m_window->openRunFolder(dir)) << m_window->lastMessage().toStdString();
  auto* tree = m_window->runsPanel()->findChild<QTreeWidget*>("runList");
  ASSERT_NE(tree, nullptr);
  ASSERT_TRUE(QTest::qWaitFor([&] { return tree->isVisible(); }));
  QTreeWidgetItem* batch = tree->topLevelItem(0);
  ASSERT_EQ(batch->childCount(), 36);
  batch->setExpanded(true);
  QApplication::processEvents();
  const int line = tree->fontMetrics().height();
  int shown = 0;
  for (int i = 0; i < batch->childCount(); ++i) {
    const QRect rect = tree->visualItemRect(batch->child(i));
    EXPECT_LT(rect.height(), 2 * line) << batch->child(i)->text(0).toStdString();
    shown += tree->viewport()->rect().contains(rect) ? 1 : 0;
  }
  std::printf("[ rows           ] %d of 36 runs in a %d-px list\n", shown, tree->viewport()->height());
  EXPECT_EQ(shown, 36);
}

// At the default 1280 × 800 the viewport has the room — the widest column, at least 40 % of the
// window's width and 60 % of its height — and every control is on screen: each button, box and
// slider of the replay bar inside the bar (no » menu anywhere), a replay's whole readout inside
// its box, and every choice of every combo box whole in the Evolution, Robot and Runs tabs.
TEST_F(WorkbenchTest, AtTheDefaultSizeTheViewportHasTheRoomAndEveryControlIsOnScreen) {
  m_window->resize(1280, 800);
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  QApplication::processEvents();
  ViewportPanel* panel = m_window->viewportPanel();
  ReplayBar* bar = panel->bar();
  const int viewWidth = panel->width(), viewHeight = panel->height() - bar->height();
  std::printf("[ layout         ] viewport %d x %d of the window's 1280 x 800, replay bar %d px high\n",
              viewWidth, viewHeight, bar->height());
  EXPECT_GE(viewWidth, 0.4 * 1280);
  EXPECT_GE(viewHeight, 0.6 * 800);
  for (const char* column : {"evolutionDock", "chartsDock"})  // the left and right columns
    EXPECT_LT(m_window->findChild<QDockWidget*>(column)->width(), viewWidth) << column;

  int controls = 0;
  for (QWidget* w : bar->findChildren<QWidget*>()) {
    if (!qobject_cast<QAbstractButton*>(w) && !qobject_cast<QAbstractSpinBox*>(w) &&
        !qobject_cast<QComboBox*>(w) && !qobject_cast<QSlider*>(w))
      continue;
    ++controls;
    EXPECT_TRUE(w->isVisible()) << w->metaObject()->className() << " " << w->objectName().toStdString();
    EXPECT_TRUE(bar->rect().contains(QRect(w->mapTo(bar, QPoint(0, 0)), w->size())))
        << w->metaObject()->className() << " " << w->objectName().toStdString();
  }
  // Back, play, step, speed, timeline, loop; champion, gen, #, walk; design, follow the
  // champion; 4 camera views; follow robot, trails, contacts.
  EXPECT_EQ(controls, 19);
  for (const QWidget* w : m_window->findChildren<QWidget*>("qt_toolbar_ext_button"))
    EXPECT_FALSE(w->isVisible());

  QLabel* readout = bar->readout();
  bar->setReadout(readoutText({"t 60.00 / 60.00 s", "D 12.345 m   G 0.5321 rad/s   B 2.005   F 12.9913",
                               "= the recorded figures, exactly"}));
  EXPECT_LE(readout->heightForWidth(readout->width()), readout->height()) << readout->width();
  for (const QString& line : readout->text().split('\n'))
    EXPECT_LE(readout->fontMetrics().horizontalAdvance(line), readout->width()) << line.toStdString();

  for (const char* name : {"evolutionDock", "robotDock", "runsDock"}) {
    auto* dock = m_window->findChild<QDockWidget*>(name);
    ASSERT_NE(dock, nullptr) << name;
    dock->raise();
    QApplication::processEvents();
    ASSERT_TRUE(dock->isVisible()) << name;
    for (QComboBox* box : dock->findChildren<QComboBox*>()) {
      QStyleOptionComboBox option;
      option.initFrom(box);
      option.editable = box->isEditable();
      option.frame = box->hasFrame();
      const QRect field =
          box->style()->subControlRect(QStyle::CC_ComboBox, &option, QStyle::SC_ComboBoxEditField, box);
      for (int i = 0; i < box->count(); ++i)
        EXPECT_LE(box->fontMetrics().horizontalAdvance(box->itemText(i)), field.width())
            << name << " " << box->objectName().toStdString() << ": " << box->itemText(i).toStdString();
    }
  }
}

// Space plays and pauses the replay wherever the focus is in the window — on a check box or the
// timeline of the replay bar, which do not take it — but a field being typed into keeps it.
TEST_F(WorkbenchTest, SpacePlaysAndPausesTheReplayUnlessAFieldIsTypedInto) {
  ASSERT_NO_FATAL_FAILURE(replayTheReferenceChampionInTheActiveWindow());
  ViewportPanel* panel = m_window->viewportPanel();
  ReplayPlayer* player = panel->player();
  player->pause();
  auto space = [&](QWidget* focus) {
    focus->setFocus();
    EXPECT_TRUE(QTest::qWaitFor([&] { return focus->hasFocus(); }, 2000)) << focus->metaObject()->className();
    QTest::keyClick(focus, Qt::Key_Space);
  };
  QCheckBox* loop = panel->bar()->loopBox();
  space(loop);
  EXPECT_TRUE(player->playing());
  EXPECT_FALSE(loop->isChecked());  // the check box did not take the key
  space(panel->bar()->timeline());
  EXPECT_FALSE(player->playing());
  // A spin box is typed into: Space is its (and nothing plays).
  space(panel->bar()->generationBox());
  EXPECT_FALSE(player->playing());
  m_window->findChild<QDockWidget*>("robotDock")->raise();
  space(m_window->findChild<QDoubleSpinBox*>("body.mass"));
  EXPECT_FALSE(player->playing());
}

// The replay's keys, from the timeline: Right and Left step one recorded frame (and pause), End
// and Home go to the last and the first frame, ] and [ step the speed box; a spin box being typed
// into keeps its arrows.
TEST_F(WorkbenchTest, ReplayKeysStepSeekAndChangeTheSpeed) {
  ASSERT_NO_FATAL_FAILURE(replayTheReferenceChampionInTheActiveWindow());
  ViewportPanel* panel = m_window->viewportPanel();
  ReplayPlayer* player = panel->player();
  const ReplayRecording& recording = *player->recording();
  ASSERT_GT(recording.frames.size(), 3u);
  QWidget* timeline = panel->bar()->timeline();
  timeline->setFocus();
  ASSERT_TRUE(QTest::qWaitFor([&] { return timeline->hasFocus(); }, 2000));
  auto key = [&](Qt::Key k, QWidget* where) { QTest::keyClick(where, k); };
  key(Qt::Key_Home, timeline);
  EXPECT_EQ(player->time(), recording.frames[0].time);
  key(Qt::Key_Right, timeline);
  EXPECT_FALSE(player->playing());
  EXPECT_EQ(player->time(), recording.frames[1].time);
  key(Qt::Key_Right, timeline);
  key(Qt::Key_Left, timeline);
  EXPECT_EQ(player->time(), recording.frames[1].time);
  key(Qt::Key_End, timeline);
  EXPECT_EQ(player->time(), recording.duration());
  QComboBox* speed = panel->bar()->speedBox();
  ASSERT_EQ(speed->currentText(), "1×");
  key(Qt::Key_BracketRight, timeline);
  EXPECT_EQ(speed->currentText(), "2×");
  EXPECT_EQ(player->speed(), 2.0);
  key(Qt::Key_BracketLeft, timeline);
  key(Qt::Key_BracketLeft, timeline);
  EXPECT_EQ(speed->currentText(), "0.5×");
  EXPECT_EQ(player->speed(), 0.5);
  // In a spin box the arrows are its own: the replay stays where it was.
  key(Qt::Key_Home, timeline);
  QAbstractSpinBox* generation = panel->bar()->generationBox();
  generation->setFocus();
  ASSERT_TRUE(QTest::qWaitFor([&] { return generation->hasFocus(); }, 2000));
  key(Qt::Key_Right, generation);
  EXPECT_EQ(player->time(), recording.frames[0].time);
}

// The replay bar's title changes with what is replayed: its controls stay where they are (a click
// aimed at one lands in it), a title that fits is shown whole, a longer one ends in "…" inside
// the bar.
TEST_F(WorkbenchTest, TheReplayBarsControlsStayPutWhenTheTitleChanges) {
  m_window->resize(1280, 800);
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  ReplayBar* bar = m_window->viewportPanel()->bar();
  auto positions = [&] {
    QApplication::processEvents();
    QApplication::processEvents();
    std::map<QWidget*, QRect> where;
    for (QWidget* w : bar->findChildren<QWidget*>())
      if (w->isVisible() && (qobject_cast<QAbstractButton*>(w) || qobject_cast<QAbstractSpinBox*>(w) ||
                             qobject_cast<QComboBox*>(w) || qobject_cast<QSlider*>(w)))
        where[w] = QRect(w->mapTo(bar, QPoint(0, 0)), w->size());
    return where;
  };
  const QString shortTitle = "Replay: generation 1, individual 2";
  bar->setTitle(shortTitle);
  const auto before = positions();
  ASSERT_GE(before.size(), 10u);
  EXPECT_EQ(bar->title()->shownText(), shortTitle);
  const QString longTitle = "Replay: champion (generation 1234, individual 56) of " + QString(200, 'x');
  bar->setTitle(longTitle);
  EXPECT_EQ(positions(), before);
  EXPECT_TRUE(bar->title()->shownText().endsWith(QChar(0x2026))) << bar->title()->shownText().toStdString();
  EXPECT_LE(bar->title()->geometry().right(), bar->width());
  EXPECT_EQ(bar->title()->toolTip(), longTitle);
  bar->setTitle("Design preview");
  EXPECT_EQ(positions(), before);
}

TEST_F(WorkbenchTest, ScreenshotDuringARun) {
  setTinyRun(16, 12, 8.0);
  m_window->resize(1280, 800);
  m_window->show();
  QSignalSpy generations(m_window->controller(), &EvolutionController::generationFinished);
  ASSERT_TRUE(m_window->startRun());
  while (generations.count() < 8) ASSERT_TRUE(generations.wait(60000));
  // Time on purpose, for the picture only: the last walk signals arrive and the charts repaint.
  QTest::qWait(150);
  const QImage image = m_window->grab().toImage();
  EXPECT_EQ(image.size(), QSize(1280, 800) * image.devicePixelRatio());
  // Offscreen there is no OpenGL (the viewport shows its message): the README's screenshot, with
  // the viewport, is made under Xvfb by tests/ui/viewport/viewport_gl_test.cpp.
  const QString path = QString::fromStdString(::testing::TempDir()) + "/screenshot-workbench-offscreen.png";
  EXPECT_TRUE(image.save(path)) << path.toStdString();
  m_window->controller()->stop();
  EXPECT_TRUE(waitForIdle(30000));
}

// A genome file of `robot` with the default parameters, every gene at random (seed 3).
QString writeGenome(const QString& path, const RobotSpec& robot) {
  const RobotModel model = buildRobotModel(robot, "test");
  const GenomeLayout layout = genomeLayout(GaitMethod::Angles, GaitPattern::Trot, model, defaultParams());
  Rng rng(3);
  std::ofstream(path.toStdString()) << genomeToJsonText(robot.name, GaitMethod::Angles, GaitPattern::Trot,
                                                        layout, randomGenome(layout, rng));
  return path;
}

const QString& publishedRun() {
  static const QString dir =
      QString::fromStdString(testing::repoPath("docs/results/tetra_l3j_angles_seed1/ga"));
  return dir;
}

// File → Open gait… with a champion.json: the viewport replays that champion, with its robot
// and parameters, and its readout ends on the figures the file records (the re-walk gives them).
TEST_F(WorkbenchTest, OpeningAChampionReplaysItWithItsRecordedFigures) {
  const QString path = publishedRun() + "/champion.json";
  const ChampionFile champion = readChampionFile(path.toStdString());
  ViewportPanel* panel = m_window->viewportPanel();
  ASSERT_TRUE(panel->designMode());
  ASSERT_TRUE(m_window->openGait(path)) << m_window->lastMessage().toStdString();
  panel->waitForReplay();
  EXPECT_FALSE(panel->designMode());
  ASSERT_TRUE(panel->replayRequest());
  EXPECT_EQ(panel->replayRequest()->generation, champion.generation);
  EXPECT_EQ(panel->replayRequest()->index, static_cast<int>(champion.index));
  EXPECT_EQ(panel->replayRequest()->genes, champion.genes);
  EXPECT_EQ(panel->replayRequest()->setup.robot.name, champion.setup.robot.name);
  ASSERT_TRUE(panel->replayRequest()->recorded);
  EXPECT_TRUE(sameFigures(*panel->replayRequest()->recorded, champion.figures));
  ASSERT_TRUE(panel->recording());
  EXPECT_TRUE(panel->recording()->hasRecorded);
  EXPECT_TRUE(panel->recording()->matchesRecorded);
  EXPECT_THAT(m_window->statusBar()->currentMessage().toStdString(), ::testing::HasSubstr("champion.json"));
}

// A genome file walks on the current robot with the Evolution panel's parameters; one that does
// not fit the robot is refused with the loader's reasons, and the replay on screen stays.
TEST_F(WorkbenchTest, AGenomeFileReplaysOnTheCurrentRobotOrSaysWhyItDoesNot) {
  const QString path = writeGenome(m_tmp.filePath("tetra.genome.json"), robotPreset("TetraL3J"));
  ViewportPanel* panel = m_window->viewportPanel();
  ASSERT_TRUE(m_window->openGait(path)) << m_window->lastMessage().toStdString();
  panel->waitForReplay();
  ASSERT_TRUE(panel->replayRequest());
  EXPECT_FALSE(panel->replayRequest()->recorded);  // nothing recorded for a genome file
  EXPECT_EQ(panel->replayRequest()->setup.robot.name, "TetraL3J");
  EXPECT_THAT(panel->replayRequest()->label, ::testing::HasSubstr("tetra.genome.json"));
  ASSERT_TRUE(panel->recording());
  const std::vector<double> genes = panel->replayRequest()->genes;

  m_window->loadPreset("HexaL3J");
  EXPECT_FALSE(m_window->openGait(path));
  const std::string message = m_window->lastMessage().toStdString();
  EXPECT_THAT(message, ::testing::HasSubstr("does not fit the robot HexaL3J"));
  EXPECT_THAT(message, ::testing::HasSubstr("genes.s0.ML.hip: missing"));  // the loader's reason
  EXPECT_NE(m_window->findChild<QMessageBox*>("errorBox"), nullptr);
  panel->waitForReplay();
  ASSERT_TRUE(panel->replayRequest());
  EXPECT_EQ(panel->replayRequest()->genes, genes);
}

// `leggen FILE`: the argument is read as main does, and opened by what it is.
TEST_F(WorkbenchTest, TheCommandLineOpensARobotARunABatchOrAGait) {
  EXPECT_EQ(fileArgument({"leggen"}), QString());
  const auto open = [&](const QString& path) {
    EXPECT_EQ(fileArgument({"leggen", path}), path);
    return m_window->openPath(fileArgument({"leggen", path}));
  };
  const QString robot = QString::fromStdString(testing::repoPath("robots/hexa_l2j.json"));
  ASSERT_TRUE(open(robot)) << m_window->lastMessage().toStdString();
  EXPECT_EQ(QFileInfo(m_window->document()->filePath()).absoluteFilePath(),
            QFileInfo(robot).absoluteFilePath());
  EXPECT_EQ(m_window->document()->spec().name, "HexaL2J");

  ASSERT_TRUE(open(publishedRun())) << m_window->lastMessage().toStdString();
  EXPECT_EQ(m_window->chartsRunDir(), QDir(publishedRun()).absolutePath());

  const QString batch = QString::fromStdString(testing::repoPath("docs/results/paper-small"));
  ASSERT_TRUE(open(batch)) << m_window->lastMessage().toStdString();
  EXPECT_TRUE(m_window->runsPanel()->runs().contains(QDir(batch).absolutePath()));
  EXPECT_TRUE(m_window->chartsRunDir().isEmpty());  // a batch shown, not a run

  ASSERT_TRUE(open(publishedRun() + "/champion.json")) << m_window->lastMessage().toStdString();
  m_window->viewportPanel()->waitForReplay();
  ASSERT_TRUE(m_window->viewportPanel()->replayRequest());
  EXPECT_TRUE(m_window->viewportPanel()->replayRequest()->recorded);

  const QString genome = writeGenome(m_tmp.filePath("hexa2.json"), robotPreset("HexaL2J"));
  ASSERT_TRUE(open(genome)) << m_window->lastMessage().toStdString();  // on the robot opened above
  m_window->viewportPanel()->waitForReplay();
  EXPECT_THAT(m_window->viewportPanel()->replayRequest()->label, ::testing::HasSubstr("hexa2.json"));
}

// What is none of them is named, with why, in a message box and the status bar.
TEST_F(WorkbenchTest, AFileOfNoKindTheWorkbenchOpensIsNamedWithWhy) {
  const QString params = QString::fromStdString(testing::repoPath("resources/params/paper.json"));
  const QString text = m_tmp.filePath("notes.txt");
  std::ofstream(text.toStdString()) << "not json\n";
  const QString folder = m_tmp.filePath("empty");
  ASSERT_TRUE(QDir().mkpath(folder));
  for (const auto& [path, why] : {std::pair{params, "a parameter file"}, std::pair{text, "not JSON"},
                                  std::pair{folder, "neither a run folder"},
                                  std::pair{m_tmp.filePath("missing.json"), "no such file"}}) {
    const std::string robotBefore = robotToJsonText(m_window->document()->spec());
    EXPECT_FALSE(m_window->openPath(path)) << path.toStdString();
    EXPECT_THAT(m_window->lastMessage().toStdString(), ::testing::HasSubstr(path.toStdString()));
    EXPECT_THAT(m_window->lastMessage().toStdString(), ::testing::HasSubstr(why));
    EXPECT_THAT(m_window->statusBar()->currentMessage().toStdString(),
                ::testing::HasSubstr(QFileInfo(path).fileName().toStdString()));
    EXPECT_EQ(robotToJsonText(m_window->document()->spec()), robotBefore);
  }
  auto* box = m_window->findChild<QMessageBox*>("errorBox");
  ASSERT_NE(box, nullptr);
  EXPECT_THAT(box->windowTitle().toStdString(), ::testing::HasSubstr("Cannot open"));
  // A robot file is no gait: Open gait… says so.
  EXPECT_FALSE(m_window->openGait(QString::fromStdString(testing::repoPath("robots/tetra_l3j.json"))));
  EXPECT_THAT(m_window->lastMessage().toStdString(), ::testing::HasSubstr("not a gait file"));
}

// Files dropped on the window open as on the command line, a robot first: a genome of that
// robot dropped with it walks on it.
TEST_F(WorkbenchTest, FilesDroppedOnTheWindowOpen) {
  const QString genome = writeGenome(m_tmp.filePath("hexa3.json"), robotPreset("HexaL3J"));
  const QString robot = QString::fromStdString(testing::repoPath("robots/hexa_l3j.json"));
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(genome), QUrl::fromLocalFile(robot)});
  QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(m_window.get(), &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(m_window.get(), &drop);
  EXPECT_EQ(m_window->document()->spec().name, "HexaL3J");
  m_window->viewportPanel()->waitForReplay();
  ASSERT_TRUE(m_window->viewportPanel()->replayRequest()) << m_window->lastMessage().toStdString();
  EXPECT_EQ(m_window->viewportPanel()->replayRequest()->setup.robot.name, "HexaL3J");

  QMimeData text;
  text.setText("no file");
  QDragEnterEvent refused(QPoint(10, 10), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(m_window.get(), &refused);
  EXPECT_FALSE(refused.isAccepted());
}

QDockWidget* dockNamed(MainWindow* window, const char* name) {
  auto* d = window->findChild<QDockWidget*>(name);
  EXPECT_NE(d, nullptr) << name;
  return d;
}

// The tab in front of the dock tabs that include `title` (empty: no such tabs).
QString frontTab(MainWindow* window, const QString& title) {
  for (QTabBar* bar : window->findChildren<QTabBar*>())
    for (int i = 0; i < bar->count(); ++i)
      if (bar->tabText(i) == title) return bar->tabText(bar->currentIndex());
  return {};
}

// View → Reset layout: panels moved, floated and closed by hand, and the tool bar hidden, are
// all back: the forms and runs tabbed on the left (Evolution in front), the charts on the right.
TEST_F(WorkbenchTest, ResetLayoutPutsThePanelsBackWhereTheyWereAtFirst) {
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  QDockWidget* evolution = dockNamed(m_window.get(), "evolutionDock");
  QDockWidget* robot = dockNamed(m_window.get(), "robotDock");
  QDockWidget* runs = dockNamed(m_window.get(), "runsDock");
  QDockWidget* charts = dockNamed(m_window.get(), "chartsDock");
  auto* tools = m_window->findChild<QToolBar*>("mainToolBar");
  ASSERT_NE(tools, nullptr);
  const int chartsWidth = charts->width();
  runs->raise();
  m_window->addDockWidget(Qt::LeftDockWidgetArea, charts);  // as a drag to the left would
  m_window->addDockWidget(Qt::BottomDockWidgetArea, runs);
  robot->setFloating(true);
  evolution->close();
  tools->hide();
  ASSERT_EQ(m_window->dockWidgetArea(charts), Qt::LeftDockWidgetArea);
  ASSERT_EQ(m_window->dockWidgetArea(runs), Qt::BottomDockWidgetArea);

  auto* reset = m_window->findChild<QAction*>("resetLayoutAction");
  ASSERT_NE(reset, nullptr);
  reset->trigger();
  EXPECT_EQ(m_window->dockWidgetArea(charts), Qt::RightDockWidgetArea);
  for (QDockWidget* d : {evolution, robot, runs}) {
    EXPECT_EQ(m_window->dockWidgetArea(d), Qt::LeftDockWidgetArea) << d->objectName().toStdString();
    EXPECT_FALSE(d->isFloating()) << d->objectName().toStdString();
    EXPECT_TRUE(d->toggleViewAction()->isChecked()) << d->objectName().toStdString();
  }
  const QList<QDockWidget*> tabbed = m_window->tabifiedDockWidgets(evolution);
  EXPECT_EQ(tabbed.size(), 2);
  EXPECT_TRUE(tabbed.contains(robot) && tabbed.contains(runs));
  EXPECT_TRUE(QTest::qWaitFor([&] { return evolution->isVisible() && charts->isVisible(); }));
  EXPECT_EQ(frontTab(m_window.get(), "Evolution"), "Evolution");  // Robot and Runs behind it
  EXPECT_TRUE(tools->isVisible());
  EXPECT_NEAR(charts->width(), chartsWidth, 10);
}

// View → Maximise viewport (F11) hides every panel and the tool bar, the viewport taking the
// window; again brings back the layout as it was (a panel moved by hand stays moved), and a
// window closed maximised keeps the panels for the next session.
TEST_F(WorkbenchTest, MaximiseViewportHidesThePanelsAndBringsThemBack) {
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  QAction* maximise = m_window->maximiseViewportAction();
  ASSERT_TRUE(maximise->isCheckable());
  EXPECT_EQ(maximise->shortcut(), QKeySequence(Qt::Key_F11));
  QDockWidget* charts = dockNamed(m_window.get(), "chartsDock");
  QDockWidget* evolution = dockNamed(m_window.get(), "evolutionDock");
  m_window->addDockWidget(Qt::BottomDockWidgetArea, charts);
  auto* tools = m_window->findChild<QToolBar*>("mainToolBar");
  ASSERT_TRUE(QTest::qWaitFor([&] { return charts->isVisible(); }));
  const int viewportWidth = m_window->viewportPanel()->width();

  maximise->trigger();
  EXPECT_TRUE(maximise->isChecked());
  for (QDockWidget* d : m_window->findChildren<QDockWidget*>())
    EXPECT_FALSE(d->isVisible()) << d->objectName().toStdString();
  EXPECT_FALSE(tools->isVisible());
  EXPECT_TRUE(QTest::qWaitFor([&] { return m_window->viewportPanel()->width() > viewportWidth; }));
  EXPECT_TRUE(m_window->menuBar()->isVisible());  // the way back stays in sight

  maximise->trigger();
  EXPECT_FALSE(maximise->isChecked());
  EXPECT_TRUE(QTest::qWaitFor([&] { return charts->isVisible() && evolution->isVisible(); }));
  EXPECT_EQ(m_window->dockWidgetArea(charts), Qt::BottomDockWidgetArea);
  EXPECT_TRUE(tools->isVisible());

  // Reset layout ends it too.
  maximise->trigger();
  m_window->resetLayout();
  EXPECT_FALSE(maximise->isChecked());
  EXPECT_TRUE(QTest::qWaitFor([&] { return charts->isVisible(); }));
  EXPECT_EQ(m_window->dockWidgetArea(charts), Qt::RightDockWidgetArea);

  maximise->trigger();
  ASSERT_TRUE(m_window->close());
  m_window = std::make_unique<MainWindow>();
  m_window->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(m_window.get()));
  EXPECT_TRUE(QTest::qWaitFor([&] { return dockNamed(m_window.get(), "chartsDock")->isVisible(); }));
  EXPECT_FALSE(m_window->maximiseViewportAction()->isChecked());
}

// Help → Keyboard shortcuts lists every action that has a shortcut, once, with its keys, and
// nothing else; it is read from the actions, so one added later is listed the next time.
TEST_F(WorkbenchTest, TheShortcutsDialogListsExactlyTheActionsWithShortcuts) {
  auto* help = m_window->findChild<QAction*>("shortcutsAction");
  ASSERT_NE(help, nullptr);
  const auto expected = [&] {
    std::map<QObject*, QString> keys;
    for (QAction* a : m_window->findChildren<QAction*>()) {
      QStringList k;
      for (const QKeySequence& key : a->shortcuts()) k << key.toString(QKeySequence::NativeText);
      if (!k.isEmpty()) keys[a] = k.join(" or ");
    }
    return keys;
  };
  const auto listed = [&] {
    help->trigger();
    ShortcutsDialog* dialog = nullptr;
    EXPECT_TRUE(QTest::qWaitFor([&] {
      for (auto* d : m_window->findChildren<ShortcutsDialog*>())
        if (d->isVisible()) dialog = d;
      return dialog != nullptr;
    }));
    std::map<QObject*, QString> keys;
    std::map<QString, QString> byText;
    if (!dialog) return std::pair{keys, byText};
    QTreeWidget* list = dialog->list();
    for (int i = 0; i < list->topLevelItemCount(); ++i) {
      QTreeWidgetItem* item = list->topLevelItem(i);
      QObject* action = item->data(0, ShortcutsDialog::kActionRole).value<QObject*>();
      EXPECT_EQ(keys.count(action), 0u) << item->text(0).toStdString() << " is listed twice";
      keys[action] = item->text(1);
      byText[item->text(0)] = item->text(1);
    }
    dialog->close();
    return std::pair{keys, byText};
  };
  const auto want = expected();
  ASSERT_GE(want.size(), 10u);
  const auto [got, byText] = listed();
  EXPECT_EQ(got, want);
  EXPECT_EQ(byText.at("Start"), "F5");
  EXPECT_EQ(byText.at("Maximise viewport"), "F11");
  EXPECT_EQ(byText.at("Open gait…"), QKeySequence(Qt::CTRL | Qt::Key_G).toString(QKeySequence::NativeText));

  auto* added = new QAction("Something new", m_window.get());
  added->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_K));
  m_window->addAction(added);
  const auto [again, againByText] = listed();
  EXPECT_EQ(again, expected());
  EXPECT_EQ(againByText.count("Something new"), 1u);
}

// Help → Documentation (F1) opens the source tree's docs folder, the one this test is built from;
// when it cannot be opened, or there is none, it says where the docs are.
TEST_F(WorkbenchTest, HelpDocumentationOpensTheDocsFolderOrSaysWhereItIs) {
  const QString docs = QDir(QString::fromStdString(testing::repoPath("docs"))).canonicalPath();
  EXPECT_EQ(documentationDirectory(), docs);
  QList<QUrl> opened;
  bool opens = true;
  m_window->setUrlOpener([&](const QUrl& url) {
    opened << url;
    return opens;
  });
  auto* action = m_window->findChild<QAction*>("documentationAction");
  ASSERT_NE(action, nullptr);
  EXPECT_EQ(action->shortcut(), QKeySequence(QKeySequence::HelpContents));
  action->trigger();
  ASSERT_EQ(opened.size(), 1);
  EXPECT_EQ(opened.front(), QUrl::fromLocalFile(docs));

  opens = false;
  EXPECT_FALSE(m_window->showDocumentation());
  EXPECT_THAT(m_window->lastMessage().toStdString(), ::testing::HasSubstr(docs.toStdString()));
  EXPECT_NE(m_window->findChild<QMessageBox*>("documentationBox"), nullptr);

  // Looked for from a folder with no docs above it: none; with ours above it: found.
  EXPECT_EQ(documentationDirectory(m_tmp.path()), QString());
  ASSERT_TRUE(QDir().mkpath(m_tmp.filePath("tree/docs")));
  ASSERT_TRUE(QDir().mkpath(m_tmp.filePath("tree/build/release/app")));
  std::ofstream(m_tmp.filePath("tree/docs/workbench.md").toStdString()) << "# The workbench\n";
  EXPECT_EQ(documentationDirectory(m_tmp.filePath("tree/build/release/app")),
            QDir(m_tmp.filePath("tree/docs")).canonicalPath());
}

}  // namespace
}  // namespace leggen::ui

// Planning in the workbench: what Start and Run batch would cost, the batch dialog's seeds,
// overrides and workers, parameter files, the settings kept between sessions, and the part of a
// walk a video renders. Under the offscreen platform, with real files and real batches.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <fstream>

#include "leggen/robot/robot_model.h"
#include "leggen/run/experiment_set.h"
#include "leggen/run/run_folder.h"
#include "test_support.h"
#include "workbench/batch_dialog.h"
#include "workbench/evolution_controller.h"
#include "workbench/evolution_panel.h"
#include "workbench/main_window.h"
#include "workbench/robot_presets.h"
#include "workbench/run_status_bar.h"
#include "workbench/video_dialog.h"
#include "workbench/walk_cost_probe.h"

namespace leggen::ui {
namespace {

using ::testing::HasSubstr;

// An experiment set of one experiment, "A", with the paper's parameters and the given seeds (JSON).
QString writeSet(const QTemporaryDir& tmp, const std::string& seeds) {
  const QString set = tmp.filePath("set.json");
  std::ofstream(set.toStdString()) << R"({"schema": "leggen.experiments/1", "name": "plan", "seeds": )"
                                   << seeds << R"(, "experiments": [{"label": "A", "robot": ")"
                                   << testing::repoPath("robots/tetra_l2j.json")
                                   << R"(", "method": "angles"}]})";
  return set;
}

// "about N on W workers" as the dialog and the panel word it, for `seconds` of CPU on `workers`.
QString aboutOn(double cpuSeconds, int workers) {
  const int parallel = std::max(1, std::min(workers, QThread::idealThreadCount()));
  return QStringLiteral("about %1 on %2 %3")
      .arg(RunStatusBar::formatEstimate(cpuSeconds / parallel))
      .arg(workers)
      .arg(workers == 1 ? "worker" : "workers");
}

// Seeds, overrides and workers typed in the dialog make its plan (runs and walks: the budget of
// the overridden population and generations × the seeds) and its command line; what cannot run
// blocks Start with the reason.
TEST(BatchPlanTest, SeedsOverridesAndWorkersMakeThePlanAndTheCommandLine) {
  QTemporaryDir tmp;
  const QString set = writeSet(tmp, "10");
  const QString runs = tmp.filePath("runs");
  ASSERT_TRUE(QDir().mkpath(runs));
  BatchDialog dialog(tmp.path(), runs, 1);
  auto* setField = dialog.findChild<QLineEdit*>("batchSetFile");
  auto* folder = dialog.findChild<QLineEdit*>("batchFolder");
  auto* seeds = dialog.findChild<QLineEdit*>("batchSeeds");
  auto* overrides = dialog.findChild<QPlainTextEdit*>("batchOverrides");
  auto* workers = dialog.findChild<QSpinBox*>("batchWorkers");
  ASSERT_TRUE(setField && folder && seeds && overrides && workers);
  setField->setText(set);
  folder->setText("b");
  dialog.checkNow();
  ASSERT_TRUE(dialog.okButton()->isEnabled()) << dialog.note().toStdString();
  // The file's 10 seeds, the paper's GA: 50 × (100 + 1) walks each.
  EXPECT_THAT(dialog.plan().toStdString(),
              HasSubstr("1 experiment × 10 seeds = 10 runs: at most " +
                        QLocale().toString(10 * 50 * 101).toStdString() + " walks"));
  EXPECT_TRUE(dialog.seeds().empty());

  seeds->setText("2, 5");
  overrides->setPlainText("ga.population=6\n\n  ga.generations=2  \nwalk.time=0.5\n");
  workers->setValue(3);
  dialog.checkNow();
  ASSERT_TRUE(dialog.okButton()->isEnabled()) << dialog.note().toStdString();
  EXPECT_EQ(dialog.seeds(), (std::vector<std::uint64_t>{2, 5}));
  EXPECT_EQ(dialog.overrides(),
            (std::vector<std::string>{"ga.population=6", "ga.generations=2", "walk.time=0.5"}));
  EXPECT_EQ(dialog.workers(), 3);
  EXPECT_THAT(dialog.plan().toStdString(),
              HasSubstr("1 experiment × 2 seeds = 2 runs: at most 36 walks, about "));
  EXPECT_THAT(dialog.plan().toStdString(), HasSubstr(" on 3 workers."));
  // (A picture of the dialog, to look at: the test folder's batch-dialog.png.)
  dialog.resize(dialog.sizeHint().expandedTo(QSize(620, 0)));
  dialog.grab().save(QString::fromStdString(::testing::TempDir()) + "/batch-dialog.png");
  EXPECT_EQ(dialog.commandLine(), "leggen-cli batch " + set + " --out " + runs +
                                      "/b --seeds '2, 5' --set ga.population=6 --set ga.generations=2 "
                                      "--set walk.time=0.5 --workers 3");

  seeds->setText("5-3");
  dialog.checkNow();
  EXPECT_FALSE(dialog.okButton()->isEnabled());
  EXPECT_THAT(dialog.note().toStdString(), HasSubstr("the range 5-3 runs backwards"));
  seeds->setText("4");
  dialog.checkNow();
  ASSERT_TRUE(dialog.okButton()->isEnabled());
  overrides->setPlainText("walk.tme=3");
  dialog.okButton()->click();  // at once, before the typing pause ends: refused all the same
  EXPECT_NE(dialog.result(), QDialog::Accepted);
  EXPECT_FALSE(dialog.okButton()->isEnabled());
  EXPECT_THAT(dialog.note().toStdString(), HasSubstr("walk.tme"));
}

// An experiment whose robot is missing is named in the plan; when no run can start, Start is off.
TEST(BatchPlanTest, AnExperimentThatCannotStartIsNamed) {
  QTemporaryDir tmp;
  const QString set = tmp.filePath("bad.json");
  std::ofstream(set.toStdString()) << R"({"schema": "leggen.experiments/1", "seeds": 2,
    "experiments": [{"label": "gone", "robot": "no_such_robot.json", "method": "angles"}]})";
  BatchDialog dialog(tmp.path(), tmp.path(), 1);
  dialog.findChild<QLineEdit*>("batchSetFile")->setText(set);
  dialog.findChild<QLineEdit*>("batchFolder")->setText("b");
  dialog.checkNow();
  EXPECT_THAT(dialog.plan().toStdString(), HasSubstr("Cannot start: gone: "));
  EXPECT_THAT(dialog.plan().toStdString(), HasSubstr("no_such_robot.json"));
  EXPECT_FALSE(dialog.okButton()->isEnabled());
  EXPECT_EQ(dialog.note(), "No run of this batch can start.");
}

// A batch started with seeds and overrides runs exactly those seeds with those parameters, and
// its batch.json records them, as `leggen-cli batch --seeds --set` would.
TEST(BatchPlanTest, ABatchRunsTheChosenSeedsWithTheOverrides) {
  QTemporaryDir tmp;
  const QString set = writeSet(tmp, "3");
  const QString dir = tmp.filePath("batch");
  EvolutionController controller;
  controller.setWorkerProgram(QStringLiteral(LEG_CLI_PATH));
  QSignalSpy ended(&controller, &EvolutionController::batchEnded);
  ASSERT_TRUE(
      controller.startBatch(set, dir, 2, {2, 5}, {"ga.population=4", "ga.generations=1", "walk.time=0.5"}));
  ASSERT_TRUE(ended.wait(120000));
  const BatchStatus status = ended.at(0).at(0).value<BatchStatus>();
  EXPECT_EQ(status.runs, 2);
  EXPECT_EQ(status.failed, 0);
  EXPECT_FALSE(QDir(dir + "/A/seed-1").exists());
  for (const char* seed : {"seed-2", "seed-5"}) {
    const RunConfig config = readRunConfig((dir + "/A/" + seed).toStdString());
    EXPECT_EQ(config.setup.params.optimizer.ga.population, 4) << seed;
    EXPECT_EQ(config.setup.params.walk.time, 0.5) << seed;
  }
  const ExperimentSet recorded = loadExperimentSet((dir + "/batch.json").toStdString());
  EXPECT_EQ(recorded.seeds, (std::vector<std::uint64_t>{2, 5}));
  EXPECT_EQ(recorded.overrides,
            (std::vector<std::string>{"ga.population=4", "ga.generations=1", "walk.time=0.5"}));
}

// An estimate is said to two figures, in the unit that reads best.
TEST(EvolutionEstimateTest, AnEstimateIsSaidToTwoFigures) {
  EXPECT_EQ(RunStatusBar::formatEstimate(0.2), "1 s");
  EXPECT_EQ(RunStatusBar::formatEstimate(45.4), "45 s");
  EXPECT_EQ(RunStatusBar::formatEstimate(1317.0), "22 min");  // 21 min 57 s
  EXPECT_EQ(RunStatusBar::formatEstimate(89 * 60.0), "89 min");
  EXPECT_EQ(RunStatusBar::formatEstimate(9000.0), "2.5 h");
  EXPECT_EQ(RunStatusBar::formatEstimate(360000.0), "4.2 days");
}

// Before Start the panel says the walks (the budget) and, once a walk's cost is known, about how
// long: walks × cost per simulated second × walk time ÷ the workers the cores can run.
TEST(EvolutionEstimateTest, ThePanelSaysTheWalksAndAboutHowLong) {
  EvolutionPanel panel;
  panel.findChild<QSpinBox*>("ga.population")->setValue(20);
  panel.findChild<QSpinBox*>("ga.generations")->setValue(5);
  panel.findChild<QDoubleSpinBox*>("walk.time")->setValue(2.0);
  panel.setWorkers(1);
  EXPECT_THAT(panel.status().toStdString(), HasSubstr("Ready: at most 120 walks. Press Start"));
  panel.setWalkCost(0.5);  // 1 s of CPU per 2 s walk
  EXPECT_THAT(panel.status().toStdString(),
              HasSubstr("at most 120 walks, " + aboutOn(120.0, 1).toStdString()));
  panel.setWorkers(2);
  EXPECT_THAT(panel.status().toStdString(), HasSubstr(aboutOn(120.0, 2).toStdString()));
  panel.findChild<QDoubleSpinBox*>("walk.time")->setValue(4.0);  // twice as long a walk
  EXPECT_THAT(panel.status().toStdString(), HasSubstr(aboutOn(240.0, 2).toStdString()));
  panel.findChild<QDoubleSpinBox*>("physics.time_step")->setValue(0.003);  // a problem comes first
  EXPECT_THAT(panel.status().toStdString(), ::testing::Not(HasSubstr("Ready")));
}

// The probe measures a walk of the setup it is given (a positive cost), says −1 when nothing can
// start, and walks nothing while a run is going (the run's own walks share ODE's random seed).
TEST(EvolutionEstimateTest, TheProbeMeasuresOnlyWhatCanStartAndOnlyWhenIdle) {
  WalkSetup setup;
  setup.robot = robotPreset("TetraL2J");
  setup.robotSource = "robots/tetra_l2j.json";
  setup.params = defaultParams();
  std::optional<WalkSetup> given = setup;
  bool idle = false;
  WalkCostProbe probe([&] { return given; }, [&] { return idle; });
  QSignalSpy measured(&probe, &WalkCostProbe::measured);
  probe.request(true);
  EXPECT_EQ(measured.count(), 0);  // busy: nothing walked, nothing said
  idle = true;
  probe.request(true);
  ASSERT_EQ(measured.count(), 1);
  const double cost = measured.at(0).at(0).toDouble();
  EXPECT_GT(cost, 0.0);
  idle = false;
  probe.request(true);  // known already: said again without walking
  ASSERT_EQ(measured.count(), 2);
  EXPECT_EQ(measured.at(1).at(0).toDouble(), cost);
  given.reset();
  probe.request(true);
  ASSERT_EQ(measured.count(), 3);
  EXPECT_EQ(measured.at(2).at(0).toDouble(), -1.0);
}

// Parameters saved to a file are the panel's (the same text as the engine writes), a file loaded
// replaces them, and a bad file changes nothing and says where it is wrong.
TEST(ParameterFilesTest, SaveAndLoadAParameterFile) {
  QTemporaryDir tmp;
  EvolutionPanel panel;
  panel.findChild<QSpinBox*>("ga.population")->setValue(33);
  QString error;
  const QString path = tmp.filePath("mine.json");
  ASSERT_TRUE(panel.saveParameters(path, &error)) << error.toStdString();
  EXPECT_EQ(testing::readFile(path.toStdString()), paramsToJsonText(panel.params()));
  EXPECT_EQ(loadParams(path.toStdString()).optimizer.ga.population, 33);

  EvolutionPanel other;
  ASSERT_TRUE(other.loadParameters(path, &error)) << error.toStdString();
  EXPECT_EQ(paramsToJsonText(other.params()), paramsToJsonText(panel.params()));
  EXPECT_EQ(other.findChild<QSpinBox*>("ga.population")->value(), 33);

  const QString bad = tmp.filePath("bad.json");
  std::ofstream(bad.toStdString()) << R"({"schema": "leggen.params/2", "ga": {"population": "many"}})";
  EXPECT_FALSE(other.loadParameters(bad, &error));
  EXPECT_THAT(error.toStdString(), HasSubstr("bad.json"));
  EXPECT_EQ(paramsToJsonText(other.params()), paramsToJsonText(panel.params()));
  EXPECT_FALSE(panel.saveParameters(tmp.filePath("no/such/folder/p.json"), &error));
  EXPECT_FALSE(error.isEmpty());
}

// Every evolution setting comes back in the next session; an entry that no longer reads keeps the
// defaults and says why.
TEST(EvolutionSettingsTest, TheSettingsComeBackInTheNextSession) {
  QTemporaryDir tmp;
  QSettings settings(tmp.filePath("s.ini"), QSettings::IniFormat);
  EvolutionPanel panel;
  Params params = defaultParams();
  params.optimizer.ga.population = 17;
  params.walk.time = 12.5;
  params.optimizer.kind = OptimizerKind::CmaEs;
  panel.setSettings(params, GaitMethod::Ellipse, GaitPattern::Walk, 42);
  panel.setWorkers(3);
  panel.saveSettings(settings);

  EvolutionPanel next;
  EXPECT_EQ(next.restoreSettings(settings), QString());
  EXPECT_EQ(paramsToJsonText(next.params()), paramsToJsonText(params));
  EXPECT_EQ(next.method(), GaitMethod::Ellipse);
  EXPECT_EQ(next.pattern(), GaitPattern::Walk);
  EXPECT_EQ(next.seed(), 42u);
  EXPECT_EQ(next.workers(), 3);

  settings.setValue("evolution/params", "{not json");
  EvolutionPanel damaged;
  EXPECT_THAT(damaged.restoreSettings(settings).toStdString(), HasSubstr("the last session's parameters"));
  EXPECT_EQ(paramsToJsonText(damaged.params()), paramsToJsonText(defaultParams()));
  EXPECT_EQ(damaged.seed(), 1u);
}

// The window keeps them: closed with changed settings, the next window opens with them and says so.
TEST(EvolutionSettingsTest, TheWindowRestoresTheLastSessionsSettings) {
  QSettings().clear();
  {
    MainWindow window;
    window.setAskOnClose(false);
    window.evolutionPanel()->findChild<QSpinBox*>("ga.population")->setValue(24);
    window.evolutionPanel()->findChild<QSpinBox*>("seed")->setValue(9);
    window.show();
    window.close();
  }
  MainWindow next;
  EXPECT_EQ(next.evolutionPanel()->params().optimizer.ga.population, 24);
  EXPECT_EQ(next.evolutionPanel()->seed(), 9u);
  EXPECT_THAT(next.statusBar()->currentMessage().toStdString(),
              HasSubstr("the last session's evolution settings"));
  QSettings().clear();
}

// The video dialog names the walk, takes a part of it, and says how many frames that is:
// floor((end − start) × fps) + 1.
TEST(VideoRangeTest, TheDialogTakesAPartOfTheWalkAndCountsItsFrames) {
  VideoDialog dialog(true, "champion of generation 12", 10.0);
  EXPECT_THAT(dialog.findChild<QLabel*>("videoWalk")->text().toStdString(),
              HasSubstr("Renders: champion of generation 12"));
  EXPECT_EQ(dialog.start(), 0.0);
  EXPECT_EQ(dialog.end(), 10.0);
  EXPECT_EQ(dialog.summary(), "301 frames: 0.00 s to 10.00 s of the walk");
  dialog.startBox()->setValue(2.0);
  dialog.endBox()->setValue(5.0);
  EXPECT_EQ(dialog.summary(), "91 frames: 2.00 s to 5.00 s of the walk");
  dialog.findChild<QSpinBox*>("videoFps")->setValue(10);
  EXPECT_EQ(dialog.summary(), "31 frames: 2.00 s to 5.00 s of the walk");
  dialog.endBox()->setValue(1.0);
  EXPECT_EQ(dialog.summary(), "The end must come after the start.");
  EXPECT_FALSE(dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled());
  dialog.endBox()->setValue(20.0);  // beyond the walk: held at its end
  EXPECT_EQ(dialog.end(), 10.0);
}

}  // namespace
}  // namespace leggen::ui

// The Runs panel's entries as things to act on (ui/workbench/runs_panel.*), on real run and batch
// folders under the offscreen platform: a folder moved to the trash after asking (refused for the
// run in progress, left in place when not confirmed), an entry taken off the list, a folder shown
// in the file manager, two runs compared in the charts (ui/workbench/charts_panel.*), entries
// that say what matters first; and the charts' legends: none while empty, short in the scatter.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QTreeWidget>
#include <QUrl>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QXYSeries>

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "leggen/run/evolution_run.h"
#include "shell_run.h"
#include "test_support.h"
#include "tiny_run.h"
#include "workbench/charts_panel.h"
#include "workbench/legend_strip.h"
#include "workbench/main_window.h"
#include "workbench/runs_panel.h"
#include "workbench/shortcuts_dialog.h"

namespace leggen::ui {
namespace {

// The trash in a scratch folder: QFile::moveToTrash writes to $XDG_DATA_HOME/Trash, which the
// test mode of QStandardPaths would replace by ~/.qttest/share (the user's home).
class ScratchTrash {
 public:
  explicit ScratchTrash(const std::string& name)
      : m_data(QString::fromStdString(testing::freshDir(name, testing::FreshDir::Empty))),
        m_had(qEnvironmentVariableIsSet("XDG_DATA_HOME")),
        m_old(qgetenv("XDG_DATA_HOME")) {
    qputenv("XDG_DATA_HOME", m_data.toUtf8());
    QStandardPaths::setTestModeEnabled(false);
  }
  ~ScratchTrash() {
    QStandardPaths::setTestModeEnabled(true);
    if (m_had)
      qputenv("XDG_DATA_HOME", m_old);
    else
      qunsetenv("XDG_DATA_HOME");
  }
  /// Where a trashed folder named `name` lands.
  QString trashed(const QString& name) const { return m_data + "/Trash/files/" + name; }

 private:
  QString m_data;
  bool m_had;
  QByteArray m_old;
};

// A tiny TetraL3J run with generations 0 and 1 (two rows in generations.csv), in `name`.
QString twoGenerationRun(const std::string& name, std::uint64_t seed) {
  const std::string dir = testing::freshDir(name, testing::FreshDir::Absent);
  const RunConfig c = testing::tinyRunConfig("robots/tetra_l3j.json", 4, 1, seed);
  auto run = EvolutionRun::create(dir, c);
  SerialEvaluator evaluator(c.setup);
  run->step(evaluator);
  run->step(evaluator);
  return QDir(QString::fromStdString(dir)).absolutePath();
}

// A batch of one experiment × 2 seeds, made by leggen-cli batch, in `name`.
QString tinyBatch(const std::string& name) {
  const std::string dir = testing::freshDir(name, testing::FreshDir::Empty);
  const std::string set = dir + "/set.json";
  std::ofstream(set) << R"({"schema": "leggen.experiments/1", "name": "tiny", "seeds": 2,
    "set": {"ga.population": 4, "ga.generations": 1, "walk.time": 1},
    "experiments": [{"label": "A", "robot": ")"
                     << testing::repoPath("robots/tetra_l2j.json") << R"(", "method": "angles"}]})";
  const testing::ShellRun batch = testing::runInShell(std::string(LEG_CLI_PATH) + " batch " + set +
                                                      " --out " + dir + "/batch --workers 2 --no-report");
  EXPECT_EQ(batch.status, 0) << batch.output;
  return QDir(QString::fromStdString(dir + "/batch")).absolutePath();
}

QTreeWidgetItem* entryOf(RunsPanel& panel, const QString& dir) {
  auto* tree = panel.findChild<QTreeWidget*>("runList");
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    if ((*it)->toolTip(0) == dir) return *it;
  return nullptr;
}

// The panel's questions and messages, recorded; each question answered with `yes`.
struct Answers {
  bool yes = false;
  QStringList questions, told;
  void attach(RunsPanel& panel) {
    panel.setAsker([this](const QString&, const QString& q) {
      questions << q;
      return yes;
    });
    panel.setTeller([this](const QString&, const QString& m) { told << m; });
  }
};

QStringList visibleLegend(QChart* chart) {
  QApplication::processEvents();  // (the legend lays its markers out when the event loop turns)
  QStringList out;
  for (QLegendMarker* m : chart->legend()->markers())
    if (m->isVisible()) out << m->label();
  return out;
}

QChart* chartTitled(ChartsPanel& panel, const QString& title) {
  for (QChartView* view : panel.findChildren<QChartView*>())
    if (view->chart()->title().startsWith(title)) return view->chart();
  return nullptr;
}

// Column `name` of a run's generations.csv, one value per generation, read as text.
std::vector<double> generationColumn(const QString& dir, const std::string& name) {
  const auto rows = testing::readCsvCells((dir + "/generations.csv").toStdString());
  std::vector<double> out;
  if (rows.empty()) return out;
  const auto column = std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin();
  for (std::size_t r = 1; r < rows.size(); ++r) out.push_back(std::stod(rows[r].at(column)));
  return out;
}

std::vector<double> seriesValues(QChart* chart, const QString& name) {
  std::vector<double> out;
  for (QAbstractSeries* s : chart->series())
    if (s->name() == name)
      for (const QPointF& p : qobject_cast<QLineSeries*>(s)->points()) out.push_back(p.y());
  return out;
}

QLineSeries* lineNamed(QChart* chart, const QString& name) {
  for (QAbstractSeries* s : chart->series())
    if (s->name() == name) return qobject_cast<QLineSeries*>(s);
  return nullptr;
}

TEST(RunsPanelTest, ARunMovedToTheTrashIsAskedForAndLeavesTheList) {
  const ScratchTrash trash("runs_trash_data");
  const QString a = twoGenerationRun("runs_trash_a", 1), b = twoGenerationRun("runs_trash_b", 2);
  RunsPanel panel;
  Answers answers;
  answers.attach(panel);
  QSignalSpy removed(&panel, &RunsPanel::removed);
  ASSERT_TRUE(panel.addRun(a));
  ASSERT_TRUE(panel.addRun(b));
  ASSERT_EQ(panel.runs(), (QStringList{b, a}));

  // Not confirmed: the folder and its entry stay. The question names the folder and its files.
  EXPECT_FALSE(panel.moveToTrash(a));
  ASSERT_EQ(answers.questions.size(), 1);
  EXPECT_THAT(answers.questions[0].toStdString(), ::testing::HasSubstr(a.toStdString()));
  for (const char* file : {"config.json", "generations.csv", "individuals.csv"})
    EXPECT_THAT(answers.questions[0].toStdString(), ::testing::HasSubstr(file));
  EXPECT_TRUE(QFileInfo(a).isDir());
  EXPECT_EQ(panel.runs(), (QStringList{b, a}));
  EXPECT_EQ(removed.count(), 0);

  // Confirmed: in the trash, off the list.
  answers.yes = true;
  EXPECT_TRUE(panel.moveToTrash(a)) << panel.lastMessage().toStdString();
  EXPECT_FALSE(QFileInfo::exists(a));
  EXPECT_TRUE(QFileInfo(trash.trashed(QFileInfo(a).fileName()) + "/generations.csv").isFile());
  EXPECT_EQ(panel.runs(), QStringList{b});
  ASSERT_EQ(removed.count(), 1);
  EXPECT_EQ(removed.at(0).at(0).toString(), a);
  EXPECT_TRUE(answers.told.isEmpty());
}

// The run being walked is never trashed (nor a folder holding it), and the window's guard (the
// batch going) is asked: refused with the reason, the folder left, nothing asked.
TEST(RunsPanelTest, TheRunInProgressAndWhatTheGuardRefusesStay) {
  const ScratchTrash trash("runs_refuse_data");
  const QString a = twoGenerationRun("runs_refuse_a", 1), b = twoGenerationRun("runs_refuse_b", 2);
  RunsPanel panel;
  Answers answers;
  answers.yes = true;
  answers.attach(panel);
  ASSERT_TRUE(panel.addRun(a));
  ASSERT_TRUE(panel.addRun(b));
  panel.setRunInProgress(a);
  EXPECT_FALSE(panel.moveToTrash(a));
  EXPECT_TRUE(QFileInfo(a + "/config.json").isFile());
  EXPECT_TRUE(answers.questions.isEmpty());
  ASSERT_EQ(answers.told.size(), 1);
  EXPECT_THAT(answers.told[0].toStdString(), ::testing::HasSubstr("the run in progress"));
  EXPECT_EQ(panel.runs(), (QStringList{b, a}));

  panel.setRemovalGuard(
      [&](const QString& dir) { return dir == b ? QString("b is in the batch being run") : QString(); });
  EXPECT_FALSE(panel.moveToTrash(b));
  EXPECT_TRUE(QFileInfo(b).isDir());
  EXPECT_THAT(panel.lastMessage().toStdString(), ::testing::HasSubstr("b is in the batch being run"));
  // The menu says so too: its trash entry is greyed out with the reason.
  std::unique_ptr<QMenu> menu(panel.createContextMenu(b));
  auto* trashAction = menu->findChild<QAction*>("trashRunMenuAction");
  ASSERT_NE(trashAction, nullptr);
  EXPECT_FALSE(trashAction->isEnabled());
  EXPECT_THAT(trashAction->toolTip().toStdString(), ::testing::HasSubstr("batch being run"));
  EXPECT_TRUE(answers.questions.isEmpty());
}

// A batch's run goes from under its batch (the batch folder stays); the whole batch goes at once.
TEST(RunsPanelTest, ABatchsRunOrAWholeBatchGoesToTheTrash) {
  const ScratchTrash trash("runs_batch_data");
  const QString batch = tinyBatch("runs_batch");
  RunsPanel panel;
  Answers answers;
  answers.yes = true;
  answers.attach(panel);
  ASSERT_TRUE(panel.addRun(batch));
  ASSERT_EQ(panel.batchRuns(batch), (QStringList{batch + "/A/seed-1", batch + "/A/seed-2"}));
  // A batch's run takes one line (more of them fit the panel), its label, seed and state first.
  EXPECT_THAT(entryOf(panel, batch + "/A/seed-2")->text(0).toStdString(),
              ::testing::StartsWith("A seed 2 · finished · TetraL2J · angles trot"));
  EXPECT_FALSE(entryOf(panel, batch + "/A/seed-2")->text(0).contains('\n'));
  EXPECT_TRUE(panel.moveToTrash(batch + "/A/seed-1")) << panel.lastMessage().toStdString();
  EXPECT_FALSE(QFileInfo::exists(batch + "/A/seed-1"));
  EXPECT_TRUE(QFileInfo(batch + "/batch.json").isFile());
  EXPECT_EQ(panel.batchRuns(batch), QStringList{batch + "/A/seed-2"});
  EXPECT_EQ(panel.selectedRun(), batch);  // (the batch's entry, brought up to date)

  EXPECT_TRUE(panel.moveToTrash(batch));
  ASSERT_EQ(answers.questions.size(), 2);
  EXPECT_THAT(answers.questions[1].toStdString(), ::testing::HasSubstr("the batch batch with all its runs"));
  EXPECT_THAT(answers.questions[1].toStdString(), ::testing::HasSubstr("batch.json"));
  EXPECT_FALSE(QFileInfo::exists(batch));
  EXPECT_TRUE(panel.runs().isEmpty());
}

// Remove from list forgets the entry; its folder stays.
TEST(RunsPanelTest, RemoveFromListLeavesTheFolder) {
  const QString a = twoGenerationRun("runs_forget_a", 1), b = twoGenerationRun("runs_forget_b", 2);
  RunsPanel panel;
  QSignalSpy removed(&panel, &RunsPanel::removed);
  QSignalSpy selected(&panel, &RunsPanel::runSelected);
  ASSERT_TRUE(panel.addRun(a));
  ASSERT_TRUE(panel.addRun(b));
  std::unique_ptr<QMenu> menu(panel.createContextMenu(b));
  auto* forget = menu->findChild<QAction*>("forgetRunAction");
  ASSERT_NE(forget, nullptr);
  forget->trigger();
  EXPECT_EQ(panel.runs(), QStringList{a});
  EXPECT_TRUE(QFileInfo(b + "/config.json").isFile());
  ASSERT_EQ(removed.count(), 1);
  EXPECT_EQ(removed.at(0).at(0).toString(), b);
  // The entry left selected is announced (the charts follow it).
  ASSERT_GE(selected.count(), 3);
  EXPECT_EQ(selected.last().at(0).toString(), a);
  EXPECT_EQ(panel.selectedRun(), a);
}

// Show in file manager opens the folder's URL with the panel's opener (tests open nothing); when
// the opener fails, the panel says so with the folder.
TEST(RunsPanelTest, ShowInFileManagerOpensTheFolder) {
  const QString a = twoGenerationRun("runs_reveal_a", 1);
  RunsPanel panel;
  Answers answers;
  answers.attach(panel);
  QList<QUrl> opened;
  bool works = true;
  panel.setUrlOpener([&](const QUrl& url) {
    opened << url;
    return works;
  });
  ASSERT_TRUE(panel.addRun(a));
  std::unique_ptr<QMenu> menu(panel.createContextMenu(a));
  auto* reveal = menu->findChild<QAction*>("revealRunAction");
  ASSERT_NE(reveal, nullptr);
  reveal->trigger();
  ASSERT_EQ(opened.size(), 1);
  EXPECT_EQ(opened[0], QUrl::fromLocalFile(a));
  EXPECT_EQ(opened[0].toLocalFile(), a);
  works = false;
  EXPECT_FALSE(panel.reveal(a));
  ASSERT_EQ(answers.told.size(), 1);
  EXPECT_THAT(answers.told[0].toStdString(), ::testing::HasSubstr(a.toStdString()));
}

// The Delete key, with the list focused, asks to trash the selected run.
TEST(RunsPanelTest, TheDeleteKeyAsksToTrashTheSelectedRun) {
  const ScratchTrash trash("runs_key_data");
  const QString a = twoGenerationRun("runs_key_a", 1);
  RunsPanel panel;
  Answers answers;
  answers.attach(panel);
  ASSERT_TRUE(panel.addRun(a));
  panel.show();
  panel.activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(&panel));
  auto* tree = panel.findChild<QTreeWidget*>("runList");
  tree->setFocus();
  QTest::keyClick(tree, Qt::Key_Delete);
  ASSERT_EQ(answers.questions.size(), 1);
  EXPECT_THAT(answers.questions[0].toStdString(), ::testing::HasSubstr(a.toStdString()));
  EXPECT_TRUE(QFileInfo(a).isDir());  // (answered No)
}

// An entry says what matters first (name; seed; state), so that one cut at the panel's edge
// still says it; the path is its tooltip and, with the whole description, the details' text.
TEST(RunsPanelTest, EntriesSayNameSeedAndStateFirst) {
  const QString a = twoGenerationRun("runs_entry_a", 5);
  RunsPanel panel;
  ASSERT_TRUE(panel.addRun(a));
  QTreeWidgetItem* item = entryOf(panel, a);
  ASSERT_NE(item, nullptr);
  const QStringList lines = item->text(0).split('\n');
  ASSERT_EQ(lines.size(), 2);
  EXPECT_EQ(lines[0], "leggen_runs_entry_a");
  // Bred 1 generation after the first: finished.
  EXPECT_EQ(lines[1], "  seed 5 · finished · TetraL3J · angles trot · ga");
  EXPECT_THAT(panel.details().toStdString(), ::testing::HasSubstr(a.toStdString()));
  EXPECT_THAT(panel.details().toStdString(),
              ::testing::HasSubstr("seed 5 · finished · TetraL3J · angles trot"));
}

// Two runs selected together (Compare with…, or Ctrl+click) are compared: per run its best so far
// and its mean F per generation, with the values of its generations.csv, a colour per run, the
// means dashed, one legend entry per run named by it. One run selected again: the run's charts.
TEST(RunsPanelTest, TwoRunsSelectedAreComparedInTheCharts) {
  const QString a = twoGenerationRun("runs_compare_a", 1), b = twoGenerationRun("runs_compare_b", 2);
  RunsPanel runs;
  ChartsPanel charts;
  charts.resize(500, 800);
  charts.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&charts));
  QSignalSpy compare(&runs, &RunsPanel::compareRequested);
  ASSERT_TRUE(runs.addRun(a));
  ASSERT_TRUE(runs.addRun(b));
  QObject::connect(&runs, &RunsPanel::compareRequested, &charts,
                   [&](const QStringList& dirs, const QStringList& names) {
                     QString error;
                     EXPECT_TRUE(charts.showComparison(dirs, names, &error)) << error.toStdString();
                   });
  QObject::connect(&runs, &RunsPanel::runSelected, &charts, [&](const QString& dir) {
    QString error;
    EXPECT_TRUE(charts.showRunFolder(dir, &error)) << error.toStdString();
  });
  // From b's menu: Compare with › a.
  std::unique_ptr<QMenu> menu(runs.createContextMenu(b));
  QAction* with = nullptr;
  for (QAction* x : menu->findChildren<QAction*>())
    if (x->data().toString() == a) with = x;
  ASSERT_NE(with, nullptr);
  EXPECT_EQ(with->text(), "leggen_runs_compare_a");
  with->trigger();
  ASSERT_EQ(compare.count(), 1);
  EXPECT_EQ(compare.at(0).at(0).toStringList(), (QStringList{b, a}));  // (list order: b is on top)
  const QString nameA = "leggen_runs_compare_a", nameB = "leggen_runs_compare_b";
  EXPECT_EQ(compare.at(0).at(1).toStringList(), (QStringList{nameB, nameA}));
  EXPECT_EQ(runs.selectedRuns(), (QStringList{b, a}));
  ASSERT_TRUE(charts.comparing());

  QChart* fitness = chartTitled(charts, "Fitness: best (solid), mean (dashed)");
  ASSERT_NE(fitness, nullptr);
  QStringList names;
  for (QAbstractSeries* s : fitness->series()) names << s->name();
  EXPECT_EQ(names, (QStringList{nameB, nameB + " mean", nameA, nameA + " mean"}));
  for (const QString& dir : {a, b}) {
    const QString name = QFileInfo(dir).fileName();
    const std::vector<double> best = generationColumn(dir, "best_fitness");
    ASSERT_EQ(best.size(), 2u);
    for (std::size_t g = 0; g < best.size(); ++g) {
      EXPECT_DOUBLE_EQ(seriesValues(fitness, name)[g], best[g]) << name.toStdString() << " " << g;
      EXPECT_DOUBLE_EQ(seriesValues(fitness, name + " mean")[g], generationColumn(dir, "mean_fitness")[g]);
    }
  }
  EXPECT_NE(lineNamed(fitness, nameA)->pen().color(), lineNamed(fitness, nameB)->pen().color());
  EXPECT_EQ(lineNamed(fitness, nameA + " mean")->pen().color(), lineNamed(fitness, nameA)->pen().color());
  EXPECT_EQ(lineNamed(fitness, nameA + " mean")->pen().style(), Qt::DashLine);
  EXPECT_EQ(lineNamed(fitness, nameA)->pen().style(), Qt::SolidLine);
  // The legend: an entry per run, labelled by what tells the names apart (their common
  // beginning "leggen_runs_compare_" cut, so that both fit side by side).
  EXPECT_EQ(visibleLegend(fitness), (QStringList{"…b", "…a"}));
  // The scatter: both runs' walks, as many as their individuals.csv has rows, a series per run.
  const auto rows = [](const QString& dir) {
    return static_cast<int>(testing::readCsvCells((dir + "/individuals.csv").toStdString()).size()) - 1;
  };
  ASSERT_GE(rows(a), 4);
  QChart* scatter = chartTitled(charts, "Instability against distance: 2 runs");
  ASSERT_NE(scatter, nullptr);
  EXPECT_EQ(visibleLegend(scatter), (QStringList{"…b", "…a"}));
  std::map<QString, int> walks;
  for (QAbstractSeries* s : scatter->series()) walks[s->name()] = qobject_cast<QXYSeries*>(s)->count();
  EXPECT_EQ(walks, (std::map<QString, int>{{nameA, rows(a)}, {nameB, rows(b)}}));

  // Leaving: one run clicked alone.
  auto* tree = runs.findChild<QTreeWidget*>("runList");
  tree->setCurrentItem(entryOf(runs, a));
  EXPECT_EQ(runs.selectedRuns(), QStringList{a});
  EXPECT_FALSE(charts.comparing());
  ASSERT_NE(chartTitled(charts, "Fitness per generation"), nullptr);
  EXPECT_EQ(charts.fitnessPointCount(), 2);

  // A folder without a generation log cannot be compared: said, and the charts stay.
  QString error;
  EXPECT_FALSE(charts.showComparison({a, QDir(a).filePath("..")}, {"a", "parent"}, &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_FALSE(charts.comparing());
}

// In the window: two runs compared; one of them trashed, the charts show the other (comparing
// no more) and the next session will not list it; the last taken off the list, the charts empty.
TEST(RunsPanelTest, TheWindowComparesRunsAndForgetsRemovedOnes) {
  QSettings().clear();
  const ScratchTrash trash("runs_window_data");
  const QString a = twoGenerationRun("runs_window_a", 1), b = twoGenerationRun("runs_window_b", 2);
  MainWindow window;
  window.setAskOnClose(false);
  window.setRunsDirectory(
      QString::fromStdString(testing::freshDir("runs_window_runs", testing::FreshDir::Empty)));
  ASSERT_TRUE(window.openRunFolder(a));
  ASSERT_TRUE(window.openRunFolder(b));
  const auto recent = [] { return QSettings().value("recent/runs").toStringList(); };
  ASSERT_EQ(recent(), (QStringList{b, a}));
  ASSERT_TRUE(window.runsPanel()->compare(a, b));
  EXPECT_TRUE(window.chartsPanel()->comparing());
  // Help → Keyboard shortcuts lists the Runs panel's Delete, saying where it works.
  ShortcutsDialog shortcuts(&window);
  QStringList rows;
  for (int i = 0; i < shortcuts.list()->topLevelItemCount(); ++i)
    if (const QTreeWidgetItem* item = shortcuts.list()->topLevelItem(i); item->text(0).contains("trash"))
      rows << item->text(0) + " | " + item->text(1) + " | " + item->text(2);
  EXPECT_EQ(rows, QStringList{"Move run folder to trash… | " +
                              QKeySequence(QKeySequence::Delete).toString(QKeySequence::NativeText) +
                              " | Runs panel (its list focused)"});

  window.runsPanel()->setAsker([](const QString&, const QString&) { return true; });
  ASSERT_TRUE(window.runsPanel()->moveToTrash(b)) << window.runsPanel()->lastMessage().toStdString();
  EXPECT_FALSE(QFileInfo::exists(b));
  EXPECT_FALSE(window.chartsPanel()->comparing());
  EXPECT_EQ(window.chartsRunDir(), a);
  EXPECT_EQ(window.chartsPanel()->fitnessPointCount(), 2);
  EXPECT_EQ(recent(), QStringList{a});

  ASSERT_TRUE(window.runsPanel()->removeFromList(a));
  EXPECT_TRUE(QFileInfo(a + "/generations.csv").isFile());
  EXPECT_TRUE(window.runsPanel()->runs().isEmpty());
  EXPECT_EQ(window.chartsRunDir(), QString());
  EXPECT_EQ(window.chartsPanel()->fitnessPointCount(), 0);
  EXPECT_EQ(recent(), QStringList{});
}

// Published runs (config, champion and generation log, as in docs/results/) compare by their
// fitness; without walk logs their scatter draws nothing and lists nothing.
TEST(ChartsPanelTest, PublishedRunsCompareByTheirFitnessOnly) {
  const QString dir = QString::fromStdString(testing::repoPath("docs/results/tetra_l3j_angles_seed1"));
  ChartsPanel charts;
  charts.resize(700, 800);
  charts.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&charts));
  QString error;
  ASSERT_TRUE(charts.showComparison({dir + "/ga", dir + "/cmaes"}, {"ga", "cmaes"}, &error))
      << error.toStdString();
  QChart* fitness = chartTitled(charts, "Fitness: best (solid), mean (dashed)");
  QChart* scatter = chartTitled(charts, "Instability against distance: 2 runs");
  ASSERT_TRUE(fitness && scatter);
  EXPECT_EQ(visibleLegend(fitness), (QStringList{"ga", "cmaes"}));
  EXPECT_EQ(seriesValues(fitness, "cmaes").size(), generationColumn(dir + "/cmaes", "best_fitness").size());
  EXPECT_DOUBLE_EQ(seriesValues(fitness, "cmaes").back(),
                   generationColumn(dir + "/cmaes", "best_fitness").back());
  EXPECT_EQ(visibleLegend(scatter), QStringList{});
}

// Empty charts (no run yet) list nothing in their legends; the entries come with the data, and
// the scatter's are short (the plot keeps its width in the 1280-px window's narrow panel).
QStringList stripLabels(const ChartsPanel& panel) {
  QStringList out;
  for (const LegendStrip::Entry& e : panel.legendStrip()->entries()) out << e.label;
  return out;
}

TEST(ChartsPanelTest, EmptyChartsHaveNoLegendEntries) {
  ChartsPanel panel;
  panel.resize(700, 800);  // (the scatter's legend at its side)
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  QChart* fitness = chartTitled(panel, "Fitness per generation");
  QChart* scatter = chartTitled(panel, "Instability against distance");
  ASSERT_TRUE(fitness && scatter);
  EXPECT_EQ(visibleLegend(fitness), QStringList{});
  EXPECT_EQ(visibleLegend(scatter), QStringList{});
  EXPECT_FALSE(panel.legendStrip()->isVisible());
  EXPECT_EQ(stripLabels(panel), QStringList{});

  GenerationStats g;
  g.min = -0.1;
  g.mean = 0.1;
  g.max = g.best = 0.3;
  panel.addGeneration(g);
  panel.addWalks({{0, 0, 0.3, 0.5, 0.2, 2.0}, {0, 1, 0.1, 0.2, 0.4, 2.0}});
  panel.setChampion({0, 0, 0.3, 0.5, 0.2, 2.0});
  EXPECT_EQ(visibleLegend(fitness), (QStringList{"min–max", "mean", "best so far"}));
  EXPECT_EQ(visibleLegend(scatter), (QStringList{"gen 0", "champion"}));
  panel.setReferenceCheck(0.002, {-1, -1, 0.29, 0.5, 0.21, 2.0});
  EXPECT_EQ(visibleLegend(scatter), (QStringList{"gen 0", "champion", "reference"}));
  EXPECT_EQ(stripLabels(panel), (QStringList{"gen 0", "champion", "reference"}));
  EXPECT_THAT(panel.referenceName().toStdString(), ::testing::HasSubstr("F 0.290"));  // (in the name)

  panel.clear(1, {});
  EXPECT_EQ(visibleLegend(fitness), QStringList{});
  EXPECT_EQ(visibleLegend(scatter), QStringList{});
  EXPECT_EQ(stripLabels(panel), QStringList{});
}

}  // namespace
}  // namespace leggen::ui

// The main window's runs and batches: starting them, following them live (the controller's
// signals to the panels and the status bar), and showing a run or batch folder in the charts.
#include "workbench/main_window.h"

#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "charts/chart_export.h"
#include "leggen/common/error.h"
#include "leggen/common/version.h"
#include "leggen/replay/gait_export.h"
#include "leggen/replay/replay_source.h"
#include "leggen/run/batch_report.h"
#include "leggen/run/champion_file.h"
#include "viewport/replay_bar.h"
#include "viewport/video_export.h"
#include "viewport/viewport_panel.h"
#include "viewport/viewport_widget.h"
#include "workbench/batch_dialog.h"
#include "workbench/charts_panel.h"
#include "workbench/dock_layout.h"
#include "workbench/documentation.h"
#include "workbench/evolution_panel.h"
#include "workbench/file_kind.h"
#include "workbench/folder_follower.h"
#include "workbench/genome_replay.h"
#include "workbench/published_batch.h"
#include "workbench/recent_files.h"
#include "workbench/robot_panel.h"
#include "workbench/robot_presets.h"
#include "workbench/run_status_bar.h"
#include "workbench/runs_panel.h"
#include "workbench/shortcuts_dialog.h"
#include "workbench/video_dialog.h"
#include "workbench/walk_cost_probe.h"

namespace leggen::ui {

void MainWindow::connectController() {
  // Folders another process writes (a command-line batch, a cluster job) follow on screen as their
  // generations land; the window's own run and batch are followed through the controller instead.
  m_follower = new FolderFollower(this);
  connect(m_follower, &FolderFollower::changed, this, [this](const QString& dir, bool finished) {
    if (m_controller.busy() && (dir == m_batchDir || dir == m_runDir)) return;
    m_runsPanel->refreshEntry(dir);
    if (dir == m_shownBatch)
      showBatch(dir);
    else if (dir == m_chartsDir)
      showRunCharts(dir);
    if (finished) statusBar()->showMessage(tr("%1 has finished.").arg(QDir::toNativeSeparators(dir)), 10000);
  });
  connect(&m_controller, &EvolutionController::stateChanged, this, [this](EvolutionController::State st) {
    m_runStatus->showState(st);
    if (st == EvolutionController::State::Idle) {
      const QSignalBlocker block(m_pause);
      m_pause->setChecked(false);
      showPauseAs(false);
    }
    m_viewportPanel->setWalksRunning(st != EvolutionController::State::Idle);
    updateActions();
  });
  connect(&m_controller, &EvolutionController::started, this, [this](const RunStatus& s) {
    m_runDir = s.dir;
    m_runGenerationSize = s.generationSize;
    m_referenceNote.clear();
    m_runStatus->runStarted(s);
    // The run in progress is listed from its start (a batch's, under its batch).
    if (m_batchDir.isEmpty()) m_runsPanel->addRun(s.dir);
    m_runsPanel->setRunInProgress(s.dir);
    statusBar()->showMessage(tr("Evolving in %1").arg(s.dir));
  });
  connect(&m_controller, &EvolutionController::walkDone, this,
          [this](int generation, int done, int total, qint64 used, const WalkRecord& walk) {
            m_runStatus->walkDone(used, generation, done, total);
            m_chartsPanel->addWalk(walk);  // provisional until the generation's rows arrive
          });
  connect(&m_controller, &EvolutionController::walksRecorded, m_chartsPanel, &ChartsPanel::addWalks);
  connect(&m_controller, &EvolutionController::referenceCheckStarted, this, [this] {
    statusBar()->showMessage(tr("Walking the champion again at the reference time steps…"));
  });
  connect(&m_controller, &EvolutionController::championChecked, this,
          [this](double timeStep, const WalkRecord& reference) { showReferenceCheck(timeStep, reference); });
  connect(&m_controller, &EvolutionController::generationFinished, this,
          [this](const GenerationStats& stats, const WalkRecord& champion) {
            m_runStatus->generationDone(static_cast<qint64>(stats.evaluations), stats.generation);
            m_chartsPanel->addGeneration(stats);
            if (m_batchDir.isEmpty())
              m_runsPanel->refreshEntry(m_runDir);
            else
              listBatchInRuns();  // (its run's folder may have been made after the run started)
            m_chartsPanel->setChampion(champion);
            m_viewportPanel->bar()->setGenerations(stats.generation, m_runGenerationSize);
            // Follow the champion: each new best replaces the replay.
            if (m_viewportPanel->followChampion() &&
                (champion.generation != m_followedGeneration || champion.index != m_followedIndex))
              replayChampion();
            // A walk clicked while its generation was walked: now it can replay (after the
            // champion's, so the choice made by hand is the one shown).
            if (m_pendingReplay && m_pendingReplay->first <= stats.generation) {
              const auto [generation, index] = *m_pendingReplay;
              m_pendingReplay.reset();
              replayIndividual(generation, index);
            }
            statusBar()->showMessage(tr("Generation %1: best F %2, mean F %3")
                                         .arg(stats.generation)
                                         .arg(stats.best, 0, 'f', 4)
                                         .arg(stats.mean, 0, 'f', 4));
          });
  connect(&m_controller, &EvolutionController::ended, this, [this](const RunStatus& s) {
    m_chartsPanel->discardProvisionalWalks();  // a stopped generation was not recorded
    m_pendingReplay.reset();
    m_runsPanel->setRunInProgress({});
    m_runsPanel->addRun(s.dir);
    m_runStatus->runEnded(s);  // the walks the folder holds
    const QString walked = m_runStatus->summary();
    m_lastMessage = s.finished
                        ? (m_referenceNote.isEmpty()
                               ? tr("Run finished (%1): %2").arg(walked, s.dir)
                               : tr("Run finished (%1): %2; %3").arg(walked, s.dir, m_referenceNote))
                        : tr("Run stopped before generation %1 (%2); resume it from the Runs panel: %3")
                              .arg(s.nextGeneration)
                              .arg(walked, s.dir);
    statusBar()->showMessage(m_lastMessage);
    m_recent->addRun(s.dir);
  });
  // Batches: each run gets fresh charts; at the end the batch's figures and its entry in Runs.
  connect(&m_controller, &EvolutionController::batchRunStarted, this,
          [this](int index, int runs, const QString& label, qint64 seed, const QString& dir, bool finished) {
            const QString what =
                tr("Batch run %1 of %2: %3 seed %4").arg(index + 1).arg(runs).arg(label).arg(seed);
            statusBar()->showMessage(finished ? what + tr(" (finished before, skipped)") : what);
            if (finished) return;
            listBatchInRuns();
            m_runDir = m_chartsDir = dir;
            m_shownBatch.clear();
            m_batchChampionDir.clear();
            m_robustnessPick.reset();  // Robustness… measures the charts' champion again
            m_followedGeneration = m_followedIndex = -1;
            m_pendingReplay.reset();
            m_chartsPanel->clear(1, QStringLiteral("%1 seed %2").arg(label).arg(seed));
          });
  // The batch's other runs in flight: their entries follow the generations they record, read
  // again at most once a second (a batch of hundreds of runs records many a second).
  auto* batchRefresh = new QTimer(this);
  batchRefresh->setSingleShot(true);
  batchRefresh->setInterval(1000);
  connect(batchRefresh, &QTimer::timeout, this, &MainWindow::listBatchInRuns);
  connect(&m_controller, &EvolutionController::batchRunProgressed, batchRefresh, [batchRefresh] {
    if (!batchRefresh->isActive()) batchRefresh->start();
  });
  connect(&m_controller, &EvolutionController::batchEnded, this, [this](const BatchStatus& s) {
    m_chartsPanel->discardProvisionalWalks();
    m_runStatus->batchEnded();
    m_batchDir.clear();
    m_runsPanel->setRunInProgress({});
    m_runsPanel->addRun(s.dir);
    showBatch(s.dir);
    m_lastMessage = s.stopped
                        ? tr("Batch stopped; start it again on the same folder to continue: %1").arg(s.dir)
                        : tr("Batch finished: %1 (%2 runs, %3 failed)").arg(s.dir).arg(s.runs).arg(s.failed);
    statusBar()->showMessage(m_lastMessage);
    m_recent->addRun(s.dir);
  });
  connect(&m_controller, &EvolutionController::failed, this, [this](const QString& message) {
    m_batchDir.clear();
    m_runsPanel->setRunInProgress({});
    showError(tr("The run failed"), message);
  });
}

void MainWindow::listBatchInRuns() {
  if (m_runsPanel->runs().contains(m_batchDir))
    m_runsPanel->refreshEntry(m_batchDir);
  else if (RunsPanel::isBatchFolder(m_batchDir))
    m_runsPanel->addRun(m_batchDir);
}

QString MainWindow::robotSource() const {
  if (!m_document.filePath().isEmpty()) return m_document.filePath();
  return "robots/" + robotPresetFile(m_presetName.isEmpty() ? defaultRobotPreset() : m_presetName);
}

QStringList MainWindow::startProblems() const {
  QStringList out;
  if (m_controller.busy()) out << tr("a run is already going");
  for (const SpecProblem& p : m_document.problems())
    out << tr("robot: %1").arg(p.path.isEmpty() ? p.message : p.path + ": " + p.message);
  out << m_evolutionPanel->problems();
  return out;
}

bool MainWindow::startRun() {
  const QStringList problems = startProblems();
  if (!problems.isEmpty()) {
    showError(tr("Cannot start"), tr("The run cannot start:\n• %1").arg(problems.join("\n• ")));
    return false;
  }
  RunConfig config;
  config.setup.robot = m_document.spec();
  config.setup.robotSource = robotSource().toStdString();
  config.setup.params = m_evolutionPanel->params();
  config.setup.method = m_evolutionPanel->method();
  config.setup.pattern = m_evolutionPanel->pattern();
  config.setup.world = m_evolutionPanel->world();
  config.seed = m_evolutionPanel->seed();
  const QString name = QStringLiteral("%1-%2-seed%3")
                           .arg(QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss"),
                                QString::fromStdString(m_document.spec().name))
                           .arg(config.seed);
  QString dir = QDir(m_runsDir).absoluteFilePath(name);
  for (int n = 2; QFileInfo::exists(dir); ++n)
    dir = QDir(m_runsDir).absoluteFilePath(name + "-" + QString::number(n));
  const auto& opt = config.setup.params.optimizer;
  const int population = generationSize(config.setup);
  const int generations = static_cast<int>(std::max<std::int64_t>(1, evaluationBudget(opt) / population));
  m_chartsPanel->clear(opt.kind == OptimizerKind::Ga ? opt.ga.generations + 1 : generations,
                       QString::fromStdString(m_document.spec().name));
  m_runDir = dir;
  m_chartsDir = dir;
  m_shownBatch.clear();
  m_batchChampionDir.clear();
  m_robustnessPick.reset();  // Robustness… measures the charts' champion again
  m_followedGeneration = m_followedIndex = -1;
  m_pendingReplay.reset();
  m_viewportPanel->bar()->setGenerations(-1, 0);
  return m_controller.start(config, dir, m_evolutionPanel->workers());
}

bool MainWindow::openRunFolder(const QString& dir) {
  QString error;
  if (!m_runsPanel->addRun(dir, &error)) {
    showError(tr("Cannot open run folder"), error);
    return false;
  }
  QSettings().setValue("paths/runs", dir);
  // (The Runs panel shares its column with the forms: it comes to the front with what was opened.)
  if (auto* runs = findChild<QDockWidget*>("runsDock")) runs->raise();
  if (RunsPanel::isBatchFolder(dir))
    showBatch(QDir(dir).absolutePath());
  else
    showRunCharts(QDir(dir).absolutePath());
  m_recent->addRun(QDir(dir).absolutePath());
  m_follower->follow(dir);  // (unless it is finished)
  return true;
}

bool MainWindow::showBatch(const QString& dir) {
  try {
    const BatchReport report = readBatchReport(dir.toStdString());
    // No single run: the charts replay nothing; Champion replays the batch's best champion.
    m_chartsDir.clear();
    m_shownBatch = dir;
    m_batchChampionDir.clear();
    m_robustnessPick.reset();  // Robustness… measures the charts' champion again
    double best = -std::numeric_limits<double>::infinity();
    for (const ExperimentRecord& e : report.experiments)
      for (const RunRecord& r : e.runs)
        if (r.fitness > best)
          std::tie(best, m_batchChampionDir) = std::pair{r.fitness, QString::fromStdString(r.dir)};
    const std::optional<PublishedBatch> published =
        m_batchChampionDir.isEmpty() ? readPublishedBatch(dir) : std::nullopt;
    if (published)
      m_chartsPanel->showBatchFigures(*published);
    else
      m_chartsPanel->showBatch(report);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Cannot show the batch"), QString::fromUtf8(e.what()));
    return false;
  }
}

bool MainWindow::startBatch(const QString& setFile, const QString& dir,
                            const std::vector<std::uint64_t>& seeds,
                            const std::vector<std::string>& overrides, int workers) {
  if (m_controller.busy()) {
    showError(tr("Cannot start"), tr("The batch cannot start: a run is already going"));
    return false;
  }
  m_chartsPanel->clear(1, QString());
  if (!m_controller.startBatch(setFile, dir, workers > 0 ? workers : m_evolutionPanel->workers(), seeds,
                               overrides))
    return false;
  m_batchDir = QDir(dir).absolutePath();
  m_follower->unfollow(m_batchDir);  // the controller reports it from now on
  return true;
}

void MainWindow::showRunCharts(const QString& dir) {
  QString error;
  if (!m_chartsPanel->showRunFolder(dir, &error)) {
    statusBar()->showMessage(tr("Cannot show the run: %1").arg(error));
    return;
  }
  m_chartsDir = dir;
  m_shownBatch.clear();
  m_batchChampionDir.clear();
  m_robustnessPick.reset();  // Robustness… measures the charts' champion again
  m_pendingReplay.reset();   // it was the live run's
  int lastGeneration = -1, population = 0;
  for (const WalkRecord& w : m_chartsPanel->walks()) {
    lastGeneration = std::max(lastGeneration, w.generation);
    population = std::max(population, w.index + 1);
  }
  m_viewportPanel->bar()->setGenerations(lastGeneration, population);
}

void MainWindow::showReferenceCheck(double timeStep, const WalkRecord& reference) {
  m_chartsPanel->setReferenceCheck(timeStep, reference);
  const WalkRecord evolved = m_chartsPanel->champion().value_or(WalkRecord{});
  m_referenceNote = tr("the champion at the reference time step %1 s: D %2 m, F %3 (evolved: D %4 m, F %5)")
                        .arg(timeStep)
                        .arg(reference.distance, 0, 'f', 3)
                        .arg(reference.fitness, 0, 'f', 3)
                        .arg(evolved.distance, 0, 'f', 3)
                        .arg(evolved.fitness, 0, 'f', 3);
  statusBar()->showMessage(m_referenceNote);
}

}  // namespace leggen::ui

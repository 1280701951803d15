#include "workbench/folder_follower.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QTimer>

#include <exception>
#include <utility>

#include "leggen/run/batch_report.h"
#include "leggen/run/champion_file.h"
#include "leggen/run/run_folder.h"
#include "workbench/published_batch.h"
#include "workbench/runs_panel.h"

namespace leggen::ui {

namespace {

// A batch's experiment folders and run folders (<label>/ and <label>/seed-<n>/), in name order.
void batchFolders(const QString& dir, QStringList* experiments, QStringList* runs) {
  for (const QFileInfo& experiment : QDir(dir).entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
    if (experiments) *experiments << experiment.absoluteFilePath();
    for (const QFileInfo& run :
         QDir(experiment.absoluteFilePath()).entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name))
      *runs << run.absoluteFilePath();
  }
}

}  // namespace

FolderFollower::FolderFollower(QObject* parent)
    : QObject(parent),
      m_watcher(new QFileSystemWatcher(this)),
      m_pause(new QTimer(this)),
      m_look(new QTimer(this)) {
  m_pause->setSingleShot(true);
  m_pause->setInterval(500);
  connect(m_pause, &QTimer::timeout, this, &FolderFollower::report);
  m_look->setInterval(5000);
  connect(m_look, &QTimer::timeout, this, &FolderFollower::look);
  connect(m_watcher, &QFileSystemWatcher::directoryChanged, this, [this](const QString& path) {
    if (!m_notifications) return;
    // The followed folder this one belongs to: itself, or the batch above it.
    for (const QString& dir : std::as_const(m_followed))
      if (path == dir || path.startsWith(dir + '/')) m_changed.insert(dir);
    m_pause->start();
  });
}

bool FolderFollower::follow(const QString& dirIn) {
  const QString dir = QDir(dirIn).absolutePath();
  if (isFinished(dir)) return false;
  m_followed.insert(dir);
  m_state[dir] = stateOf(dir);
  watchFoldersOf(dir);
  if (m_look->interval() > 0) m_look->start();
  return true;
}

void FolderFollower::unfollow(const QString& dirIn) {
  const QString dir = QDir(dirIn).absolutePath();
  m_followed.remove(dir);
  m_changed.remove(dir);
  m_state.remove(dir);
  if (m_followed.isEmpty()) m_look->stop();
  for (const QString& path : m_watcher->directories())
    if (path == dir || path.startsWith(dir + '/')) m_watcher->removePath(path);
}

QStringList FolderFollower::followed() const { return QStringList(m_followed.begin(), m_followed.end()); }

void FolderFollower::setPause(int ms) { m_pause->setInterval(ms); }

void FolderFollower::setLookInterval(int ms) {
  m_look->setInterval(ms);
  if (ms <= 0)
    m_look->stop();
  else if (!m_followed.isEmpty())
    m_look->start();
}

void FolderFollower::look() {
  for (const QString& dir : std::as_const(m_followed)) {
    QString now = stateOf(dir);
    if (now == m_state.value(dir)) continue;
    m_state[dir] = std::move(now);
    m_changed.insert(dir);
    m_pause->start();
  }
}

QString FolderFollower::stateOf(const QString& dir) {
  QStringList runs;
  if (RunsPanel::isBatchFolder(dir))
    batchFolders(dir, nullptr, &runs);
  else
    runs << dir;
  QString state;
  for (const QString& run : runs)
    for (const char* file : {run_files::kCheckpoint, run_files::kChampion}) {
      const QFileInfo info(run + '/' + file);
      state += QStringLiteral("%1:%2:%3;")
                   .arg(info.filePath())
                   .arg(info.exists() ? info.lastModified().toMSecsSinceEpoch() : -1)
                   .arg(info.exists() ? info.size() : -1);
    }
  return state;
}

void FolderFollower::watchFoldersOf(const QString& dir) {
  // A run: its folder. A batch: its folder, each experiment's and each run's (two levels down).
  QStringList paths{dir};
  if (RunsPanel::isBatchFolder(dir)) batchFolders(dir, &paths, &paths);
  const QStringList watched = m_watcher->directories();
  for (const QString& p : paths)
    if (!watched.contains(p)) m_watcher->addPath(p);
}

void FolderFollower::report() {
  const QSet<QString> dirs = std::exchange(m_changed, {});
  for (const QString& dir : dirs) {
    if (!m_followed.contains(dir)) continue;
    const bool finished = isFinished(dir);
    if (finished) {
      unfollow(dir);
    } else {
      watchFoldersOf(dir);  // new experiments and runs
      m_state[dir] = stateOf(dir);
    }
    emit changed(dir, finished);
  }
}

namespace {

// A run is done once its last generation is in and its champion has been walked at the reference
// steps (when its parameters ask for that: it is the last thing a run writes).
bool runDone(const std::string& dir) {
  const RunFolderInfo info = readRunFolderInfo(dir);
  if (!info.finished) return false;
  if (info.config.setup.params.verify.timeStep <= 0) return true;
  return readChampionFile(dir + "/" + run_files::kChampion).reference.has_value();
}

}  // namespace

bool FolderFollower::isFinished(const QString& dir) {
  try {
    if (!RunsPanel::isBatchFolder(dir)) return runDone(dir.toStdString());
    const BatchReport report = readBatchReport(dir.toStdString());
    bool complete = true, anyRun = false;
    for (const ExperimentRecord& e : report.experiments) {
      complete = complete && static_cast<int>(e.runs.size()) >= e.plannedRuns;
      for (const RunRecord& r : e.runs) {
        anyRun = true;
        complete = complete && runDone(r.dir);
      }
    }
    // A published batch (its summary without its run folders) is as finished as it gets.
    return complete || (!anyRun && readPublishedBatch(dir).has_value());
  } catch (const std::exception&) {
    return false;  // being written, or not yet readable: follow it
  }
}

}  // namespace leggen::ui

#include "workbench/runs_panel.h"

#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>

#include <optional>

#include "leggen/ga/optimizer_settings.h"
#include "leggen/run/batch_report.h"
#include "leggen/run/run_folder.h"
#include "workbench/published_batch.h"

namespace leggen::ui {
namespace {

constexpr int kDirRole = Qt::UserRole;
constexpr int kFinishedRole = Qt::UserRole + 1;
constexpr int kBatchRole = Qt::UserRole + 2;
constexpr int kPublishedRole = Qt::UserRole + 3;

QString stateText(const RunFolderInfo& info, bool inProgress) {
  if (inProgress)
    return info.finished ? QObject::tr("running: the champion walked at the reference steps")
                         : QObject::tr("running: generation %1 being walked").arg(info.nextGeneration);
  return info.finished ? QObject::tr("finished")
                       : QObject::tr("stopped before generation %1").arg(info.nextGeneration);
}

// The run folder in `dir`, or nullopt (with the reason in `error`) when it is none or damaged.
std::optional<RunFolderInfo> runFolderInfo(const QString& dir, QString* error = nullptr) {
  try {
    return readRunFolderInfo(dir.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return std::nullopt;
  }
}

void describeRun(QTreeWidgetItem* item, const RunFolderInfo& info, const QString& dir, const QString& name,
                 bool inProgress) {
  const WalkSetup& setup = info.config.setup;
  item->setText(0, QStringLiteral("%1\n  %2 · %3 %4 · %5 · seed %6 · %7")
                       .arg(name, QString::fromStdString(setup.robot.name),
                            QString::fromStdString(toString(setup.method)),
                            QString::fromStdString(toString(setup.pattern)),
                            QString::fromUtf8(optimizerKindName(setup.params.optimizer.kind)))
                       .arg(info.config.seed)
                       .arg(stateText(info, inProgress)));
  item->setToolTip(0, dir);
  item->setData(0, kDirRole, dir);
  item->setData(0, kFinishedRole, info.finished);
  item->setData(0, kBatchRole, false);
}

}  // namespace

RunsPanel::RunsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  auto* buttons = new QHBoxLayout;
  auto* open = new QPushButton(tr("Open run or batch folder…"));
  open->setObjectName("openRun");
  m_resume = new QPushButton(tr("Resume"));
  m_resume->setObjectName("resumeRun");
  m_resume->setToolTip(tr("Continue the selected unfinished run to exactly the result it would have had"));
  buttons->addWidget(open);
  buttons->addWidget(m_resume);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  m_list = new QTreeWidget;
  m_list->setObjectName("runList");
  m_list->setHeaderHidden(true);
  m_list->setAlternatingRowColors(true);
  m_list->setRootIsDecorated(true);
  layout->addWidget(m_list, 1);
  m_details = new QLabel(tr("Runs and batches started here or opened from disk are listed here."));
  m_details->setWordWrap(true);
  layout->addWidget(m_details);

  connect(open, &QPushButton::clicked, this, &RunsPanel::openRequested);
  connect(m_resume, &QPushButton::clicked, this, [this] {
    if (!selectedRun().isEmpty() && !selectedIsBatch()) emit resumeRequested(selectedRun());
  });
  connect(m_list, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    updateButtons();
    if (!item) return;
    const QString dir = item->data(0, kDirRole).toString();
    if (item->data(0, kBatchRole).toBool())
      emit batchSelected(dir);
    else
      emit runSelected(dir);
  });
  updateButtons();
}

bool RunsPanel::isBatchFolder(const QString& dir) {
  return QFileInfo(QDir(dir).filePath("batch.json")).isFile();
}

QTreeWidgetItem* RunsPanel::topLevelItem(const QString& dir) const {
  for (int i = 0; i < m_list->topLevelItemCount(); ++i)
    if (m_list->topLevelItem(i)->data(0, kDirRole).toString() == dir) return m_list->topLevelItem(i);
  return nullptr;
}

bool RunsPanel::describeBatch(QTreeWidgetItem* item, const QString& dir, QString* error) {
  BatchReport report;
  try {
    report = readBatchReport(dir.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
  int planned = 0, started = 0, finished = 0;
  for (const ExperimentRecord& e : report.experiments) {
    planned += e.plannedRuns;
    started += static_cast<int>(e.runs.size());
    for (const RunRecord& r : e.runs) finished += r.finished ? 1 : 0;
  }
  // Without run folders but with a summary: a batch kept for its results (published).
  const std::optional<PublishedBatch> published = started == 0 ? readPublishedBatch(dir) : std::nullopt;
  if (published)
    item->setText(0,
                  tr("%1\n  batch · %2 experiments · published summary of %3 runs (run folders not included)")
                      .arg(QFileInfo(dir).fileName())
                      .arg(report.experiments.size())
                      .arg(published->runs));
  else
    item->setText(0, tr("%1\n  batch · %2 experiments · %3 of %4 runs finished%5")
                         .arg(QFileInfo(dir).fileName())
                         .arg(report.experiments.size())
                         .arg(finished)
                         .arg(planned)
                         .arg(started > finished ? tr(", %1 under way").arg(started - finished) : QString()));
  item->setToolTip(0, dir);
  item->setData(0, kDirRole, dir);
  item->setData(0, kFinishedRole, finished == planned);
  item->setData(0, kBatchRole, true);
  item->setData(0, kPublishedRole, published.has_value());
  // Its runs, in the batch's order.
  qDeleteAll(item->takeChildren());
  for (const ExperimentRecord& e : report.experiments)
    for (const RunRecord& r : e.runs) {
      const QString runDir = QString::fromStdString(r.dir);
      const std::optional<RunFolderInfo> info = runFolderInfo(runDir);
      if (!info) continue;
      auto* child = new QTreeWidgetItem(item);
      describeRun(child, *info, runDir, tr("%1 seed %2").arg(QString::fromStdString(e.label)).arg(r.seed),
                  runDir == m_inProgress);
    }
  return true;
}

bool RunsPanel::addRun(const QString& dirIn, QString* error) {
  const QString dir = QDir(dirIn).absolutePath();
  const bool batch = isBatchFolder(dir);
  std::optional<RunFolderInfo> info;
  if (!batch) {
    info = runFolderInfo(dir, error);
    if (!info) return false;
  }
  QTreeWidgetItem* item = topLevelItem(dir);
  const bool isNew = item == nullptr;
  if (isNew) item = new QTreeWidgetItem;
  if (batch) {
    if (!describeBatch(item, dir, error)) {
      if (isNew) delete item;
      return false;
    }
  } else {
    describeRun(item, *info, dir, QFileInfo(dir).fileName(), dir == m_inProgress);
  }
  if (isNew) m_list->insertTopLevelItem(0, item);
  m_list->setCurrentItem(item);
  updateButtons();
  return true;
}

QStringList RunsPanel::runs() const {
  QStringList out;
  for (int i = 0; i < m_list->topLevelItemCount(); ++i)
    out << m_list->topLevelItem(i)->data(0, kDirRole).toString();
  return out;
}

QString RunsPanel::selectedRun() const {
  const QTreeWidgetItem* item = m_list->currentItem();
  return item ? item->data(0, kDirRole).toString() : QString();
}

bool RunsPanel::selectedIsBatch() const {
  const QTreeWidgetItem* item = m_list->currentItem();
  return item && item->data(0, kBatchRole).toBool();
}

QStringList RunsPanel::batchRuns(const QString& dir) const {
  QStringList out;
  if (const QTreeWidgetItem* item = topLevelItem(QDir(dir).absolutePath()))
    for (int i = 0; i < item->childCount(); ++i) out << item->child(i)->data(0, kDirRole).toString();
  return out;
}

QString RunsPanel::details() const { return m_details->text(); }

void RunsPanel::refresh() {
  refreshWhere([](const QString&) { return true; });
}

void RunsPanel::refreshEntry(const QString& dir) {
  const QString abs = QDir(dir).absolutePath();
  refreshWhere([&](const QString& d) { return d == abs; });
}

void RunsPanel::setRunInProgress(const QString& dir) {
  const QString before = m_inProgress;
  m_inProgress = dir.isEmpty() ? QString() : QDir(dir).absolutePath();
  refreshWhere([&](const QString& d) { return d == before || d == m_inProgress; });
}

void RunsPanel::refreshWhere(const std::function<bool(const QString&)>& wanted) {
  // Rebuilding a batch's children must not move the selection (nor announce a new one).
  const QString selected = selectedRun();
  const QSignalBlocker quiet(m_list);
  for (int i = 0; i < m_list->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = m_list->topLevelItem(i);
    const QString dir = item->data(0, kDirRole).toString();
    if (item->data(0, kBatchRole).toBool()) {
      bool any = wanted(dir);
      for (int c = 0; c < item->childCount(); ++c)
        any = any || wanted(item->child(c)->data(0, kDirRole).toString());
      if (any) describeBatch(item, dir, nullptr);
      continue;
    }
    if (!wanted(dir)) continue;
    if (const std::optional<RunFolderInfo> info = runFolderInfo(dir))
      describeRun(item, *info, dir, QFileInfo(dir).fileName(), dir == m_inProgress);
  }
  for (QTreeWidgetItemIterator it(m_list); *it; ++it)
    if ((*it)->data(0, kDirRole).toString() == selected) m_list->setCurrentItem(*it);
  updateButtons();
}

void RunsPanel::setBusy(bool busy) {
  m_busy = busy;
  updateButtons();
}

void RunsPanel::updateButtons() {
  const QTreeWidgetItem* item = m_list->currentItem();
  const bool batch = item && item->data(0, kBatchRole).toBool();
  m_resume->setEnabled(!m_busy && item && !batch && !item->data(0, kFinishedRole).toBool());
  if (!item) return;
  const QString dir = item->data(0, kDirRole).toString();
  if (!batch)
    m_details->setText(dir);
  else if (item->data(0, kPublishedRole).toBool())
    m_details->setText(tr("%1\nA published batch: its summary and figures, without its run folders (nothing "
                          "to continue or replay here).")
                           .arg(dir));
  else if (item->data(0, kFinishedRole).toBool())
    m_details->setText(tr("%1\nEvery run of the batch has finished.").arg(dir));
  else
    m_details->setText(
        tr("%1\nTo continue it: Run → Run batch…, with its experiment-set file and this folder.").arg(dir));
}

}  // namespace leggen::ui

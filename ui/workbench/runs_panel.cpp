#include "workbench/runs_panel.h"

#include <QAction>
#include <QDesktopServices>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QUrl>
#include <QVBoxLayout>

#include <optional>

#include "leggen/ga/optimizer_settings.h"
#include "leggen/run/batch_report.h"
#include "leggen/run/run_folder.h"
#include "workbench/folder_trash.h"
#include "workbench/published_batch.h"
#include "workbench/shortcuts_dialog.h"

namespace leggen::ui {
namespace {

constexpr int kDirRole = Qt::UserRole;
constexpr int kFinishedRole = Qt::UserRole + 1;
constexpr int kBatchRole = Qt::UserRole + 2;
constexpr int kPublishedRole = Qt::UserRole + 3;
constexpr int kNameRole = Qt::UserRole + 4;
constexpr int kSummaryRole = Qt::UserRole + 5;  // the whole description (the entry may be elided)

QString emptyText() {
  return QObject::tr("Runs and batches started here or opened from disk are listed here.");
}

// Whether `path` is `dir` or inside it.
bool within(const QString& path, const QString& dir) {
  return !dir.isEmpty() && (path == dir || path.startsWith(dir + '/'));
}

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

// What matters first, so that an entry cut at the panel's edge still says it: the name, the seed
// and the state; then the robot and how it was evolved. A batch's runs take one line each.
void describeRun(QTreeWidgetItem* item, const RunFolderInfo& info, const QString& dir, const QString& name,
                 bool inProgress, bool inBatch) {
  const WalkSetup& setup = info.config.setup;
  const QString what =
      QStringLiteral("%1 · %2 %3 · %4")
          .arg(QString::fromStdString(setup.robot.name), QString::fromStdString(toString(setup.method)),
               QString::fromStdString(toString(setup.pattern)),
               QString::fromUtf8(optimizerKindName(setup.params.optimizer.kind)));
  const QString state = stateText(info, inProgress);
  const QString summary = inBatch
                              ? QStringLiteral("%1 · %2").arg(state, what)
                              : QStringLiteral("seed %1 · %2 · %3").arg(info.config.seed).arg(state, what);
  item->setText(0, inBatch ? QStringLiteral("%1 · %2").arg(name, summary)
                           : QStringLiteral("%1\n  %2").arg(name, summary));
  item->setToolTip(0, dir);
  item->setData(0, kDirRole, dir);
  item->setData(0, kNameRole, name);
  item->setData(0, kSummaryRole, summary);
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
  // One click from a co-design run to the body it evolved (hidden for the other runs).
  m_championRobot = new QPushButton(tr("Champion's robot"));
  m_championRobot->setObjectName("openChampionRobot");
  m_championRobot->setToolTip(
      tr("Open the robot this co-design run evolved (its champion_robot.json) in the Robot panel"));
  m_championRobot->setVisible(false);
  buttons->addWidget(open);
  buttons->addWidget(m_resume);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  m_list = new QTreeWidget;
  m_list->setObjectName("runList");
  m_list->setHeaderHidden(true);
  m_list->setAlternatingRowColors(true);
  m_list->setRootIsDecorated(true);
  // Ctrl+click a second run to compare the two.
  m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);
  m_list->setContextMenuPolicy(Qt::CustomContextMenu);
  layout->addWidget(m_list, 1);
  // (Under the list, not beside Resume: a third button there widened the left column at 1280 px.)
  auto* championRow = new QHBoxLayout;
  championRow->addWidget(m_championRobot);
  championRow->addStretch(1);
  layout->addLayout(championRow);
  m_details = new QLabel(emptyText());
  m_details->setWordWrap(true);
  m_details->setTextInteractionFlags(Qt::TextSelectableByMouse);  // (paths to copy)
  layout->addWidget(m_details);

  // Delete, while the list has the focus: the selected entry's folder to the trash (asking).
  m_trash = new QAction(tr("Move run folder to trash…"), this);
  m_trash->setObjectName("trashRunAction");
  m_trash->setShortcut(QKeySequence::Delete);
  m_trash->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  m_trash->setProperty(ShortcutsDialog::kShortcutPlace, tr("Runs panel (its list focused)"));
  m_list->addAction(m_trash);
  connect(m_trash, &QAction::triggered, this, [this] {
    if (!selectedRun().isEmpty()) moveToTrash(selectedRun());
  });

  m_openUrl = [](const QUrl& url) { return QDesktopServices::openUrl(url); };
  m_ask = [this](const QString& title, const QString& question) {
    return QMessageBox::question(this, title, question, QMessageBox::Yes | QMessageBox::No,
                                 QMessageBox::No) == QMessageBox::Yes;
  };
  m_tell = [this](const QString& title, const QString& message) {
    QMessageBox::warning(this, title, message);
  };

  connect(open, &QPushButton::clicked, this, &RunsPanel::openRequested);
  connect(m_resume, &QPushButton::clicked, this, [this] {
    if (!selectedRun().isEmpty() && !selectedIsBatch()) emit resumeRequested(selectedRun());
  });
  connect(m_championRobot, &QPushButton::clicked, this, [this] {
    if (!selectedRun().isEmpty() && !selectedIsBatch()) openChampionRobot(selectedRun());
  });
  connect(m_list, &QTreeWidget::currentItemChanged, this, [this] { updateButtons(); });
  connect(m_list, &QTreeWidget::itemSelectionChanged, this, &RunsPanel::announceSelection);
  connect(m_list, &QWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
    QTreeWidgetItem* item = m_list->itemAt(pos);
    if (!item) return;
    // A right click outside the selection acts on the entry clicked (as a file manager does).
    if (!item->isSelected()) selectAlone(item);
    QMenu* menu = createContextMenu(item->data(0, kDirRole).toString());
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->popup(m_list->viewport()->mapToGlobal(pos));
  });
  updateButtons();
}

bool RunsPanel::isBatchFolder(const QString& dir) {
  return QFileInfo(QDir(dir).filePath("batch.json")).isFile();
}

QString RunsPanel::championRobotFile(const QString& dir) {
  const QString file = QDir(dir).filePath(run_files::kChampionRobot);
  return QFileInfo(file).isFile() ? file : QString();
}

bool RunsPanel::openChampionRobot(const QString& dir) {
  const QString file = championRobotFile(dir);
  if (file.isEmpty()) {
    tell(tr("No champion's robot"),
         tr("%1 has no %2: only a co-design run (a robot file with design ranges) evolves a robot.")
             .arg(QDir::toNativeSeparators(dir), run_files::kChampionRobot));
    return false;
  }
  emit championRobotRequested(file);
  return true;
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
  const QString summary =
      published ? tr("batch · %1 experiments · published summary of %2 runs (run folders not included)")
                      .arg(report.experiments.size())
                      .arg(published->runs)
                : tr("batch · %1 experiments · %2 of %3 runs finished%4")
                      .arg(report.experiments.size())
                      .arg(finished)
                      .arg(planned)
                      .arg(started > finished ? tr(", %1 under way").arg(started - finished) : QString());
  item->setText(0, QStringLiteral("%1\n  %2").arg(QFileInfo(dir).fileName(), summary));
  item->setData(0, kNameRole, QFileInfo(dir).fileName());
  item->setData(0, kSummaryRole, summary);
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
                  runDir == m_inProgress, true);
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
    describeRun(item, *info, dir, QFileInfo(dir).fileName(), dir == m_inProgress, false);
  }
  if (isNew) m_list->insertTopLevelItem(0, item);
  selectAlone(item);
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
  // Rebuilding a batch's children must not move the selection (nor announce a new one): the
  // entries selected (two when comparing) and the current one come back as they were.
  const QString current = selectedRun();
  const QStringList selected = selectedRuns();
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
      describeRun(item, *info, dir, QFileInfo(dir).fileName(), dir == m_inProgress, false);
  }
  if (QTreeWidgetItem* item = itemOf(current)) m_list->setCurrentItem(item, 0, QItemSelectionModel::NoUpdate);
  m_list->clearSelection();
  for (const QString& dir : selected)
    if (QTreeWidgetItem* item = itemOf(dir)) item->setSelected(true);
  updateButtons();
}

void RunsPanel::setBusy(bool busy) {
  m_busy = busy;
  updateButtons();
}

QTreeWidgetItem* RunsPanel::itemOf(const QString& dir) const {
  if (dir.isEmpty()) return nullptr;
  for (QTreeWidgetItemIterator it(m_list); *it; ++it)
    if ((*it)->data(0, kDirRole).toString() == dir) return *it;
  return nullptr;
}

QStringList RunsPanel::selectedRuns() const {
  QStringList out;
  for (QTreeWidgetItemIterator it(m_list, QTreeWidgetItemIterator::Selected); *it; ++it)
    out << (*it)->data(0, kDirRole).toString();
  return out;
}

QString RunsPanel::entryName(const QString& dir) const {
  const QTreeWidgetItem* item = itemOf(QDir(dir).absolutePath());
  return item ? item->data(0, kNameRole).toString() : QString();
}

void RunsPanel::announceSelection() {
  updateButtons();
  QList<QTreeWidgetItem*> items;
  for (QTreeWidgetItemIterator it(m_list, QTreeWidgetItemIterator::Selected); *it; ++it) items << *it;
  const auto isBatch = [](const QTreeWidgetItem* i) { return i->data(0, kBatchRole).toBool(); };
  if (items.size() == 2 && !isBatch(items[0]) && !isBatch(items[1])) {
    const QString a = items[0]->data(0, kDirRole).toString(), b = items[1]->data(0, kDirRole).toString();
    QString nameA = items[0]->data(0, kNameRole).toString(), nameB = items[1]->data(0, kNameRole).toString();
    // Two runs of the same name (e.g. two "ga" folders): named with their parent folders.
    if (nameA == nameB) {
      nameA = QDir(a).dirName().prepend(QFileInfo(a).dir().dirName() + '/');
      nameB = QDir(b).dirName().prepend(QFileInfo(b).dir().dirName() + '/');
    }
    emit compareRequested({a, b}, {nameA, nameB});
    return;
  }
  if (items.size() != 1) return;
  const QString dir = items[0]->data(0, kDirRole).toString();
  if (isBatch(items[0]))
    emit batchSelected(dir);
  else
    emit runSelected(dir);
}

bool RunsPanel::compare(const QString& a, const QString& b) {
  QTreeWidgetItem* first = itemOf(QDir(a).absolutePath());
  QTreeWidgetItem* second = itemOf(QDir(b).absolutePath());
  if (!first || !second || first == second || first->data(0, kBatchRole).toBool() ||
      second->data(0, kBatchRole).toBool())
    return false;
  {
    const QSignalBlocker quiet(m_list);  // one announcement, of the two
    selectAlone(first);
  }
  m_list->setCurrentItem(second, 0, QItemSelectionModel::Select);
  return true;
}

QString RunsPanel::removalRefusal(const QString& dir) const {
  if (!itemOf(dir)) return tr("%1 is not listed").arg(dir);
  // The window's reason first (it knows the batch going too), then the run marked going here:
  // it, a folder holding it (its batch), or a folder inside it.
  if (const QString why = m_guard ? m_guard(dir) : QString(); !why.isEmpty()) return why;
  if (!m_inProgress.isEmpty() && (within(m_inProgress, dir) || within(dir, m_inProgress)))
    return tr("%1 is being walked now (the run in progress%2): stop it first")
        .arg(dir, m_inProgress == dir ? QString() : tr(" is in it"));
  return {};
}

void RunsPanel::tell(const QString& title, const QString& message) {
  m_lastMessage = message;
  if (m_tell) m_tell(title, message);
}

bool RunsPanel::moveToTrash(const QString& dirIn) {
  const QString dir = QDir(dirIn).absolutePath();
  if (const QString why = removalRefusal(dir); !why.isEmpty()) {
    tell(tr("Cannot move to the trash"), tr("The folder stays: %1.").arg(why));
    return false;
  }
  const QTreeWidgetItem* item = itemOf(dir);
  const bool batch = item->data(0, kBatchRole).toBool();
  const QString what =
      batch ? tr("the batch %1 with all its runs").arg(item->data(0, kNameRole).toString())
            : tr("the run %1 (%2)")
                  .arg(item->data(0, kNameRole).toString(), item->data(0, kSummaryRole).toString());
  const QString question = tr("Move this folder to the trash?\n\n%1\n\nIt holds %2: %3.\n\n"
                              "It can be put back from the desktop's trash.")
                               .arg(dir, what, folderContents(dir));
  if (!m_ask || !m_ask(tr("Move to trash"), question)) {
    m_lastMessage = tr("Not moved to the trash: %1").arg(dir);
    return false;
  }
  QString error;
  if (!moveFolderToTrash(dir, &error)) {
    tell(tr("Cannot move to the trash"), error);
    return false;
  }
  m_lastMessage = tr("Moved to the trash: %1").arg(dir);
  {
    const QSignalBlocker quiet(m_list);
    // A batch's run: the batch's entry follows (its run is gone from it) and is selected.
    if (QTreeWidgetItem* parent = item->parent()) {
      describeBatch(parent, parent->data(0, kDirRole).toString(), nullptr);
      selectAlone(parent);
    }
    dropEntriesUnder(dir);
  }
  selectCurrentAlone();
  emit removed(dir);
  return true;
}

bool RunsPanel::removeFromList(const QString& dirIn) {
  const QString dir = QDir(dirIn).absolutePath();
  if (!topLevelItem(dir)) return false;
  {
    const QSignalBlocker quiet(m_list);
    delete topLevelItem(dir);
  }
  m_lastMessage = tr("Taken off the list (the folder stays): %1").arg(dir);
  selectCurrentAlone();
  emit removed(dir);
  return true;
}

void RunsPanel::dropEntriesUnder(const QString& dir) {
  for (int i = m_list->topLevelItemCount() - 1; i >= 0; --i)
    if (within(m_list->topLevelItem(i)->data(0, kDirRole).toString(), dir)) delete m_list->topLevelItem(i);
}

void RunsPanel::selectAlone(QTreeWidgetItem* item) {
  // Explicitly: without a command the view takes one from the keyboard modifiers held now, and a
  // Ctrl or Shift still down (the shortcut that opened a run) would add to the selection.
  m_list->setCurrentItem(item, 0, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

void RunsPanel::selectCurrentAlone() {
  {
    const QSignalBlocker quiet(m_list);
    m_list->clearSelection();
    if (QTreeWidgetItem* item = m_list->currentItem()) item->setSelected(true);
  }
  announceSelection();  // (the charts follow the entry now selected; none: they stay)
}

bool RunsPanel::reveal(const QString& dir) {
  if (m_openUrl && m_openUrl(QUrl::fromLocalFile(dir))) return true;
  tell(tr("Cannot show the folder"), tr("No file manager could show the folder: %1").arg(dir));
  return false;
}

QMenu* RunsPanel::createContextMenu(const QString& dirIn) {
  const QString dir = QDir(dirIn).absolutePath();
  const QTreeWidgetItem* item = itemOf(dir);
  if (!item) return nullptr;
  auto* menu = new QMenu(this);
  menu->setObjectName("runContextMenu");
  const bool batch = item->data(0, kBatchRole).toBool();
  if (!batch && !m_busy && !item->data(0, kFinishedRole).toBool())
    menu->addAction(tr("Resume"), this, [this, dir] { emit resumeRequested(dir); });
  if (!batch && !championRobotFile(dir).isEmpty())
    menu->addAction(tr("Open champion's robot"), this, [this, dir] { openChampionRobot(dir); })
        ->setObjectName("openChampionRobotAction");
  QAction* show = menu->addAction(tr("Show in file manager"), this, [this, dir] { reveal(dir); });
  show->setObjectName("revealRunAction");
  if (!batch) {
    // Compare with any other run listed (at the top or in a batch).
    QMenu* with = menu->addMenu(tr("Compare with"));
    with->menuAction()->setObjectName("compareWithMenu");
    for (QTreeWidgetItemIterator it(m_list); *it; ++it) {
      const QString other = (*it)->data(0, kDirRole).toString();
      if (other == dir || (*it)->data(0, kBatchRole).toBool()) continue;
      QAction* a = with->addAction((*it)->data(0, kNameRole).toString(), this,
                                   [this, dir, other] { compare(dir, other); });
      a->setToolTip(other);
      a->setData(other);
    }
    with->setEnabled(!with->isEmpty());
  }
  menu->addSeparator();
  QAction* trash =
      menu->addAction(batch ? tr("Move batch folder to trash…") : tr("Move run folder to trash…"), this,
                      [this, dir] { moveToTrash(dir); });
  trash->setObjectName("trashRunMenuAction");
  trash->setShortcut(m_trash->shortcut());  // (shown; the key itself is the list's action)
  trash->setShortcutContext(Qt::WidgetShortcut);
  const QString refusal = removalRefusal(dir);
  trash->setEnabled(refusal.isEmpty());
  if (!refusal.isEmpty()) trash->setToolTip(refusal);
  if (!item->parent()) {
    QAction* forget = menu->addAction(tr("Remove from list"), this, [this, dir] { removeFromList(dir); });
    forget->setObjectName("forgetRunAction");
    forget->setToolTip(tr("Forget the entry; the folder stays on disk"));
  }
  menu->setToolTipsVisible(true);
  return menu;
}

void RunsPanel::updateButtons() {
  const QTreeWidgetItem* item = m_list->currentItem();
  const bool batch = item && item->data(0, kBatchRole).toBool();
  m_resume->setEnabled(!m_busy && item && !batch && !item->data(0, kFinishedRole).toBool());
  m_championRobot->setVisible(item && !batch &&
                              !championRobotFile(item->data(0, kDirRole).toString()).isEmpty());
  m_trash->setEnabled(item != nullptr);
  const QStringList selected = selectedRuns();
  const auto isRun = [this](const QString& d) { return !itemOf(d)->data(0, kBatchRole).toBool(); };
  if (selected.size() == 2 && isRun(selected[0]) && isRun(selected[1])) {
    m_details->setText(tr("Comparing %1 and %2 in the charts (Ctrl+click one to leave).")
                           .arg(entryName(selected[0]), entryName(selected[1])));
    return;
  }
  if (selected.size() >= 2) {
    m_details->setText(
        tr("%1 entries selected: select two runs (not batches) to compare them.").arg(selected.size()));
    return;
  }
  if (!item) {
    m_details->setText(emptyText());
    return;
  }
  const QString dir = item->data(0, kDirRole).toString();
  const QString hint = tr("Right-click for more; Ctrl+click a second run to compare.");
  if (!batch)
    m_details->setText(QStringLiteral("%1\n%2\n%3").arg(dir, item->data(0, kSummaryRole).toString(), hint));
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

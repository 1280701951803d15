// The Runs panel: run folders and batch folders opened (and started) in this program, with their
// state. A batch lists its runs under it. Selecting a run fills the charts from its files;
// selecting a batch shows the batch's figures; an unfinished run can be resumed. Two runs selected
// together (Ctrl+click, or Compare with…) are compared in the charts. An entry's folder can be
// moved to the trash (asking first; never the run or batch going), shown in the file manager, or
// the entry taken off the list. A co-design run's evolved robot (champion_robot.json) opens in the
// Robot panel with one click.
#pragma once

#include <QWidget>

#include <functional>
#include <utility>

class QAction;
class QLabel;
class QMenu;
class QPushButton;
class QUrl;
class QTreeWidget;
class QTreeWidgetItem;

namespace leggen::ui {

class RunsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RunsPanel(QWidget* parent = nullptr);

  /// Adds (or refreshes) a run folder or a batch folder (one with batch.json) in the list and
  /// selects it. Returns false (with `error`) if it is neither.
  bool addRun(const QString& dir, QString* error = nullptr);
  /// The folders listed at the top level (runs and batches), newest first.
  QStringList runs() const;
  /// The selected folder (a run, a batch's run, or a batch), or empty.
  QString selectedRun() const;
  bool selectedIsBatch() const;
  /// Runs listed under the batch `dir` (empty if it is not listed).
  QStringList batchRuns(const QString& dir) const;
  /// The text under the list: the selected folder and what can be done with it.
  QString details() const;
  /// Re-reads the state of every listed folder (after a run ended).
  void refresh();
  /// Re-reads the entries of `dir` (a run, a batch's run or a batch), keeping the selection.
  void refreshEntry(const QString& dir);
  /// Marks `dir` as the run being walked (empty: none): its entry, at the top or under its
  /// batch, says so and which generation it walks (refreshEntry follows it).
  void setRunInProgress(const QString& dir);
  void setBusy(bool busy);

  /// How URLs are opened (default QDesktopServices::openUrl; tests open nothing).
  void setUrlOpener(std::function<bool(const QUrl&)> opener) { m_openUrl = std::move(opener); }
  /// How a removal is confirmed (default: a Yes/No question box; tests answer it themselves).
  void setAsker(std::function<bool(const QString& title, const QString& question)> ask) {
    m_ask = std::move(ask);
  }
  /// How a refusal or a failure is told (default: a warning box).
  void setTeller(std::function<void(const QString& title, const QString& message)> tell) {
    m_tell = std::move(tell);
  }
  /// Why the folder `dir` must not be removed now (empty: it may): the window refuses the run and
  /// the batch it is walking. The run marked in progress is refused without asking it.
  void setRemovalGuard(std::function<QString(const QString& dir)> guard) { m_guard = std::move(guard); }

  /// Moves the folder of the listed entry `dir` (a run, a batch's run or a batch) to the trash,
  /// after asking with its path and what it holds; its entry (and any under it) leaves the list.
  /// False, with the reason told and in lastMessage(), when refused (in progress, not listed),
  /// not confirmed, or when the trash fails (then the folder stays).
  bool moveToTrash(const QString& dir);
  /// Takes the top-level entry `dir` off the list; its folder stays on disk.
  bool removeFromList(const QString& dir);
  /// Shows the folder `dir` in the desktop's file manager (false, told, when it cannot).
  bool reveal(const QString& dir);
  /// Selects the runs `a` and `b` together: the charts compare them (compareRequested).
  bool compare(const QString& a, const QString& b);
  /// The folders selected, in list order (two runs: being compared).
  QStringList selectedRuns() const;
  /// The name an entry is shown (and compared) by: the folder's name, or a batch's "label seed N".
  QString entryName(const QString& dir) const;
  /// The right-click menu of the entry `dir` (nullptr if not listed), owned by the caller.
  QMenu* createContextMenu(const QString& dir);
  /// The last refusal or failure told.
  QString lastMessage() const { return m_lastMessage; }

  /// Whether `dir` is a batch folder (holds batch.json).
  static bool isBatchFolder(const QString& dir);
  /// The champion's robot file of the run folder `dir` (a co-design run's champion_robot.json),
  /// or empty when it has none.
  static QString championRobotFile(const QString& dir);
  /// Asks for the champion's robot of the run `dir` to be opened (championRobotRequested);
  /// false, told, when the run has none.
  bool openChampionRobot(const QString& dir);

 signals:
  void openRequested();
  void runSelected(const QString& dir);
  void batchSelected(const QString& dir);
  void resumeRequested(const QString& dir);
  /// The robot file `file` (a run's champion_robot.json) is to be opened in the Robot panel.
  void championRobotRequested(const QString& file);
  /// Two runs selected together: their folders and the names to show them by.
  void compareRequested(const QStringList& dirs, const QStringList& names);
  /// The entry `dir` left the list (trashed or taken off), with any entries under it.
  void removed(const QString& dir);

 private:
  QTreeWidgetItem* topLevelItem(const QString& dir) const;
  QTreeWidgetItem* itemOf(const QString& dir) const;
  /// Announces what is selected: one entry (runSelected, batchSelected) or two runs (compare).
  void announceSelection();
  /// Why the entry `dir` cannot be moved to the trash now (empty: it can).
  QString removalRefusal(const QString& dir) const;
  void tell(const QString& title, const QString& message);
  /// Drops the top-level entries at or under `dir` (after its folder went).
  void dropEntriesUnder(const QString& dir);
  /// After an entry went: the current entry selected alone, and announced.
  void selectAlone(QTreeWidgetItem* item);
  void selectCurrentAlone();
  bool describeBatch(QTreeWidgetItem* item, const QString& dir, QString* error);
  void updateButtons();
  void refreshWhere(const std::function<bool(const QString&)>& wanted);

  QTreeWidget* m_list = nullptr;
  QPushButton* m_resume = nullptr;
  QPushButton* m_championRobot = nullptr;  // shown for a run with champion_robot.json
  QAction* m_trash = nullptr;              // Delete
  QLabel* m_details = nullptr;
  bool m_busy = false;
  QString m_inProgress;  // the run being walked
  std::function<bool(const QUrl&)> m_openUrl;
  std::function<bool(const QString&, const QString&)> m_ask;
  std::function<void(const QString&, const QString&)> m_tell;
  std::function<QString(const QString&)> m_guard;
  QString m_lastMessage;
};

}  // namespace leggen::ui

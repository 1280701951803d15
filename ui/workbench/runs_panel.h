// The Runs panel: run folders and batch folders opened (and started) in this program, with their
// state. A batch lists its runs under it. Selecting a run fills the charts from its files;
// selecting a batch shows the batch's figures; an unfinished run can be resumed.
#pragma once

#include <QWidget>

#include <functional>

class QLabel;
class QPushButton;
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

  /// Whether `dir` is a batch folder (holds batch.json).
  static bool isBatchFolder(const QString& dir);

 signals:
  void openRequested();
  void runSelected(const QString& dir);
  void batchSelected(const QString& dir);
  void resumeRequested(const QString& dir);

 private:
  QTreeWidgetItem* topLevelItem(const QString& dir) const;
  bool describeBatch(QTreeWidgetItem* item, const QString& dir, QString* error);
  void updateButtons();
  void refreshWhere(const std::function<bool(const QString&)>& wanted);

  QTreeWidget* m_list = nullptr;
  QPushButton* m_resume = nullptr;
  QLabel* m_details = nullptr;
  bool m_busy = false;
  QString m_inProgress;  // the run being walked
};

}  // namespace leggen::ui

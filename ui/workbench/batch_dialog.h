// Asking what to run as a batch, as `leggen-cli batch FILE --out DIR [--seeds] [--set]` does: the
// experiment-set file, the batch folder, the seeds (the file's, or others), parameter overrides for
// every experiment, and the workers. The folder is typed or picked: a new one (made when the batch
// starts), or a batch folder to continue. Before Start the dialog says what the batch is (runs,
// walks at most, about how long on these workers, from a measured walk of each experiment), which
// experiments cannot start and why, and the equivalent command line; it refuses what cannot run.
#pragma once

#include <QDialog>
#include <QHash>

#include <cstdint>
#include <string>
#include <vector>

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;
class QTimer;

namespace leggen::ui {

class BatchDialog : public QDialog {
  Q_OBJECT

 public:
  /// `setsFolder` and `runsFolder`: where the two Browse… buttons start; `workers`: the default.
  BatchDialog(const QString& setsFolder, const QString& runsFolder, int workers = 1,
              QWidget* parent = nullptr);

  QString setFile() const;
  /// The batch folder, absolute.
  QString folder() const;
  /// The seeds typed (empty: the file's). Valid when the dialog can start.
  std::vector<std::uint64_t> seeds() const;
  /// The overrides typed, one "section.key=value" per non-empty line.
  std::vector<std::string> overrides() const;
  int workers() const;
  /// What starting now would do ("a new batch folder", "continues the batch …"), or the problem.
  QString note() const;
  /// The batch's size and estimate ("2 experiments × 3 seeds = 6 runs, at most … walks, about …").
  QString plan() const;
  /// `leggen-cli batch …` that runs the same batch.
  QString commandLine() const;
  QPushButton* okButton() { return m_ok; }
  /// Works out the plan now instead of after the typing pause.
  void checkNow();
  /// Starts only what the fields say now (checked again: the typing pause may not have ended).
  void accept() override;

 private:
  void check();
  QString folderNote(QString* problem) const;

  QLineEdit* m_set;
  QLineEdit* m_folder;
  QLineEdit* m_seeds;
  QPlainTextEdit* m_overrides;
  QSpinBox* m_workers;
  QLabel* m_plan;
  QLabel* m_note;
  QLabel* m_command;
  QPushButton* m_ok;
  QTimer* m_pause;  // the plan is worked out once the typing pauses
  QString m_runsFolder;
  QHash<QString, double> m_walkSeconds;  // measured walks, by experiment configuration
};

}  // namespace leggen::ui

// Asking what to run as a batch: the experiment-set file and the batch folder. The folder is typed
// or picked: a new one (it is made when the batch starts, as `leggen-cli batch --out` does), or a
// batch folder to continue. The dialog says which, and refuses a folder that is neither.
#pragma once

#include <QDialog>

class QLabel;
class QLineEdit;
class QPushButton;

namespace leggen::ui {

class BatchDialog : public QDialog {
  Q_OBJECT

 public:
  /// `setsFolder` and `runsFolder`: where the two Browse… buttons start.
  BatchDialog(const QString& setsFolder, const QString& runsFolder, QWidget* parent = nullptr);

  QString setFile() const;
  /// The batch folder, absolute.
  QString folder() const;
  /// What starting now would do ("a new batch folder", "continues the batch …"), or the problem.
  QString note() const;
  QPushButton* okButton() { return m_ok; }

 private:
  void check();

  QLineEdit* m_set;
  QLineEdit* m_folder;
  QLabel* m_note;
  QPushButton* m_ok;
  QString m_runsFolder;
};

}  // namespace leggen::ui

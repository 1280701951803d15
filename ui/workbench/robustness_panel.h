// The Robustness panel: a champion walked on the drawn worlds of a world file's perturbation set
// (leggen/run/robustness.h), as `leggen-cli robustness CHAMPION --world FILE --trials N` does, on
// `leggen-cli worker` processes off the GUI thread; its summary as a table, its figures, and
// Save… writing what the command writes.
#pragma once

#include <QString>
#include <QWidget>

#include <functional>
#include <optional>
#include <vector>

#include "leggen/run/robustness.h"

class QChartView;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace leggen::ui {

class ElidedLabel;
class RobustnessController;

class RobustnessPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RobustnessPanel(QWidget* parent = nullptr);

  RobustnessController* controller() { return m_controller; }

  /// The champion Run measures (its name is shown); refused while a measurement goes on.
  bool setSubject(RobustnessSubject subject);
  /// No subject, and why (shown in the panel).
  void setSubjectProblem(const QString& problem);
  const std::optional<RobustnessSubject>& subject() const { return m_subject; }

  /// The measuring world's file (empty: none chosen); chooses `file` as Open world file… does.
  QString worldFile() const;
  bool chooseWorldFile(const QString& file);
  /// How Open world file… asks for a file (default: a file dialog; tests answer it).
  void setWorldFileChooser(std::function<QString()> chooser) { m_chooseWorldFile = std::move(chooser); }
  /// How Save… asks for a folder (default: a folder dialog).
  void setFolderChooser(std::function<QString()> chooser) { m_chooseFolder = std::move(chooser); }
  /// How many walk processes Run starts (default 1; the window gives the Evolution panel's).
  void setWorkersSource(std::function<int()> workers) { m_workers = std::move(workers); }

  /// Starts the measurement (false, with the reason shown, when it cannot start).
  bool run();
  void stop();
  bool busy() const;

  /// The last finished measurement (empty while none).
  const std::vector<RobustnessWalk>& walks() const { return m_walks; }
  const std::vector<RobustnessSummary>& summaries() const { return m_summaries; }
  /// Writes walks.csv, summary.csv, world.json and figures/ (PNG and SVG) into `dir`, as
  /// `leggen-cli robustness --out DIR` does; false with the reason shown.
  bool save(const QString& dir);

  /// What the panel says now (an error, a refusal, the progress or the result).
  QString message() const;
  bool messageIsError() const { return m_messageIsError; }

 signals:
  /// "Use shown" was pressed: the window answers with setSubject or setSubjectProblem.
  void subjectRequested();
  /// A measurement started or ended.
  void busyChanged(bool busy);

 private:
  void fillWorlds();
  void worldActivated(int index);
  void showMessage(const QString& text, bool error);
  void updateControls();
  void showResults();
  void showFigure();
  void clearResults();

  RobustnessController* m_controller = nullptr;
  ElidedLabel* m_subjectLabel = nullptr;
  QPushButton* m_take = nullptr;
  QComboBox* m_world = nullptr;
  QSpinBox* m_trials = nullptr;
  QPushButton* m_run = nullptr;
  QPushButton* m_stop = nullptr;
  QProgressBar* m_progress = nullptr;
  QLabel* m_message = nullptr;
  QTableWidget* m_table = nullptr;
  QComboBox* m_figure = nullptr;
  QChartView* m_chartView = nullptr;
  QPushButton* m_save = nullptr;

  std::function<QString()> m_chooseWorldFile;
  std::function<QString()> m_chooseFolder;
  std::function<int()> m_workers;
  int m_lastWorld = -1;  // the World choice before "Open world file…"
  bool m_messageIsError = false;

  std::optional<RobustnessSubject> m_subject;
  // The measurement going (or the last one): its subjects and world, then its results.
  std::vector<RobustnessSubject> m_measured;
  WorldSpec m_measuredWorld;
  std::vector<RobustnessWalk> m_walks;
  std::vector<RobustnessSummary> m_summaries;
};

}  // namespace leggen::ui

// The Evolution panel: the optimizer (the paper's GA or CMA-ES) and its settings, the gait
// method and pattern, the simulation, the seed and the walk workers. Initial values come from
// defaultParams() (never repeated here); problems are shown in the panel and block Start. When the
// settings are valid the panel says what Start would cost: walks at most, and about how long on
// the chosen workers (from a measured walk: setWalkCost). The settings are kept between sessions
// (saveSettings / restoreSettings) and can be loaded from and saved to parameter files.
#pragma once

#include <QWidget>

#include <functional>
#include <vector>

#include "leggen/control/gait.h"
#include "leggen/robot/params.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QSpinBox;
class QToolButton;
class QAction;
class QSettings;

namespace leggen::ui {

class EvolutionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EvolutionPanel(QWidget* parent = nullptr);

  const Params& params() const { return m_params; }
  GaitMethod method() const { return m_method; }
  GaitPattern pattern() const { return m_pattern; }
  std::uint64_t seed() const;
  int workers() const;
  void setWorkers(int workers);
  /// Every problem of the settings (parameters, optimizer, method with pattern); empty when valid.
  QStringList problems() const;

  /// Replaces every setting (e.g. from a run folder's config); the forms follow.
  void setSettings(const Params& params, GaitMethod method, GaitPattern pattern, std::uint64_t seed);
  /// Puts the run actions (start, pause, stop) in the panel's button row.
  void setRunActions(const QList<QAction*>& actions);
  /// Locks the forms while a run is going.
  void setLocked(bool locked);

  /// CPU seconds one walk costs per simulated second with the current robot and settings (a
  /// measured probe walk), or a negative value when unknown: the estimate before Start follows.
  void setWalkCost(double cpuSecondsPerSimulatedSecond);
  /// The panel's status line: the problems, or "Ready" with the walks and time Start would take.
  QString status() const;

  /// Replaces the parameters with a parameter file's (method, pattern and seed stay); false with
  /// `error` (nothing changed) when the file cannot be read or is not valid.
  bool loadParameters(const QString& path, QString* error);
  /// Writes the parameters as a parameter file (through a temporary file and a rename); false
  /// with `error` when it cannot.
  bool saveParameters(const QString& path, QString* error) const;
  /// Asks for a parameter file to load (or to save to), and says what went wrong.
  void chooseAndLoadParameters(const QString& folder);
  void chooseAndSaveParameters(const QString& folder);

  /// Keeps every setting for the next session, and brings back the last session's. Restoring
  /// what no longer reads (a newer or damaged entry) keeps the defaults; returns what was wrong.
  void saveSettings(QSettings& settings) const;
  QString restoreSettings(QSettings& settings);

 signals:
  void settingsChanged();

 private:
  void refresh();
  void updatePatternChoices();
  void changed();
  void showStatus();

  Params m_params = defaultParams();
  GaitMethod m_method = GaitMethod::Angles;
  GaitPattern m_pattern = GaitPattern::Trot;
  std::vector<std::function<void()>> m_refreshers;
  std::vector<QWidget*> m_editors;
  std::vector<QWidget*> m_gaEditors, m_cmaEditors;
  QComboBox* m_methodBox = nullptr;
  QComboBox* m_patternBox = nullptr;
  QSpinBox* m_seed = nullptr;
  QSpinBox* m_workers = nullptr;
  QLabel* m_problems = nullptr;
  QWidget* m_buttons = nullptr;
  bool m_locked = false;
  double m_walkCost = -1.0;  // CPU s per simulated s, < 0: unknown
};

}  // namespace leggen::ui

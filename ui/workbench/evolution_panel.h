// The Evolution panel: the optimizer (the paper's GA or CMA-ES) and its settings, the gait
// method and pattern, the simulation (the world walked on among them), the seed and the walk workers. Initial
// values come from defaultParams() (never repeated here); problems are shown in the panel and block Start.
// When the settings are valid the panel says what Start would cost: walks at most, and about how long on the
// chosen workers (from a measured walk: setWalkCost). The settings are kept between sessions (saveSettings /
// restoreSettings) and can be loaded from and saved to parameter files.
#pragma once

#include <QWidget>

#include <functional>
#include <vector>

#include "leggen/control/gait.h"
#include "leggen/robot/params.h"
#include "leggen/sim/world_spec.h"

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
  /// The world a run walks on (docs/world-file.md): the flat ground, a preset of resources/worlds/
  /// or a world file opened; and its file (empty for the flat ground).
  const WorldSpec& world() const { return m_world; }
  QString worldFile() const { return m_worldFile; }
  /// The world as `leggen-cli evolve` takes it: `--world NAME` for a preset, `--world FILE` for
  /// another file, empty for the flat ground.
  QString worldArguments() const;
  /// Walks on the world file `path` from now on (it is added to the World choice); false with
  /// `error` (InputError's message: the file and the field) and nothing changed when it does not
  /// read. An empty path is the flat ground.
  bool setWorldFile(const QString& path, QString* error);
  /// Where "Open world file…" asks for a file (default: a file dialog); tests answer for it.
  void setWorldFileChooser(std::function<QString()> chooser) { m_chooseWorldFile = std::move(chooser); }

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
  /// A world file that no longer reads leaves the flat ground, and its problem in `worldProblem`.
  void saveSettings(QSettings& settings) const;
  QString restoreSettings(QSettings& settings, QString* worldProblem = nullptr);

 signals:
  void settingsChanged();
  /// The world changed (after settingsChanged).
  void worldChanged();

 private:
  void refresh();
  void updatePatternChoices();
  void changed();
  void showStatus();
  void worldChosen(int index);
  void showWorldChoice();
  /// Opens `path` as the world, or says in a message box why it cannot; false when it cannot.
  bool openWorld(const QString& path);

  Params m_params = defaultParams();
  GaitMethod m_method = GaitMethod::Angles;
  GaitPattern m_pattern = GaitPattern::Trot;
  std::vector<std::function<void()>> m_refreshers;
  std::vector<QWidget*> m_editors;
  std::vector<QWidget*> m_gaEditors, m_cmaEditors, m_nsgaEditors;
  QComboBox* m_methodBox = nullptr;
  QComboBox* m_patternBox = nullptr;
  QComboBox* m_worldBox = nullptr;
  WorldSpec m_world;
  QString m_worldFile;
  std::function<QString()> m_chooseWorldFile;
  QSpinBox* m_seed = nullptr;
  QSpinBox* m_workers = nullptr;
  QLabel* m_problems = nullptr;
  QWidget* m_buttons = nullptr;
  bool m_locked = false;
  double m_walkCost = -1.0;  // CPU s per simulated s, < 0: unknown
};

}  // namespace leggen::ui

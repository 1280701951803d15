// The Evolution panel: the optimizer (the paper's GA or CMA-ES) and its settings, the gait
// method and pattern, the simulation, the seed and the walk workers. Initial values come from
// defaultParams() (never repeated here); problems are shown in the panel and block Start.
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

 signals:
  void settingsChanged();

 private:
  void refresh();
  void updatePatternChoices();
  void changed();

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
};

}  // namespace leggen::ui

// Measures what one walk of the robot being designed costs, for the estimate before Start: a
// short probe walk (leggen/run/run_estimate.h) a moment after the robot or the settings stop
// changing, remembered per robot and settings so that going back costs nothing. It walks in the
// GUI thread, in milliseconds, and only while no run is going: ODE's random seed is process-wide,
// and a run's reference check walks in this process.
#pragma once

#include <QHash>
#include <QObject>

#include <functional>
#include <optional>

#include "leggen/run/evaluator.h"

class QTimer;

namespace leggen::ui {

class WalkCostProbe : public QObject {
  Q_OBJECT

 public:
  /// `setup` gives what Start would walk, or nothing when it cannot start; `idle` whether this
  /// process walks nothing else now.
  WalkCostProbe(std::function<std::optional<WalkSetup>()> setup, std::function<bool()> idle,
                QObject* parent = nullptr);

  /// Measures again after the pause (or at once when `now`).
  void request(bool now = false);

 signals:
  /// CPU seconds per simulated second of a walk, or −1 when nothing can be measured.
  void measured(double cpuSecondsPerSimulatedSecond);

 private:
  void measure();

  std::function<std::optional<WalkSetup>()> m_setup;
  std::function<bool()> m_idle;
  QTimer* m_pause;
  QHash<QString, double> m_costs;
};

}  // namespace leggen::ui

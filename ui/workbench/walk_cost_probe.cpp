#include "workbench/walk_cost_probe.h"

#include <QTimer>

#include "leggen/common/error.h"
#include "leggen/run/run_estimate.h"

namespace leggen::ui {

WalkCostProbe::WalkCostProbe(std::function<std::optional<WalkSetup>()> setup, std::function<bool()> idle,
                             QObject* parent)
    : QObject(parent), m_setup(std::move(setup)), m_idle(std::move(idle)), m_pause(new QTimer(this)) {
  m_pause->setSingleShot(true);
  m_pause->setInterval(400);
  connect(m_pause, &QTimer::timeout, this, &WalkCostProbe::measure);
}

void WalkCostProbe::request(bool now) {
  if (now)
    measure();
  else
    m_pause->start();
}

void WalkCostProbe::measure() {
  m_pause->stop();
  const std::optional<WalkSetup> setup = m_setup();
  if (!setup || setup->params.walk.time <= 0) {
    emit measured(-1.0);
    return;
  }
  const QString key =
      QString::fromStdString(robotToJsonText(setup->robot) + '\n' + toString(setup->method) + '\n' +
                             toString(setup->pattern) + '\n' + paramsToJsonText(setup->params));
  if (!m_costs.contains(key)) {
    if (!m_idle()) return;  // measured once the run has ended
    try {
      m_costs.insert(key, measureWalkCpuSeconds(*setup) / setup->params.walk.time);
    } catch (const InputError&) {
      emit measured(-1.0);
      return;
    }
  }
  emit measured(m_costs.value(key));
}

}  // namespace leggen::ui

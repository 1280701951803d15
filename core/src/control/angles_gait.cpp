#include "control/angles_gait.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/servo.h"

namespace leggen {

std::string speedConstantMeaning(const GaitParams& gait) {
  return gait.speedRule == SpeedRule::Paper
             ? "each joint's speed per radian it has to cover (eq. 1, V = k x way)"
             : "fraction of the motors' maximum speed used by the joint with the longest way "
               "to go";
}

GenomeLayout anglesGenomeLayout(const RobotModel& model, const GaitParams& gait) {
  GenomeLayout layout;
  const int learned = gait.states / 2;
  for (int s = 0; s < learned; ++s) {
    const std::string state = "s" + std::to_string(s);
    for (const LegModel& leg : model.legs()) {
      layout.push_back({state + "." + leg.name + ".hip", model.hipLimits().lo, model.hipLimits().hi, "rad",
                        "hip angle of leg " + leg.name + " at the end of state " + std::to_string(s) +
                            " (mirrored in state " + std::to_string(s + learned) + " by leg " +
                            model.legs()[leg.mirror].name + ")"});
      layout.push_back({state + "." + leg.name + ".knee", model.kneeLimits().lo, model.kneeLimits().hi, "rad",
                        "knee angle of leg " + leg.name + " at the end of state " + std::to_string(s)});
    }
    layout.push_back({state + ".k", gait.velocityMin, gait.velocityMax,
                      gait.speedRule == SpeedRule::Paper ? "1/s" : "",
                      "speed of states " + std::to_string(s) + " and " + std::to_string(s + learned) + ": " +
                          speedConstantMeaning(gait)});
  }
  return layout;
}

AnglesTable expandAnglesGenome(const RobotModel& model, const GaitParams& gait,
                               std::span<const double> genome) {
  const int legs = model.legCount();
  const int learned = gait.states / 2;
  const std::size_t perState = 2 * legs + 1;
  AnglesTable table;
  table.targets.assign(gait.states, std::vector<double>(2 * legs, 0.0));
  table.k.assign(gait.states, 0.0);
  for (int s = 0; s < learned; ++s) {
    const std::span<const double> genes = genome.subspan(s * perState, perState);
    for (const LegModel& leg : model.legs()) {
      const int l = &leg - model.legs().data();
      for (int j = 0; j < 2; ++j) {
        table.targets[s][2 * l + j] = genes[2 * l + j];
        // Mirrored state: this leg takes its mirror's values.
        table.targets[s + learned][2 * l + j] = genes[2 * leg.mirror + j];
      }
    }
    table.k[s] = table.k[s + learned] = genes[2 * legs];
  }
  return table;
}

JointStateMachine::JointStateMachine(AnglesTable table, double maxSpeed, double controlPeriod,
                                     const GaitParams& gait)
    : m_table(std::move(table)),
      m_maxSpeed(maxSpeed),
      m_period(controlPeriod),
      m_tolerance(gait.arrivalToleranceDeg * std::numbers::pi / 180.0),
      m_timeLimit(gait.stateTimeLimit),
      m_rule(gait.speedRule) {
  const std::size_t joints = m_table.targets.empty() ? 0 : m_table.targets[0].size();
  m_speed.assign(joints, 0.0);
  m_arrived.assign(joints, 0);
}

void JointStateMachine::enterState(int state, double t, std::span<const double> angles) {
  m_state = state;
  m_stateStart = t;
  const std::vector<double>& target = m_table.targets[state];
  const double k = m_table.k[state];
  if (m_rule == SpeedRule::Paper) {
    // Eq. 1 as written: V_ij = k (α_ij − α_i,j−1), k in 1/s; the walk caps it at the motors'
    // maximum speed.
    for (std::size_t i = 0; i < target.size(); ++i) {
      m_speed[i] = k * std::abs(target[i] - angles[i]);
      m_arrived[i] = 0;
    }
    return;
  }
  double longest = 0.0;
  for (std::size_t i = 0; i < target.size(); ++i)
    longest = std::max(longest, std::abs(target[i] - angles[i]));
  // Servo fraction: eq. 1 with k scaled so the longest way runs at k × the maximum speed.
  const double scale = longest > 0.0 ? k * m_maxSpeed / longest : 0.0;
  for (std::size_t i = 0; i < target.size(); ++i) {
    m_speed[i] = scale * std::abs(target[i] - angles[i]);
    m_arrived[i] = 0;
  }
}

void JointStateMachine::control(double t, std::span<const double> angles, std::span<double> velocities) {
  const int states = static_cast<int>(m_table.targets.size());
  if (m_state < 0) enterState(0, t, angles);
  // Pass to the next state when every joint has arrived, or when the state's time is up; at most
  // one pass per call, so a state whose targets are already met still lasts one control period.
  bool allArrived = true;
  const std::vector<double>& target = m_table.targets[m_state];
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (std::abs(target[i] - angles[i]) <= m_tolerance) m_arrived[i] = 1;
    allArrived = allArrived && m_arrived[i];
  }
  if (allArrived || t - m_stateStart >= m_timeLimit - 1e-9) enterState((m_state + 1) % states, t, angles);
  // Drive every joint toward its target at its synchronised speed; arrived joints are held there
  // by the same servo, so the state's k alone sets how briskly the whole robot moves.
  const std::vector<double>& goal = m_table.targets[m_state];
  for (std::size_t i = 0; i < goal.size(); ++i)
    velocities[i] = servoVelocity(goal[i] - angles[i], m_speed[i], m_period);
}

}  // namespace leggen

// Method (a), Angles: a finite-state machine of joint angles (docs/method.md).
//
// Genome, for each learned state s (the first S/2 of the S states) and each leg l: the hip and
// knee angles at the end of state s (rad, within the joint limits), then the state's speed
// constant k_s in [velocity_min, velocity_max]. Gene order: s0.<leg>.hip, s0.<leg>.knee for every
// leg, s0.k, then s1 ... The mirrored states s + S/2 give leg l the values of its mirror leg
// (same pair, other side) in state s, and the same k.
//
// Control: on entering a state, the controller reads the encoders (α_i,j−1) and gives each joint i
// the speed of the paper's eq. 1, V_ij = k (α_ij − α_i,j−1), so all joints arrive together. Under
// the paper's speed rule k is a rate in 1/s (a state lasts about 1/k s); under the servo-fraction
// rule k is scaled so that the joint with the longest way to go runs at k × the motor's maximum
// speed (docs/method.md). Either way the walk caps every speed at the motor's maximum. A joint
// within the arrival tolerance has arrived; the same servo holds it at its target. When every
// joint has arrived, or after the state time limit, the machine passes to the next state.
#pragma once

#include <span>
#include <vector>

#include "leggen/control/gait.h"

namespace leggen {

/// The full table of an Angles genome: per state, the target of every driven joint (leg-major:
/// hip, knee) and the state's k. Mirrored states included.
struct AnglesTable {
  std::vector<std::vector<double>> targets;  ///< [state][2 × leg], rad
  std::vector<double> k;                     ///< [state]
};

GenomeLayout anglesGenomeLayout(const RobotModel& model, const GaitParams& gait);
/// What a state's k means under the gait's speed rule, for the genome layouts' help lines.
std::string speedConstantMeaning(const GaitParams& gait);
/// Expands a genome (checked by the caller) into the table, mirroring the learned half.
AnglesTable expandAnglesGenome(const RobotModel& model, const GaitParams& gait,
                               std::span<const double> genome);

/// A state machine that drives joints to a sequence of targets, synchronised by eq. 1.
/// Shared by Angles (targets from the genome) and Locus (targets from inverse kinematics).
class JointStateMachine final : public GaitController {
 public:
  JointStateMachine(AnglesTable table, double maxSpeed, double controlPeriod, const GaitParams& gait);
  void control(double t, std::span<const double> angles, std::span<double> velocities) override;

  int state() const { return m_state; }

 private:
  void enterState(int state, double t, std::span<const double> angles);

  AnglesTable m_table;
  double m_maxSpeed, m_period, m_tolerance, m_timeLimit;
  SpeedRule m_rule;
  int m_state = -1;
  double m_stateStart = 0.0;
  std::vector<double> m_speed;  // |V_ij| of the current state, rad/s
  std::vector<char> m_arrived;
};

}  // namespace leggen

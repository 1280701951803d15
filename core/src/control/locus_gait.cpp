#include "control/locus_gait.h"

#include "control/leg_geometry.h"
#include "leggen/kinematics/leg_ik.h"
#include "leggen/kinematics/leg_reach.h"

namespace leggen {

GenomeLayout locusGenomeLayout(const RobotModel& model, const GaitParams& gait) {
  LegReach reach = computeLegReach(makeLegGeometry(model));
  for (Eigen::Vector2d* corner : {&reach.p_HMin, &reach.p_HMax})
    for (int i = 0; i < 2; ++i) (*corner)[i] = roundToNanometre((*corner)[i]);
  GenomeLayout layout;
  const int learned = gait.states / 2;
  for (int s = 0; s < learned; ++s) {
    const std::string state = "s" + std::to_string(s);
    const std::string mirrored = std::to_string(s + learned);
    for (const LegModel& leg : model.legs()) {
      const std::string where = " of the endpoint of leg " + leg.name + " at the end of state " +
                                std::to_string(s) + ", relative to the hip";
      layout.push_back({state + "." + leg.name + ".x", reach.p_HMin.x(), reach.p_HMax.x(), "m",
                        "target x (forward)" + where + " (mirrored in state " + mirrored + " by leg " +
                            model.legs()[leg.mirror].name + ")"});
      layout.push_back(
          {state + "." + leg.name + ".y", reach.p_HMin.y(), reach.p_HMax.y(), "m", "target y (up)" + where});
    }
    layout.push_back(
        {state + ".k", gait.velocityMin, gait.velocityMax, gait.speedRule == SpeedRule::Paper ? "1/s" : "",
         "speed of states " + std::to_string(s) + " and " + mirrored + ": " + speedConstantMeaning(gait)});
  }
  return layout;
}

LocusTable expandLocusGenome(const RobotModel& model, const GaitParams& gait,
                             std::span<const double> genome) {
  // The layout is that of Angles with (x, y) for (hip, knee): the same expansion and mirroring.
  AnglesTable expanded = expandAnglesGenome(model, gait, genome);
  return LocusTable{std::move(expanded.targets), std::move(expanded.k)};
}

AnglesTable solveLocusTable(const RobotModel& model, const LocusTable& table,
                            std::vector<std::vector<double>>* residuals) {
  const PlanarLegGeometry geometry = makeLegGeometry(model);
  const int states = static_cast<int>(table.targets.size());
  const int learned = states / 2;
  const int legs = model.legCount();
  AnglesTable angles;
  angles.targets.assign(states, std::vector<double>(2 * legs, 0.0));
  angles.k = table.k;
  if (residuals) residuals->assign(states, std::vector<double>(legs, 0.0));
  // The learned states, each leg warm-started from its previous state's solution.
  std::vector<LegAngles> warm(legs, ikStartPose(geometry));
  for (int s = 0; s < learned; ++s) {
    for (int l = 0; l < legs; ++l) {
      const Eigen::Vector2d p_HTarget(table.targets[s][2 * l], table.targets[s][2 * l + 1]);
      const IkResult ik = solveLegIk(geometry, p_HTarget, warm[l]);
      warm[l] = ik.angles;
      angles.targets[s][2 * l] = ik.angles.hip;
      angles.targets[s][2 * l + 1] = ik.angles.knee;
      if (residuals) (*residuals)[s][l] = ik.residual;
    }
  }
  // The mirrored states: each leg takes its mirror's angles (its targets are the mirror's).
  for (int s = 0; s < learned; ++s) {
    for (const LegModel& leg : model.legs()) {
      const int l = static_cast<int>(&leg - model.legs().data());
      for (int j = 0; j < 2; ++j)
        angles.targets[s + learned][2 * l + j] = angles.targets[s][2 * leg.mirror + j];
      if (residuals) (*residuals)[s + learned][l] = (*residuals)[s][leg.mirror];
    }
  }
  return angles;
}

std::unique_ptr<GaitController> makeLocusController(const RobotModel& model, const Params& params,
                                                    std::span<const double> genome) {
  const LocusTable targets = expandLocusGenome(model, params.gait, genome);
  return std::make_unique<JointStateMachine>(solveLocusTable(model, targets), model.spec().motors.maxSpeed,
                                             params.physics.controlPeriod, params.gait);
}

}  // namespace leggen

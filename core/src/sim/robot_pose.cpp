#include "leggen/sim/robot_pose.h"

#include "sim/ode_world.h"
#include "sim/robot_body.h"

namespace leggen {

std::vector<RobotPart> robotParts(const RobotModel& model) {
  const LegsSpec& legs = model.spec().legs;
  std::vector<RobotPart> parts{{"body", PartKind::Body, -1, model.spec().body.size}};
  for (int l = 0; l < model.legCount(); ++l) {
    const std::string& name = model.legs()[l].name;
    parts.push_back({name + " thigh", PartKind::Thigh, l, legs.thigh.size});
    parts.push_back({name + " shin", PartKind::Shin, l, legs.shin.size});
    if (model.hasPaw()) parts.push_back({name + " paw", PartKind::Paw, l, legs.paw.size});
  }
  return parts;
}

std::vector<PartPose> restPose(const RobotModel& model) {
  // Built by the walk's own code, so the picture and the walk's start can never disagree.
  sim::OdeWorld world(9.81, 1.0, 0.0, 0.01);
  const sim::RobotBodies robot =
      sim::buildRobotBodies(world, model, {0.0, sim::startHeight(model), 0.0}, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  return sim::partPoses(robot);
}

}  // namespace leggen

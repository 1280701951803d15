#include "leggen/sim/start_height.h"

#include "leggen/sim/terrain.h"
#include "sim/ode_world.h"
#include "sim/robot_body.h"

namespace leggen {

// The walk places the robot by this rectangle (src/sim/walk.cpp); the tests check that the
// body starts where walkStartHeight says on every preset world.
double terrainUnderRobot(const Terrain& terrain, const RobotModel& model) {
  const RobotSpec& spec = model.spec();
  const BoxSpec& foot = model.hasPaw() ? spec.legs.paw : spec.legs.shin;
  const double halfX = spec.body.size[0] / 2.0 + foot.size[0];
  const double halfZ = spec.body.size[2] / 2.0 + spec.legs.thigh.size[2] + foot.size[2];
  return terrain.highestOver(-halfX, halfX, -halfZ, halfZ);
}

double terrainUnderRobot(const RobotModel& model, const WorldSpec& world) {
  return isFlat(world) ? 0.0 : terrainUnderRobot(Terrain(world), model);
}

double walkStartHeight(const RobotModel& model, const WorldSpec& world) {
  return sim::startHeight(model) + terrainUnderRobot(model, world);
}

std::vector<PartPose> restPose(const RobotModel& model, const WorldSpec& world) {
  // Built by the walk's own code at the walk's height, as restPose(model) is on the flat ground.
  sim::OdeWorld odeWorld(9.81, 1.0, 0.0, 0.01);
  const sim::RobotBodies robot = sim::buildRobotBodies(
      odeWorld, model, {0.0, walkStartHeight(model, world), 0.0}, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  return sim::partPoses(robot);
}

}  // namespace leggen

#include "leggen/export/robot_tree.h"

#include "sim/robot_body.h"

namespace leggen {
namespace {

ExportLink boxLink(const std::string& name, const BoxSpec& box, const ExportVec& p_LBox, bool foot) {
  // The box's full extents: x stays, our y (height) becomes z, our z (width) becomes y.
  const ExportVec size{box.size[0], box.size[2], box.size[1]};
  const double m = box.mass;
  const ExportVec inertia{m / 12 * (size[1] * size[1] + size[2] * size[2]),
                          m / 12 * (size[0] * size[0] + size[2] * size[2]),
                          m / 12 * (size[0] * size[0] + size[1] * size[1])};
  return {name, size, m, inertia, p_LBox, foot};
}

}  // namespace

std::vector<std::string> exportJointNames(const RobotModel& model) {
  static const char* const kJoints[] = {"hip", "knee", "ankle"};
  std::vector<std::string> names;
  for (const LegModel& leg : model.legs())
    for (int k = 0; k < model.jointsPerLeg(); ++k) names.push_back(leg.name + "_" + kJoints[k]);
  return names;
}

RobotTree robotTree(const RobotModel& model) {
  const RobotSpec& spec = model.spec();
  RobotTree tree;
  tree.name = model.name();
  tree.friction = spec.materials.friction;
  tree.standingHeight = model.standingHeight();
  tree.startHeight = sim::startHeight(model);
  tree.links.push_back(boxLink("base_link", spec.body, {0.0, 0.0, 0.0}, false));
  const ExportVec axis = toExportFrame({0.0, 0.0, 1.0});
  const std::vector<std::string> jointNames = exportJointNames(model);
  const BoxSpec* boxes[] = {&spec.legs.thigh, &spec.legs.shin, &spec.legs.paw};
  const double lengths[] = {model.thighLength(), model.shinLength(), model.pawHeight()};
  const JointLimits limits[] = {model.hipLimits(), model.kneeLimits(), model.ankleLimits()};
  static const char* const kParts[] = {"_thigh", "_shin", "_paw"};
  std::size_t j = 0;
  for (const LegModel& leg : model.legs()) {
    int parent = 0;
    for (int k = 0; k < model.jointsPerLeg(); ++k, ++j) {
      // The hip sits where the leg is attached; each lower joint at the end of the part above.
      const ExportVec p_PJoint = k == 0 ? toExportFrame(leg.p_BHip) : ExportVec{0.0, 0.0, -lengths[k - 1]};
      const bool foot = k == model.jointsPerLeg() - 1;
      tree.links.push_back(boxLink(leg.name + kParts[k], *boxes[k], {0.0, 0.0, -lengths[k] / 2}, foot));
      const int child = static_cast<int>(tree.links.size()) - 1;
      tree.joints.push_back({jointNames[j], parent, child, p_PJoint, axis, limits[k].lo, limits[k].hi,
                             spec.motors.maxTorque, spec.motors.maxSpeed, k == 2});
      parent = child;
    }
  }
  return tree;
}

}  // namespace leggen

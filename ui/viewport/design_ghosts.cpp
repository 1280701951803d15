#include "viewport/design_ghosts.h"

#include <tuple>

#include "leggen/common/error.h"
#include "leggen/robot/robot_design.h"
#include "leggen/robot/robot_model.h"

namespace leggen::ui {

// Away from the robot's own colours (orange body, blue legs) and the ground's grey-green.
QColor smallestDesignTint() { return QColor(0, 175, 145); }
QColor largestDesignTint() { return QColor(215, 40, 150); }

std::vector<GhostRobot> designGhosts(const RobotSpec& spec, const WorldSpec& world) {
  if (!hasDesign(spec)) return {};
  try {
    buildRobotModel(spec, "the robot being designed");  // the design section's rules first
    const auto [smallest, largest] = designExtremes(spec);
    std::vector<GhostRobot> ghosts;
    for (const auto& [design, label, tint] :
         {std::tuple{&smallest, QStringLiteral("smallest design"), smallestDesignTint()},
          std::tuple{&largest, QStringLiteral("largest design"), largestDesignTint()}}) {
      const RobotModel model = buildRobotModel(*design, "the robot being designed");
      ghosts.push_back({label, tint, robotParts(model), restFrame(model, world)});
    }
    return ghosts;
  } catch (const InputError&) {
    return {};
  }
}

}  // namespace leggen::ui

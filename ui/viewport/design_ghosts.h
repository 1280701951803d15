// The span of a co-designed robot in the design preview: its smallest and largest designs
// (leggen/robot/robot_design.h, designExtremes) at rest where the nominal robot stands, drawn as
// tinted translucent ghosts around it, so the designer sees what evolution may choose from.
#pragma once

#include <QColor>
#include <QString>

#include <vector>

#include "leggen/replay/scene_frame.h"
#include "leggen/robot/robot_spec.h"
#include "leggen/sim/world_spec.h"

namespace leggen::ui {

/// One design of the box drawn as a ghost: its parts at rest, its tint and the legend's name.
struct GhostRobot {
  QString label;  ///< "smallest design", "largest design"
  QColor tint;
  std::vector<RobotPart> parts;
  SceneFrame frame;  ///< at rest on the preview's world
};

/// The ghost tints (tests look for them in the picture).
QColor smallestDesignTint();
QColor largestDesignTint();

/// The smallest and largest designs of `spec` at rest on `world`, in that order; none for a fixed
/// robot (no ranges) or one whose design section has problems (the panel names them).
std::vector<GhostRobot> designGhosts(const RobotSpec& spec, const WorldSpec& world);

}  // namespace leggen::ui

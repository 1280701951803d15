// The robot as written in a robot file (docs/robot-file.md): plain data, default member values.
//
// Axes (docs/method.md): x forward (walking direction), y up, z lateral (+z is the robot's right).
// Sizes are full extents in metres, given as x, y, z. Angles in files are degrees (fields named
// *_deg); everything in code is SI and radians. A RobotSpec may be invalid: buildRobotModel()
// (robot_model.h) validates it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace leggen {

using Vec3 = std::array<double, 3>;

/// A rigid box part.
struct BoxSpec {
  Vec3 size{0.05, 0.15, 0.05};  ///< full extents x, y, z, m
  double mass = 0.6;            ///< kg
};

/// A hinge joint's travel.
struct JointSpec {
  std::array<double, 2> limitsDeg{-45.0, 45.0};  ///< [min, max], degrees; 0 = leg straight down
};

/// How the paw is held. Parallel: the ankle is set by direct kinematics so the paw stays parallel
/// to the ground (ankle = −(hip + knee), within the ankle's limits). None: no paw, no ankle; the
/// shin's lower end is the foot.
enum class PawMode { Parallel, None };

struct LegsSpec {
  int count = 4;                               ///< even, 2..8; pairs are numbered front to back
  std::vector<double> attachX{0.175, -0.175};  ///< hip x of each pair in the body frame, m
  double attachY = 0.0;                        ///< hip height relative to the body centre, m
  BoxSpec thigh;
  BoxSpec shin;
  PawMode pawMode = PawMode::Parallel;
  BoxSpec paw{{0.08, 0.05, 0.09}, 0.2};  ///< used only when pawMode is Parallel
  JointSpec hip{{-45.0, 45.0}};
  JointSpec knee{{-90.0, 15.0}};
  JointSpec ankle{{-60.0, 135.0}};  ///< used only when pawMode is Parallel
};

struct MotorSpec {
  double maxTorque = 12.0;  ///< N·m, the angular motor's maximum force (dParamFMax)
  double maxSpeed = 6.0;    ///< rad/s, the fastest a joint may be driven
};

struct MaterialSpec {
  double friction = 1.0;  ///< Coulomb friction coefficient mu between robot and ground
};

/// One dimension the file lets evolution choose.
struct DesignRange {
  std::string dimension;  ///< a key of designDimensions() (robot_design.h), e.g. "legs.thigh.size.y"
  std::array<double, 2> range{0, 0};  ///< [min, max], in the dimension's unit
};

enum class DesignMasses {
  Density,  ///< each part keeps the nominal part's mass per unit volume
  Fixed,    ///< each part keeps its nominal mass
};

struct DesignSpec {
  DesignMasses masses = DesignMasses::Density;
  std::vector<DesignRange> ranges;  ///< empty: a fixed robot (no design genes)
};

struct RobotSpec {
  std::string name = "robot";
  BoxSpec body{{0.45, 0.15, 0.25}, 4.0};
  LegsSpec legs;
  MotorSpec motors;
  MaterialSpec materials;
  /// Co-design ranges (leggen/robot/robot_design.h); none by default.
  DesignSpec design;
};

}  // namespace leggen

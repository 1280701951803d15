// A validated, immutable robot, with the geometry derived from its spec.
//
// Built once from a RobotSpec (buildRobotModel) or a file (loadRobot), then shared read-only by
// every walk, in any thread. Leg numbering: pairs front to back, left before right (left is −z):
// leg 2p is the left leg of pair p, leg 2p+1 the right one, and each is the other's mirror.
#pragma once

#include <string>
#include <vector>

#include "leggen/robot/joint_limits.h"
#include "leggen/robot/robot_spec.h"

namespace leggen {

enum class Side { Left, Right };

struct LegModel {
  std::string name;  ///< e.g. "FL" (front left), "MR" (middle right), "BL"
  int pair;          ///< 0 = front
  Side side;
  int mirror;   ///< index of the leg of the same pair on the other side
  Vec3 p_BHip;  ///< hip position in the body frame, m
};

class RobotModel {
 public:
  const RobotSpec& spec() const { return m_spec; }
  const std::string& name() const { return m_spec.name; }
  const std::vector<LegModel>& legs() const { return m_legs; }
  int legCount() const { return static_cast<int>(m_legs.size()); }
  bool hasPaw() const { return m_spec.legs.pawMode == PawMode::Parallel; }
  /// Joints per leg: 3 with a paw (hip, knee, ankle), 2 without.
  int jointsPerLeg() const { return hasPaw() ? 3 : 2; }
  /// Joints a controller drives per leg (hip and knee; the ankle follows by direct kinematics).
  static constexpr int kDrivenJointsPerLeg = 2;

  const JointLimits& hipLimits() const { return m_hip; }
  const JointLimits& kneeLimits() const { return m_knee; }
  const JointLimits& ankleLimits() const { return m_ankle; }

  /// Thigh length (hip to knee), shin length (knee to ankle or foot) and paw height, m.
  double thighLength() const { return m_spec.legs.thigh.size[1]; }
  double shinLength() const { return m_spec.legs.shin.size[1]; }
  double pawHeight() const { return hasPaw() ? m_spec.legs.paw.size[1] : 0.0; }
  /// Hip to the ground contact point at the rest pose (leg straight down), m.
  double legLength() const { return thighLength() + shinLength() + pawHeight(); }
  /// Height of the body centre above flat ground when standing at the rest pose, m.
  double standingHeight() const { return legLength() - m_spec.legs.attachY; }
  /// Total mass, kg.
  double totalMass() const;

 private:
  friend RobotModel buildRobotModel(const RobotSpec& spec, const std::string& source);
  RobotSpec m_spec;
  std::vector<LegModel> m_legs;
  JointLimits m_hip{}, m_knee{}, m_ankle{};
};

/// Checks `spec` (every field rule of the robot file, then the rules across fields) and derives
/// the model. `source` names where the spec came from (a file path), for messages.
/// @throws InputError listing every problem found.
RobotModel buildRobotModel(const RobotSpec& spec, const std::string& source);

/// Reads a robot file (strictly: see docs/robot-file.md) without checking cross-field rules.
/// @throws InputError naming the file, the field and the problem, for every problem found.
RobotSpec readRobotSpec(const std::string& path);
/// readRobotSpec + buildRobotModel.
RobotModel loadRobot(const std::string& path);
/// Parses a robot from JSON text; `source` is used in messages. @throws InputError.
RobotModel parseRobot(const std::string& text, const std::string& source);

/// The spec as robot-file JSON text (2-space indent, trailing newline).
std::string robotToJsonText(const RobotSpec& spec);
/// Saves through a temporary file and a rename: the old file survives any failure.
void saveRobot(const RobotSpec& spec, const std::string& path);

}  // namespace leggen

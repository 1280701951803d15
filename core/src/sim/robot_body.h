// The robot built in an OdeWorld: bodies, box geoms and hinge joints with motors and limits.
#pragma once

#include <ode/ode.h>

#include <array>
#include <vector>

#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"
#include "leggen/sim/robot_pose.h"
#include "sim/ode_world.h"

namespace leggen::sim {

struct LegBodies {
  dBodyID thigh, shin, paw;   ///< paw is null without a paw
  dJointID hip, knee, ankle;  ///< the hinges (angles, stops); ankle is null without a paw
  /// What drives each hinge: the hinge itself (JointMotor::Hinge) or its angular motor
  /// (JointMotor::AMotor). Set their speeds with setMotorSpeed.
  dJointID hipMotor, kneeMotor, ankleMotor;
  dGeomID foot;           ///< the endpoint's geom (paw, or shin without a paw)
  double footHalfHeight;  ///< half the endpoint box's y size, m
};

/// The robot's ODE objects. Owned by the OdeWorld it was built in (destroyed with it).
struct RobotBodies {
  dBodyID body;
  std::vector<LegBodies> legs;
  std::vector<dBodyID> all;    ///< every body, the trunk first
  std::vector<dGeomID> geoms;  ///< every geom (collided with the ground)
  std::vector<int> geomLeg;    ///< per geom: leg whose endpoint it is, or −1
};

/// Builds `model` at its rest pose (every joint at 0, legs straight down) with the body centre at
/// p_WB and orientation R_WB (row-major 3×3). Hinges turn about the body's z axis; a positive
/// angle swings the distal part forward (counter-clockwise about +z). Motors (`motor` says which
/// kind): maximum torque from the model, zero target velocity.
RobotBodies buildRobotBodies(OdeWorld& world, const RobotModel& model, const std::array<double, 3>& p_WB,
                             const std::array<double, 9>& R_WB, JointMotor motor = JointMotor::Hinge);

/// Sets the target speed (rad/s) of a joint's motor, a hinge or an angular motor.
inline void setMotorSpeed(dJointID motor, double speed) {
  if (dJointGetType(motor) == dJointTypeAMotor)
    dJointSetAMotorParam(motor, dParamVel, speed);
  else
    dJointSetHingeParam(motor, dParamVel, speed);
}

/// Gap between the feet and the ground at the start of a walk, m.
constexpr double kStartClearance = 0.001;
/// Body-centre height at the start of a walk on its feet (rest pose, kStartClearance up), m.
inline double startHeight(const RobotModel& model) { return model.standingHeight() + kStartClearance; }

/// Every body's pose, in RobotBodies::all order (= robotParts order).
std::vector<PartPose> partPoses(const RobotBodies& robot);
/// The same into `out` (sized to the bodies), without allocating.
void readPartPoses(const RobotBodies& robot, std::vector<PartPose>& out);

}  // namespace leggen::sim

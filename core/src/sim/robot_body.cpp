#include "sim/robot_body.h"

namespace leggen::sim {
namespace {

using V3 = std::array<double, 3>;
using M3 = std::array<double, 9>;

V3 rotate(const M3& R, const V3& v) {
  return {R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
          R[6] * v[0] + R[7] * v[1] + R[8] * v[2]};
}

// Places body-frame points and directions in the world.
struct Placement {
  V3 p_WB;
  M3 R_WB;
  V3 point(const V3& p_B) const {
    const V3 r = rotate(R_WB, p_B);
    return {p_WB[0] + r[0], p_WB[1] + r[1], p_WB[2] + r[2]};
  }
};

dBodyID makeBox(OdeWorld& world, const Placement& at, const V3& p_BCentre, const BoxSpec& box,
                RobotBodies& out) {
  dBodyID b = dBodyCreate(world.id());
  dMass m;
  dMassSetBoxTotal(&m, box.mass, box.size[0], box.size[1], box.size[2]);
  dBodySetMass(b, &m);
  const V3 p = at.point(p_BCentre);
  dBodySetPosition(b, p[0], p[1], p[2]);
  const M3& R = at.R_WB;
  const dMatrix3 rotation = {R[0], R[1], R[2], 0, R[3], R[4], R[5], 0, R[6], R[7], R[8], 0};
  dBodySetRotation(b, rotation);
  out.all.push_back(b);
  out.geoms.push_back(world.addBox(b, box.size));
  out.geomLeg.push_back(-1);
  return b;
}

// A hinge with its stops, and its motor: the hinge's own, or an angular motor about the same axis
// (returned in `motor`).
dJointID makeHinge(OdeWorld& world, const Placement& at, dBodyID parent, dBodyID child, const V3& p_BAnchor,
                   const JointLimits& limits, double maxTorque, JointMotor kind, dJointID& motor) {
  dJointID j = dJointCreateHinge(world.id(), nullptr);
  // Attached (child, parent): ODE measures the angle of the first body relative to the second,
  // so a positive angle is the child turning counter-clockwise about +z: the foot swings forward.
  dJointAttach(j, child, parent);
  const V3 anchor = at.point(p_BAnchor);
  dJointSetHingeAnchor(j, anchor[0], anchor[1], anchor[2]);
  const V3 axis = rotate(at.R_WB, {0.0, 0.0, 1.0});
  dJointSetHingeAxis(j, axis[0], axis[1], axis[2]);
  // Stops first high then low is ODE's advice when narrowing from the default (±inf).
  dJointSetHingeParam(j, dParamHiStop, limits.hi);
  dJointSetHingeParam(j, dParamLoStop, limits.lo);
  if (kind == JointMotor::Hinge) {
    dJointSetHingeParam(j, dParamFMax, maxTorque);
    dJointSetHingeParam(j, dParamVel, 0.0);
    motor = j;
    return j;
  }
  // The same bodies in the same order, so the motor's speed is the hinge angle's rate; its one
  // axis fixed in the first body (rel 1), as the hinge's axis is.
  motor = dJointCreateAMotor(world.id(), nullptr);
  dJointAttach(motor, child, parent);
  dJointSetAMotorMode(motor, dAMotorUser);
  dJointSetAMotorNumAxes(motor, 1);
  dJointSetAMotorAxis(motor, 0, 1, axis[0], axis[1], axis[2]);
  dJointSetAMotorParam(motor, dParamFMax, maxTorque);
  dJointSetAMotorParam(motor, dParamVel, 0.0);
  return j;
}

}  // namespace

RobotBodies buildRobotBodies(OdeWorld& world, const RobotModel& model, const V3& p_WB, const M3& R_WB,
                             JointMotor motor) {
  const RobotSpec& spec = model.spec();
  const LegsSpec& legs = spec.legs;
  const Placement at{p_WB, R_WB};
  const double torque = spec.motors.maxTorque;
  RobotBodies out;
  out.body = makeBox(world, at, {0.0, 0.0, 0.0}, spec.body, out);
  for (const LegModel& leg : model.legs()) {
    const V3 hip = leg.p_BHip;
    const V3 knee{hip[0], hip[1] - model.thighLength(), hip[2]};
    const V3 ankle{hip[0], knee[1] - model.shinLength(), hip[2]};
    LegBodies lb{};
    lb.thigh = makeBox(world, at, {hip[0], hip[1] - model.thighLength() / 2, hip[2]}, legs.thigh, out);
    lb.shin = makeBox(world, at, {hip[0], knee[1] - model.shinLength() / 2, hip[2]}, legs.shin, out);
    lb.hip = makeHinge(world, at, out.body, lb.thigh, hip, model.hipLimits(), torque, motor, lb.hipMotor);
    lb.knee = makeHinge(world, at, lb.thigh, lb.shin, knee, model.kneeLimits(), torque, motor, lb.kneeMotor);
    if (model.hasPaw()) {
      lb.paw = makeBox(world, at, {hip[0], ankle[1] - model.pawHeight() / 2, hip[2]}, legs.paw, out);
      lb.ankle =
          makeHinge(world, at, lb.shin, lb.paw, ankle, model.ankleLimits(), torque, motor, lb.ankleMotor);
    }
    lb.foot = out.geoms.back();
    lb.footHalfHeight = (model.hasPaw() ? legs.paw.size[1] : legs.shin.size[1]) / 2.0;
    out.geomLeg.back() = static_cast<int>(out.legs.size());
    out.legs.push_back(lb);
  }
  return out;
}

void readPartPoses(const RobotBodies& robot, std::vector<PartPose>& out) {
  out.resize(robot.all.size());
  for (std::size_t i = 0; i < robot.all.size(); ++i) {
    const dReal* p = dBodyGetPosition(robot.all[i]);
    const dReal* q = dBodyGetQuaternion(robot.all[i]);
    out[i] = {{p[0], p[1], p[2]}, {q[0], q[1], q[2], q[3]}};
  }
}

std::vector<PartPose> partPoses(const RobotBodies& robot) {
  std::vector<PartPose> out;
  readPartPoses(robot, out);
  return out;
}

}  // namespace leggen::sim

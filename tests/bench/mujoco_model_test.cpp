// The MuJoCo yardstick's model (bench/mujoco) is the robot our ODE walk simulates: it compiles,
// has one body, joint and actuator per part and hinge, the spec's mass, the project's sign
// convention, and stands at its standing height.
#include <gtest/gtest.h>

#include <cmath>

#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"
#include "mujoco_walk.h"
#include "test_support.h"

namespace leggen::mujoco_bench {
namespace {

struct Counts {
  const char* robot;
  int bodies;     // MuJoCo's, with the world body
  int joints;     // the free joint of the trunk and one hinge per joint
  int actuators;  // one per hinge
};

// Counted by hand from the robot files: hexa_l3j 6 legs × (thigh, shin, paw), hexa_l2j 6 × (thigh,
// shin), tetra_l3j 4 × 3, tetra_l2j 4 × 2; plus the trunk (and the world body).
const Counts kCounts[] = {
    {"hexa_l3j", 1 + 1 + 18, 1 + 18, 18},
    {"hexa_l2j", 1 + 1 + 12, 1 + 12, 12},
    {"tetra_l3j", 1 + 1 + 12, 1 + 12, 12},
    {"tetra_l2j", 1 + 1 + 8, 1 + 8, 8},
};

class MujocoModelTest : public ::testing::TestWithParam<Counts> {};

RobotModel robot(const char* name) {
  return loadRobot(testing::repoPath(std::string("robots/") + name + ".json"));
}

TEST_P(MujocoModelTest, CompilesWithEveryPartJointAndMotor) {
  const RobotModel m = robot(GetParam().robot);
  const MujocoRobot r(m, defaultParams(), MujocoSettings{});
  EXPECT_EQ(r.model()->nbody, GetParam().bodies);
  EXPECT_EQ(r.model()->njnt, GetParam().joints);
  EXPECT_EQ(r.model()->nu, GetParam().actuators);
  EXPECT_EQ(r.model()->ngeom, GetParam().bodies);  // one box per part, and the ground plane
  EXPECT_EQ(r.jointCount(), m.legCount() * m.jointsPerLeg());
  EXPECT_NEAR(mj_getTotalmass(r.model()), m.totalMass(), 1e-9);
  EXPECT_EQ(r.model()->opt.timestep, 0.01);
  EXPECT_EQ(r.model()->opt.gravity[1], -9.81);
  // The hip's travel, from the file's degrees.
  const int hip = mj_name2id(r.model(), mjOBJ_JOINT, (m.legs()[0].name + "_hip").c_str());
  ASSERT_GE(hip, 0);
  EXPECT_NEAR(r.model()->jnt_range[2 * hip], m.hipLimits().lo, 1e-12);
  EXPECT_NEAR(r.model()->jnt_range[2 * hip + 1], m.hipLimits().hi, 1e-12);
}

// The project's convention (walk_test.cpp): a positive hip angle swings the foot forward (+x).
// With every other joint at 0 the endpoint's lower face is the leg length below the hip, turned
// by the hip angle.
TEST_P(MujocoModelTest, PositiveHipAngleSwingsTheFootForward) {
  const RobotModel m = robot(GetParam().robot);
  MujocoRobot r(m, defaultParams(), MujocoSettings{});
  const int hip = mj_name2id(r.model(), mjOBJ_JOINT, (m.legs()[0].name + "_hip").c_str());
  r.data()->qpos[r.model()->jnt_qposadr[hip]] = 0.3;
  mj_forward(r.model(), r.data());
  EXPECT_NEAR(r.jointAngle(0), 0.3, 1e-12);
  const auto foot = r.footPoint(0);
  const double hipX = r.bodyPosition()[0] + m.legs()[0].p_BHip[0];
  EXPECT_NEAR(foot[0] - hipX, m.legLength() * std::sin(0.3), 1e-9);
}

// With every joint commanded to stand still the robot stands on straight legs: the trunk settles
// at the standing height less the contacts' compliance, every endpoint touches, no drift.
// MuJoCo's default contact (solref 0.02 s, damping ratio 1; solimp 0.9, 0.95, 0.001 m) gives a
// reference stiffness k = 1 / (dmax² τ² ζ²) = 1 / (0.95² × 0.02²) = 2770 s⁻²; a resting contact
// settles where k × depth balances the share (1 − d) / d of gravity that its impedance d leaves
// unresisted: depth ≈ (1 − d) / d × g / k, between 0.19 mm (d = 0.95) and 0.39 mm (d = 0.9).
// The 1 mm start clearance is gone, so the trunk ends 0.1–0.5 mm below the standing height.
TEST_P(MujocoModelTest, StandsAtItsStandingHeight) {
  const RobotModel m = robot(GetParam().robot);
  MujocoRobot r(m, defaultParams(), MujocoSettings{});
  EXPECT_NEAR(r.bodyPosition()[1], m.standingHeight() + 0.001, 1e-12);  // the walk's start
  for (int s = 0; s < 500; ++s) r.step();                               // 5 s, all targets 0
  const double sink = m.standingHeight() - r.bodyPosition()[1];
  EXPECT_GT(sink, 0.1e-3);
  EXPECT_LT(sink, 0.5e-3);
  for (int l = 0; l < m.legCount(); ++l) EXPECT_TRUE(r.footTouches(l)) << "leg " << l;
  EXPECT_LT(std::abs(r.bodyPosition()[0]), 1e-3);
  EXPECT_LT(std::abs(r.bodyPosition()[2]), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(PaperRobots, MujocoModelTest, ::testing::ValuesIn(kCounts),
                         [](const ::testing::TestParamInfo<Counts>& info) {
                           return std::string(info.param.robot);
                         });

}  // namespace
}  // namespace leggen::mujoco_bench

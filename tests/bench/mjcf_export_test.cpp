// The MJCF export read by MuJoCo 2.2: it compiles for every robot with the robot's mass, one
// hinge and servo per joint with its range; the feet sit where the legs' closed-form kinematics
// put them; it stands at the standing height; and (export_cross_check.h) a champion's joint
// trajectory, replayed open-loop with the body held in the air, moves the feet along our paths.
#include <gtest/gtest.h>

#include <cmath>

#include "export_cross_check.h"
#include "leggen/export/robot_export.h"
#include "leggen/export/robot_tree.h"
#include "leggen/replay/replay_source.h"
#include "leggen/robot/robot_model.h"
#include "mjcf_model.h"
#include "test_support.h"

namespace leggen::mujoco_bench {
namespace {

class MjcfExportTest : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    robot = std::make_unique<RobotModel>(testing::paperRobot(GetParam()));
    model = compileMjcf(robotExportText(*robot, RobotFormat::Mjcf, {}));
    data = mj_makeData(model);
  }
  void TearDown() override {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
  std::unique_ptr<RobotModel> robot;
  mjModel* model = nullptr;
  mjData* data = nullptr;
};

TEST_P(MjcfExportTest, CompilesWithTheRobotsMassJointsAndServos) {
  const int joints = robot->legCount() * robot->jointsPerLeg();
  EXPECT_EQ(model->nbody, 2 + joints);  // the world, base_link, one per part
  EXPECT_EQ(model->njnt, 1 + joints);   // the free joint and the hinges
  EXPECT_EQ(model->nu, joints);
  EXPECT_NEAR(mj_getTotalmass(model), robot->totalMass(), 1e-12);
  EXPECT_EQ(model->opt.gravity[2], -9.81);
  for (const ExportJoint& joint : robotTree(*robot).joints) {
    const int j = mj_name2id(model, mjOBJ_JOINT, joint.name.c_str());
    ASSERT_GE(j, 0) << joint.name;
    EXPECT_EQ(model->jnt_range[2 * j], joint.lower);
    EXPECT_EQ(model->jnt_range[2 * j + 1], joint.upper);
    const int a = mj_name2id(model, mjOBJ_ACTUATOR, joint.name.c_str());
    ASSERT_GE(a, 0) << joint.name;
    EXPECT_EQ(model->actuator_forcerange[2 * a + 1], robot->spec().motors.maxTorque);
  }
}

// Hip a, knee b, ankle c: the foot's lower face, in the sagittal plane below the hip, is
// thigh (sin a, −cos a) + shin (sin(a+b), −cos(a+b)) + paw (sin(a+b+c), −cos(a+b+c)) (x, z).
TEST_P(MjcfExportTest, TheFeetAreWhereTheLegsKinematicsPutThem) {
  const double a = 0.3, b = -0.7, c = 0.25;
  const std::string leg = robot->legs()[0].name;
  const double angles[] = {a, b, c};
  const char* const kJoints[] = {"_hip", "_knee", "_ankle"};
  for (int k = 0; k < robot->jointsPerLeg(); ++k)
    data->qpos[model->jnt_qposadr[mj_name2id(model, mjOBJ_JOINT, (leg + kJoints[k]).c_str())]] = angles[k];
  mj_kinematics(model, data);
  const std::string footName = leg + (robot->hasPaw() ? "_paw" : "_shin");
  const int foot = mj_name2id(model, mjOBJ_GEOM, footName.c_str());
  const mjtNum* p = data->geom_xpos + 3 * foot;
  const mjtNum* R = data->geom_xmat + 9 * foot;
  const double half = (robot->hasPaw() ? robot->pawHeight() : robot->shinLength()) / 2;
  const double lower[] = {p[0] - R[2] * half, p[1] - R[5] * half, p[2] - R[8] * half};
  const double thigh = robot->thighLength(), shin = robot->shinLength(), paw = robot->pawHeight();
  const double x =
      thigh * std::sin(a) + shin * std::sin(a + b) + (robot->hasPaw() ? paw * std::sin(a + b + c) : 0);
  const double z =
      -thigh * std::cos(a) - shin * std::cos(a + b) - (robot->hasPaw() ? paw * std::cos(a + b + c) : 0);
  const Vec3 hip = robot->legs()[0].p_BHip;  // ours: x forward, y up, z right
  const double start = robot->standingHeight() + 0.001;
  EXPECT_NEAR(lower[0], hip[0] + x, 1e-12);
  EXPECT_NEAR(lower[1], -hip[2], 1e-12);
  EXPECT_NEAR(lower[2], start + hip[1] + z, 1e-12);
}

TEST_P(MjcfExportTest, StandsAtTheStandingHeightAndStaysThereHoldingItsJoints) {
  mj_kinematics(model, data);
  const int base = mj_name2id(model, mjOBJ_BODY, "base_link");
  // Placed 1 mm above its feet's reach, it settles onto MuJoCo's soft contacts within a millimetre.
  EXPECT_NEAR(data->xpos[3 * base + 2], robot->standingHeight() + 0.001, 1e-12);
  for (int i = 0; i < 2000; ++i) mj_step(model, data);  // 2 s, every servo holding 0
  EXPECT_NEAR(data->xpos[3 * base + 2], robot->standingHeight(), 1e-3);
  EXPECT_NEAR(data->xpos[3 * base + 0], 0.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(PaperRobots, MjcfExportTest, ::testing::ValuesIn(testing::kPaperRobots));

// An evolved champion (a TetraL3J Angles run of docs/results) for 10 s. Set in MuJoCo, our
// walk's poses put the feet within ODE's own joint give of ours; replayed through the servos in
// the air, the feet follow our paths to within a tenth of how far they move.
TEST(MjcfCrossCheckTest, AChampionsTrajectoryMovesTheFeetAlongOurPaths) {
  ReplayRequest champion =
      championReplay(testing::repoPath("docs/results/tetra_l3j_angles_seed1/ga/champion.json"));
  champion.setup.params.walk.time = 10.0;
  const RobotModel robot = buildRobotModel(champion.setup.robot, champion.setup.robotSource);
  const ExportCrossCheck c = crossCheckExport(robot, champion.setup.params, champion.setup.method,
                                              champion.setup.pattern, champion.genes, {});
  EXPECT_NEAR(c.massMujoco, c.massOurs, 1e-12);
  EXPECT_EQ(c.maxRangeDifference, 0.0);
  EXPECT_NEAR(c.standingHeightMujoco, c.standingHeightOurs, 1e-12);
  EXPECT_EQ(c.kinematics.samples, 1000 * 4);  // 10 s at 100 samples per second, 4 feet
  // ODE's joints are soft constraints (2e6 N/m): under the walk's loads a part strays from where
  // its joint angles put it by a little (measured about 0.4 mm RMS); a wrong axis, sign or offset
  // would put feet centimetres off.
  EXPECT_LT(c.kinematicsInAir.rms, 2e-3);
  EXPECT_LT(c.kinematics.rms, 2e-3);
  EXPECT_GT(c.inAirExcursion, 0.02);  // the feet do swing
  EXPECT_LT(c.inAir.rms, 0.1 * c.inAirExcursion);
  EXPECT_NEAR(c.walkTime, 10.0, 1e-9);
}

}  // namespace
}  // namespace leggen::mujoco_bench

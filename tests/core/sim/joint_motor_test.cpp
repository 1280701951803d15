// What drives a joint (physics.joint_motor): the hinge's own motor, or a separate angular motor.
// Walks with the body held in the air and a scripted controller: the front-left knee is driven
// into its upper stop (15°) at full speed, held there, then asked to leave it slowly.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "leggen/common/rng.h"
#include "leggen/control/genome_file.h"
#include "leggen/robot/params.h"
#include "leggen/sim/walk.h"
#include "test_support.h"

namespace leggen {
namespace {

constexpr double kLeave = 0.30;       // s: from here the knee is asked to turn back
constexpr double kLeaveSpeed = -0.5;  // rad/s

// Every joint still but the front-left knee: +6 rad/s (its motor's top speed) until kLeave, then
// kLeaveSpeed.
class KneeIntoItsStop : public GaitController {
 public:
  void control(double t, std::span<const double>, std::span<double> velocities) override {
    for (double& v : velocities) v = 0.0;
    velocities[1] = t < kLeave - 1e-9 ? 6.0 : kLeaveSpeed;
  }
};

struct KneeTrace {
  std::vector<double> time, angle;
  double speedAfter(double t) const {  // over the control period that starts at t
    for (std::size_t i = 0; i + 1 < time.size(); ++i)
      if (std::abs(time[i] - t) < 1e-9) return (angle[i + 1] - angle[i]) / (time[i + 1] - time[i]);
    ADD_FAILURE() << "no sample at " << t;
    return 0.0;
  }
};

KneeTrace walkKnee(JointMotor motor) {
  const RobotModel robot = testing::paperRobot("tetra_l2j");
  Params params = defaultParams();
  params.walk.time = 0.5;
  params.physics.jointMotor = motor;
  KneeTrace trace;
  WalkOptions options;
  options.holdBodyInAir = true;
  options.onSample = [&](const WalkSample& s) {
    trace.time.push_back(s.time);
    trace.angle.push_back(s.joints[1]);
  };
  KneeIntoItsStop controller;
  runWalk(robot, params, controller, options);
  return trace;
}

TEST(JointMotorTest, EitherMotorTurnsTheJointAtTheCommandedSpeedAndHoldsItAtItsStop) {
  for (const JointMotor motor : {JointMotor::Hinge, JointMotor::AMotor}) {
    const KneeTrace knee = walkKnee(motor);
    // 6 rad/s from 0: 0.06 rad a control period, the same sign as the angle (the foot forward).
    EXPECT_NEAR(knee.speedAfter(0.01), 6.0, 0.05) << static_cast<int>(motor);
    // 15° = 0.2618 rad is reached within 0.05 s and held (ODE's stops give a little).
    EXPECT_NEAR(knee.angle[25], 15 * M_PI / 180, 0.02) << static_cast<int>(motor);
  }
}

// The flaw the angular motor removes: ODE gives a hinge's motor its full torque for a step when
// the joint rests beyond its stop and is commanded away, so the light shin flies off the stop far
// faster than the motor may turn (6 rad/s). The angular motor is solved in that step as in any
// other: the knee leaves at the speed asked.
TEST(JointMotorTest, OnlyTheAngularMotorLeavesAStopAtTheSpeedAsked) {
  const KneeTrace hinge = walkKnee(JointMotor::Hinge);
  EXPECT_LT(hinge.speedAfter(kLeave), -6.0 * 2);  // measured: tens of rad/s
  const KneeTrace amotor = walkKnee(JointMotor::AMotor);
  EXPECT_NEAR(amotor.speedAfter(kLeave), kLeaveSpeed, 0.05);
  EXPECT_NEAR(amotor.speedAfter(kLeave + 0.05), kLeaveSpeed, 0.05);
}

TEST(JointMotorTest, AWalkWithAngularMotorsIsBitIdenticalWhenRepeated) {
  const RobotModel robot = testing::paperRobot("hexa_l3j");
  Params params = defaultParams();
  params.walk.time = 3.0;
  params.physics.jointMotor = JointMotor::AMotor;
  Rng rng(5);
  const std::vector<double> genome =
      randomGenome(genomeLayout(GaitMethod::Ellipse, GaitPattern::Trot, robot, params), rng);
  const WalkResult a = runWalk(robot, params, GaitMethod::Ellipse, GaitPattern::Trot, genome);
  const WalkResult b = runWalk(robot, params, GaitMethod::Ellipse, GaitPattern::Trot, genome);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.instability, b.instability);
  EXPECT_EQ(a.contacts, b.contacts);
  params.physics.jointMotor = JointMotor::Hinge;
  EXPECT_NE(runWalk(robot, params, GaitMethod::Ellipse, GaitPattern::Trot, genome).distance, a.distance);
}

TEST(JointMotorTest, TheParameterReadsHingeOrAmotor) {
  EXPECT_EQ(defaultParams().physics.jointMotor, JointMotor::Hinge);
  Params p = defaultParams();
  applyOverride(p, "physics.joint_motor=amotor");
  EXPECT_EQ(p.physics.jointMotor, JointMotor::AMotor);
  EXPECT_NE(testing::inputErrorOf([&] { applyOverride(p, "physics.joint_motor=servo"); }).find("hinge"),
            std::string::npos);
}

}  // namespace
}  // namespace leggen

#include "leggen/kinematics/planar_leg.h"

#include "core/kinematics/kinematics_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace leggen {
namespace {

using test::kDeg;
using test::KinTol;
using test::limitsDeg;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void expectNear(const Eigen::Vector2d& actual, double x, double y, double tol) {
  EXPECT_NEAR(actual.x(), x, tol) << "actual (" << actual.x() << ", " << actual.y() << ")";
  EXPECT_NEAR(actual.y(), y, tol) << "actual (" << actual.x() << ", " << actual.y() << ")";
}

// l1 = 0.2 m, l2 = 0.1 m, wide limits.
PlanarLegGeometry handLeg() {
  return test::twoJointLeg(0.2, 0.1, limitsDeg(-180, 180), limitsDeg(-180, 180));
}

TEST(PlanarLegTest, RestPoseHangsStraightDown) {
  const PlanarLegPose pose = computeLegPose(handLeg(), {0.0, 0.0, 0.0});
  expectNear(pose.p_HKnee, 0.0, -0.2, KinTol::kHandComputed);
  expectNear(pose.p_HAnkle, 0.0, -0.3, KinTol::kHandComputed);
  expectNear(pose.p_HFoot, 0.0, -0.3, KinTol::kHandComputed);
}

// q1 = 90°: the thigh points forward, knee at (l1, 0); with q2 = 0 the foot at (l1 + l2, 0).
TEST(PlanarLegTest, HipNinetyDegreesPointsForward) {
  const PlanarLegPose pose = computeLegPose(handLeg(), {90 * kDeg, 0.0, 0.0});
  expectNear(pose.p_HKnee, 0.2, 0.0, KinTol::kHandComputed);
  expectNear(pose.p_HFoot, 0.3, 0.0, KinTol::kHandComputed);
}

// q1 = −90°, q2 = 90°: thigh backwards (knee at (−l1, 0)), shin straight down again.
TEST(PlanarLegTest, HipBackKneeForward) {
  const PlanarLegPose pose = computeLegPose(handLeg(), {-90 * kDeg, 90 * kDeg, 0.0});
  expectNear(pose.p_HKnee, -0.2, 0.0, KinTol::kHandComputed);
  expectNear(pose.p_HFoot, -0.2, -0.1, KinTol::kHandComputed);
}

// q1 = 30°, q2 = −60°: knee = 0.2 (sin 30°, −cos 30°) = (0.1, −0.17320508075688773); the shin is
// at −30° from straight down: + 0.1 (−0.5, −0.8660254037844386) → (0.05, −0.2598076211353316).
TEST(PlanarLegTest, ThirtyMinusSixty) {
  const PlanarLegPose pose = computeLegPose(handLeg(), {30 * kDeg, -60 * kDeg, 0.0});
  expectNear(pose.p_HKnee, 0.1, -0.17320508075688773, KinTol::kHandComputed);
  expectNear(pose.p_HAnkle, 0.05, -0.2598076211353316, KinTol::kHandComputed);
  expectNear(pose.p_HFoot, 0.05, -0.2598076211353316, KinTol::kHandComputed);
}

// The same pose with a 0.04 m paw. Ankle limits ±60°: q3 = +30° keeps the paw level, so the foot
// is 0.04 m straight below the ankle: (0.05, −0.2998076211353316).
TEST(PlanarLegTest, LevelPawHangsStraightBelowAnkle) {
  PlanarLegGeometry g = handLeg();
  g.paw = PawGeometry{0.04, limitsDeg(-60, 60)};
  EXPECT_NEAR(computeLevelPawAnkle(g, 30 * kDeg, -60 * kDeg), 30 * kDeg, 1e-15);
  const LegAngles angles = makeLegAngles(g, 30 * kDeg, -60 * kDeg);
  EXPECT_NEAR(angles.hip + angles.knee + angles.ankle, 0.0, 1e-15);
  const PlanarLegPose pose = computeLegPose(g, angles);
  expectNear(pose.p_HAnkle, 0.05, -0.2598076211353316, KinTol::kHandComputed);
  expectNear(pose.p_HFoot, 0.05, -0.2998076211353316, KinTol::kHandComputed);
  expectNear(computeFootPosition(g, 30 * kDeg, -60 * kDeg), 0.05, -0.2998076211353316, KinTol::kHandComputed);
}

// Ankle limits −60°…20°: the level-paw ankle (30°) is clamped to 20°, so the paw is at
// −30° + 20° = −10°: foot = ankle + 0.04 (sin −10°, −cos −10°)
//                         = (0.05 − 0.0069459271, −0.2598076211 − 0.0393923101)
//                         = (0.04305407289332279, −0.29919993125581995).
TEST(PlanarLegTest, ClampedAnkleTiltsPaw) {
  PlanarLegGeometry g = handLeg();
  g.paw = PawGeometry{0.04, limitsDeg(-60, 20)};
  EXPECT_NEAR(computeLevelPawAnkle(g, 30 * kDeg, -60 * kDeg), 20 * kDeg, 1e-15);
  const PlanarLegPose pose = computeLegPose(g, makeLegAngles(g, 30 * kDeg, -60 * kDeg));
  expectNear(pose.p_HFoot, 0.04305407289332279, -0.29919993125581995, KinTol::kHandComputed);
  expectNear(computeFootPosition(g, 30 * kDeg, -60 * kDeg), 0.04305407289332279, -0.29919993125581995,
             KinTol::kHandComputed);
}

TEST(PlanarLegTest, LevelPawAnkleClampsToBothLimitsAndIsZeroWithoutPaw) {
  const PlanarLegGeometry g3 = test::dogLeg3J();  // ankle −60°…135°
  EXPECT_NEAR(computeLevelPawAnkle(g3, 40 * kDeg, 30 * kDeg), -60 * kDeg, 1e-15);
  EXPECT_NEAR(computeLevelPawAnkle(g3, -45 * kDeg, -100 * kDeg), 135 * kDeg, 1e-15);
  EXPECT_NEAR(computeLevelPawAnkle(g3, -10 * kDeg, -20 * kDeg), 30 * kDeg, 1e-15);
  EXPECT_EQ(computeLevelPawAnkle(test::dogLeg2J(), 0.3, -0.5), 0.0);
  EXPECT_EQ(makeLegAngles(test::dogLeg2J(), 0.3, -0.5).ankle, 0.0);
}

TEST(PlanarLegTest, FootPositionMatchesIndependentFormulaAndPose) {
  for (const PlanarLegGeometry& g : test::variedLegs()) {
    for (double a = -3.0; a <= 3.0; a += 0.37) {
      for (double b = -3.0; b <= 3.0; b += 0.41) {
        const Eigen::Vector2d reference = test::referenceFoot(g, a, b);
        EXPECT_LT((computeFootPosition(g, a, b) - reference).norm(), 1e-15);
        EXPECT_LT((computeLegPose(g, makeLegAngles(g, a, b)).p_HFoot - reference).norm(), 1e-15);
      }
    }
  }
}

// The analytic Jacobian against central differences (step 1e-6 rad: error ~1e-12 m/rad), away
// from the ankle's switch lines where the foot position has a kink.
TEST(PlanarLegTest, JacobianMatchesFiniteDifferences) {
  const double step = 1e-6;
  for (const PlanarLegGeometry& g : test::variedLegs()) {
    for (double a = -2.9; a <= 3.0; a += 0.53) {
      for (double b = -2.9; b <= 3.0; b += 0.47) {
        if (g.paw) {
          const double level = -(a + b);
          const double lo = g.paw->ankleLimits.lo, hi = g.paw->ankleLimits.hi;
          if (std::abs(level - lo) < 1e-3 || std::abs(level - hi) < 1e-3) continue;
        }
        const Eigen::Matrix2d J = computeFootJacobian(g, a, b);
        const Eigen::Vector2d dHip =
            (test::referenceFoot(g, a + step, b) - test::referenceFoot(g, a - step, b)) / (2 * step);
        const Eigen::Vector2d dKnee =
            (test::referenceFoot(g, a, b + step) - test::referenceFoot(g, a, b - step)) / (2 * step);
        EXPECT_LT((J.col(0) - dHip).norm(), 1e-8) << "hip " << a << " knee " << b;
        EXPECT_LT((J.col(1) - dKnee).norm(), 1e-8) << "hip " << a << " knee " << b;
      }
    }
  }
}

TEST(PlanarLegTest, ClampToLimitsClampsAndReplacesNonFinite) {
  const PlanarLegGeometry g = test::dogLeg3J();  // hip ±45°, knee −90°…15°, ankle −60°…135°
  const LegAngles clamped = clampToLimits(g, {2.0, -3.0, 4.0});
  EXPECT_DOUBLE_EQ(clamped.hip, 45 * kDeg);
  EXPECT_DOUBLE_EQ(clamped.knee, -90 * kDeg);
  EXPECT_DOUBLE_EQ(clamped.ankle, 135 * kDeg);
  const LegAngles fromNaN = clampToLimits(g, {kNaN, std::numeric_limits<double>::infinity(), kNaN});
  EXPECT_EQ(fromNaN.hip, 0.0);
  EXPECT_EQ(fromNaN.knee, 0.0);
  EXPECT_EQ(fromNaN.ankle, 0.0);
  PlanarLegGeometry shifted = g;
  shifted.kneeLimits = limitsDeg(-90, -10);  // 0 is outside: NaN becomes the nearest limit
  EXPECT_DOUBLE_EQ(clampToLimits(shifted, {0.0, kNaN, 0.0}).knee, -10 * kDeg);
  EXPECT_EQ(clampToLimits(test::dogLeg2J(), {0.0, 0.0, 1.0}).ankle, 0.0);
}

TEST(PlanarLegTest, ValidGeometry) {
  EXPECT_TRUE(isValidGeometry(test::dogLeg2J()));
  EXPECT_TRUE(isValidGeometry(test::dogLeg3J()));
  for (const PlanarLegGeometry& g : test::variedLegs()) EXPECT_TRUE(isValidGeometry(g));
  PlanarLegGeometry g = test::dogLeg3J();
  g.thighLength = 0.0;
  EXPECT_FALSE(isValidGeometry(g));
  g = test::dogLeg3J();
  g.shinLength = kNaN;
  EXPECT_FALSE(isValidGeometry(g));
  g = test::dogLeg3J();
  g.kneeLimits = {0.5, 0.4};
  EXPECT_FALSE(isValidGeometry(g));
  g = test::dogLeg3J();
  g.hipLimits = {-7.0, 0.0};
  EXPECT_FALSE(isValidGeometry(g));
  g = test::dogLeg3J();
  g.paw->height = -0.01;
  EXPECT_FALSE(isValidGeometry(g));
  g = test::dogLeg3J();
  g.paw->ankleLimits = {0.0, std::numeric_limits<double>::infinity()};
  EXPECT_FALSE(isValidGeometry(g));
  g = test::dogLeg2J();
  g.paw = PawGeometry{0.0, {0.0, 0.0}};  // a zero-height paw on a rigid ankle is allowed
  EXPECT_TRUE(isValidGeometry(g));
}

}  // namespace
}  // namespace leggen

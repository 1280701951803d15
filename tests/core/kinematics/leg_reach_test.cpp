#include "leggen/kinematics/leg_reach.h"

#include "core/kinematics/kinematics_test_support.h"
#include "leggen/kinematics/leg_ik.h"

#include <gtest/gtest.h>

#include <cmath>

namespace leggen {
namespace {

using test::kDeg;

// The robot-file default 2-joint leg: l1 = l2 = 0.15 m, hip ±45°, knee −90°…15°.
//   max radius: knee straight (0 is within the knee's range): 0.3 m.
//   min radius: knee bent the most (−90°): sqrt(0.15² + 0.15²) = 0.21213203435596426 m.
//   max x: hip 45° and shin at 45° + 15° = 60°: 0.15 (sin 45° + sin 60°) = 0.2359698277456479.
//   min x: hip −45°, shin at −90° (knee −45°): 0.15 (−sin 45° − 1) = −0.2560660171779821.
//   min y: straight down, −0.3. max y: hip −45°, shin at −135° (knee −90°):
//          −0.15 cos 45° − 0.15 cos 135° = 0.
TEST(LegReachTest, HandWorkedDogLeg) {
  const LegReach reach = computeLegReach(test::dogLeg2J());
  EXPECT_NEAR(reach.maxRadius, 0.3, 1e-15);
  EXPECT_NEAR(reach.minRadius, 0.21213203435596426, 1e-15);
  EXPECT_NEAR(reach.p_HMax.x(), 0.2359698277456479, 1e-15);
  EXPECT_NEAR(reach.p_HMin.x(), -0.2560660171779821, 1e-15);
  EXPECT_NEAR(reach.p_HMin.y(), -0.3, 1e-15);
  EXPECT_NEAR(reach.p_HMax.y(), 0.0, 1e-15);
}

// With the paw (0.05 m, ankle −60°…135°): straight down the paw adds its height; the lowest
// point is −0.35 m and the longest radius 0.35 m.
TEST(LegReachTest, HandWorkedDogLegWithPaw) {
  const LegReach reach = computeLegReach(test::dogLeg3J());
  EXPECT_NEAR(reach.maxRadius, 0.35, 1e-15);
  EXPECT_NEAR(reach.p_HMin.y(), -0.35, 1e-15);
}

// Every bound against a brute-force grid: the grid's extremes are poses within the limits, so
// they can't beat the exact bound (up to rounding), and can fall short of it by at most the
// grid resolution.
TEST(LegReachTest, MatchesBruteForce) {
  const int n = 401;
  for (const PlanarLegGeometry& g : test::variedLegs()) {
    const LegReach reach = computeLegReach(g);
    const auto check = [&](double exact, auto cost, const char* what) {
      const test::BruteForce brute = test::bruteForce(g, n, cost);  // minimises cost
      EXPECT_GE(brute.best, exact - 1e-12) << what;
      EXPECT_LE(brute.best, exact + brute.gridResolution) << what;
    };
    check(
        reach.minRadius, [](const Eigen::Vector2d& p) { return p.norm(); }, "min radius");
    check(
        -reach.maxRadius, [](const Eigen::Vector2d& p) { return -p.norm(); }, "max radius");
    check(
        reach.p_HMin.x(), [](const Eigen::Vector2d& p) { return p.x(); }, "min x");
    check(
        -reach.p_HMax.x(), [](const Eigen::Vector2d& p) { return -p.x(); }, "max x");
    check(
        reach.p_HMin.y(), [](const Eigen::Vector2d& p) { return p.y(); }, "min y");
    check(
        -reach.p_HMax.y(), [](const Eigen::Vector2d& p) { return -p.y(); }, "max y");
    EXPECT_LE(reach.minRadius, reach.maxRadius);
    EXPECT_LE(reach.p_HMin.x(), reach.p_HMax.x());
    EXPECT_LE(reach.p_HMin.y(), reach.p_HMax.y());
  }
}

// Full-turn joints with equal links: the whole disc of radius l1 + l2 is reachable, the hip
// included.
TEST(LegReachTest, FullTurnEqualLinksReachEverything) {
  const PlanarLegGeometry g = test::twoJointLeg(0.2, 0.2, {-test::kPi, test::kPi}, {-test::kPi, test::kPi});
  const LegReach reach = computeLegReach(g);
  EXPECT_NEAR(reach.minRadius, 0.0, 1e-15);
  EXPECT_NEAR(reach.maxRadius, 0.4, 1e-15);
  EXPECT_NEAR(reach.p_HMin.x(), -0.4, 1e-15);
  EXPECT_NEAR(reach.p_HMax.x(), 0.4, 1e-15);
  EXPECT_NEAR(reach.p_HMin.y(), -0.4, 1e-15);
  EXPECT_NEAR(reach.p_HMax.y(), 0.4, 1e-15);
}

}  // namespace
}  // namespace leggen

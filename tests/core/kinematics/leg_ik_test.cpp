#include "leggen/kinematics/leg_ik.h"

#include "core/kinematics/kinematics_test_support.h"
#include "leggen/common/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace leggen {
namespace {

using test::kDeg;
using test::KinTol;
using test::limitsDeg;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// For RecordProperty: the figure in the test's XML output (--gtest_output=xml).
std::string scientific(double value) {
  std::ostringstream out;
  out << std::scientific << value;
  return out.str();
}

// Every result must be a pose within the limits with a consistent endpoint and residual.
void expectConsistent(const PlanarLegGeometry& g, const Eigen::Vector2d& target, const IkResult& r) {
  ASSERT_TRUE(std::isfinite(r.angles.hip) && std::isfinite(r.angles.knee) && std::isfinite(r.angles.ankle));
  EXPECT_TRUE(test::withinLimits(g.hipLimits, r.angles.hip)) << r.angles.hip;
  EXPECT_TRUE(test::withinLimits(g.kneeLimits, r.angles.knee)) << r.angles.knee;
  EXPECT_EQ(r.angles.ankle, computeLevelPawAnkle(g, r.angles.hip, r.angles.knee));
  const Eigen::Vector2d foot = test::referenceFoot(g, r.angles.hip, r.angles.knee);
  EXPECT_LT((r.p_HFoot - foot).norm(), 1e-14);
  if (target.allFinite()) {
    EXPECT_NEAR(r.residual, (foot - target).norm(), 1e-12 + 1e-15 * target.norm());
  }
}

// A grid of poses across the limits (inset from the ends), their endpoints as targets: the IK
// must reach each within 1e-6 m and return the closed-form solution of the branch within the
// limits (if both closed-form branches are within the limits, either one).
void checkReachableGrid(const PlanarLegGeometry& g, const LegAngles& warmStart, double* maxError,
                        double* maxAngleError) {
  const int n = 21;
  const double inset = 1e-3;  // rad
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double q1 = g.hipLimits.lo + inset + i * (g.hipLimits.hi - g.hipLimits.lo - 2 * inset) / (n - 1);
      const double q2 =
          g.kneeLimits.lo + inset + j * (g.kneeLimits.hi - g.kneeLimits.lo - 2 * inset) / (n - 1);
      const Eigen::Vector2d target = test::referenceFoot(g, q1, q2);
      const IkResult r = solveLegIk(g, target, warmStart);
      expectConsistent(g, target, r);
      ASSERT_TRUE(r.reached()) << "q1 " << q1 << " q2 " << q2 << " residual " << r.residual;
      EXPECT_LT(r.residual, KinTol::kIkPosition);
      *maxError = std::max(*maxError, r.residual);

      // The closed-form branches within the limits; the IK must match one of them.
      double best = kInf;
      for (const test::TwoLinkSolution& s : test::closedFormTwoLink(g.thighLength, g.shinLength, target)) {
        const double s1 = q1 + test::angleDiff(s.q1, q1);  // the 2π-representative near q1
        const double s2 = q2 + test::angleDiff(s.q2, q2);
        if (!test::withinLimits(g.hipLimits, s1) || !test::withinLimits(g.kneeLimits, s2)) continue;
        best = std::min(best, std::max(std::abs(test::angleDiff(r.angles.hip, s1)),
                                       std::abs(test::angleDiff(r.angles.knee, s2))));
      }
      EXPECT_LT(best, KinTol::kIkAngle) << "q1 " << q1 << " q2 " << q2;
      *maxAngleError = std::max(*maxAngleError, best);
    }
  }
}

// Knee bends only one way (−150°…−5°): one closed-form branch within the limits.
TEST(LegIkTest, ReachableGridMatchesClosedFormOneBranch) {
  const PlanarLegGeometry g = test::twoJointLeg(0.20, 0.12, limitsDeg(-100, 60), limitsDeg(-150, -5));
  double maxError = 0.0, maxAngleError = 0.0;
  checkReachableGrid(g, {0.0, -0.5, 0.0}, &maxError, &maxAngleError);
  checkReachableGrid(g, {1.0, -2.5, 0.0}, &maxError, &maxAngleError);
  RecordProperty("max_position_error_m", scientific(maxError));
  RecordProperty("max_angle_error_rad", scientific(maxAngleError));
}

// The robot-file default leg (knee −90°…15°): near a straight knee both branches are within the
// limits.
TEST(LegIkTest, ReachableGridMatchesClosedFormDogLeg) {
  double maxError = 0.0, maxAngleError = 0.0;
  checkReachableGrid(test::dogLeg2J(), {0.0, 0.0, 0.0}, &maxError, &maxAngleError);
  checkReachableGrid(test::dogLeg2J(), {0.7, -1.5, 0.0}, &maxError, &maxAngleError);
}

// With both branches within the limits, a warm start on one branch keeps it.
TEST(LegIkTest, WarmStartKeepsItsKneeBranch) {
  const PlanarLegGeometry g = test::twoJointLeg(0.2, 0.2, limitsDeg(-90, 90), limitsDeg(-120, 120));
  const Eigen::Vector2d target = test::referenceFoot(g, 0.2, -0.8);  // other branch: knee +0.8
  const IkResult back = solveLegIk(g, target, {0.25, -0.7, 0.0});
  const IkResult forward = solveLegIk(g, target, {-0.5, 0.7, 0.0});
  ASSERT_TRUE(back.reached() && forward.reached());
  EXPECT_NEAR(back.angles.knee, -0.8, KinTol::kIkAngle);
  EXPECT_NEAR(forward.angles.knee, 0.8, KinTol::kIkAngle);
}

// A far-off warm start (every corner of the limits, and random poses) still reaches every
// reachable target.
TEST(LegIkTest, FarWarmStartStillConverges) {
  Rng rng(7);
  for (const PlanarLegGeometry& g : test::variedLegs()) {
    const std::vector<LegAngles> starts = {{g.hipLimits.lo, g.kneeLimits.lo, 0.0},
                                           {g.hipLimits.lo, g.kneeLimits.hi, 0.0},
                                           {g.hipLimits.hi, g.kneeLimits.lo, 0.0},
                                           {g.hipLimits.hi, g.kneeLimits.hi, 0.0},
                                           {10.0, -10.0, 0.0}};
    for (int t = 0; t < 40; ++t) {
      const double q1 = rng.uniform(g.hipLimits.lo, g.hipLimits.hi);
      const double q2 = rng.uniform(g.kneeLimits.lo, g.kneeLimits.hi);
      const Eigen::Vector2d target = test::referenceFoot(g, q1, q2);
      for (const LegAngles& start : starts) {
        const IkResult r = solveLegIk(g, target, start);
        expectConsistent(g, target, r);
        EXPECT_TRUE(r.reached()) << "residual " << r.residual;
        EXPECT_LT(r.residual, 1e-9);
      }
    }
  }
}

// Tracking a moving target from the previous solution (the 100 Hz control case): Powell alone
// does it in a few iterations, and the pose moves continuously.
TEST(LegIkTest, TrackingIsPowellOnlyAndContinuous) {
  for (const PlanarLegGeometry& g : {test::dogLeg2J(), test::dogLeg3J()}) {
    const double standing = g.paw ? -0.32 : -0.27;                // m, ellipse centre height
    LegAngles pose = solveLegIk(g, {0.05, standing}, {}).angles;  // the path's start
    int maxIterations = 0;
    double maxJump = 0.0;
    for (int step = 0; step <= 400; ++step) {  // 4 s of a 1 s cycle at 100 Hz
      const double phase = 2 * test::kPi * step / 100.0;
      const Eigen::Vector2d target(0.05 * std::cos(phase), standing + 0.02 * std::sin(phase));
      const IkResult r = solveLegIk(g, target, pose);
      ASSERT_TRUE(r.reached()) << "step " << step;
      EXPECT_FALSE(r.usedClosestPoseSearch);
      maxIterations = std::max(maxIterations, r.iterations);
      maxJump = std::max({maxJump, std::abs(r.angles.hip - pose.hip), std::abs(r.angles.knee - pose.knee)});
      pose = r.angles;
    }
    EXPECT_LE(maxIterations, 5);
    EXPECT_LT(maxJump, 0.1);  // rad per 10 ms step; the target moves ≤ 3.2 mm per step
  }
}

// 3-joint leg: the paw stays level (q1 + q2 + q3 = 0) while the ankle is within its limits, so
// the ankle sits h_paw straight above the target, and hip and knee are the two-link solution for
// the ankle point.
TEST(LegIkTest, ThreeJointLegKeepsPawLevelAndAccountsForPawHeight) {
  const PlanarLegGeometry g = test::dogLeg3J();
  const double h = g.paw->height;
  for (double q1 = -40 * kDeg; q1 <= 40 * kDeg; q1 += 8 * kDeg) {
    for (double q2 = -85 * kDeg; q2 <= -5 * kDeg; q2 += 8 * kDeg) {
      ASSERT_TRUE(test::withinLimits(g.paw->ankleLimits, -(q1 + q2)));
      const Eigen::Vector2d target = test::referenceFoot(g, q1, q2);
      const IkResult r = solveLegIk(g, target, {0.0, -0.3, 0.0});
      expectConsistent(g, target, r);
      ASSERT_TRUE(r.reached());
      EXPECT_NEAR(r.angles.hip + r.angles.knee + r.angles.ankle, 0.0, 1e-15);
      const PlanarLegPose pose = computeLegPose(g, r.angles);
      EXPECT_LT((pose.p_HAnkle - (target + Eigen::Vector2d(0.0, h))).norm(), KinTol::kIkPosition);
      // Closed form on the ankle point: the branch with the knee bent backwards (q2 < 0).
      const auto solutions =
          test::closedFormTwoLink(g.thighLength, g.shinLength, target + Eigen::Vector2d(0.0, h));
      ASSERT_EQ(solutions.size(), 2u);
      EXPECT_NEAR(r.angles.hip, solutions[1].q1, KinTol::kIkAngle);
      EXPECT_NEAR(r.angles.knee, solutions[1].q2, KinTol::kIkAngle);
    }
  }
}

// Targets that need the ankle at a limit (paw tilted) are still reached, with the ankle at it.
TEST(LegIkTest, ThreeJointLegReachesWithClampedAnkle) {
  // Ankle ±25°: −(q1 + q2) is outside it for most poses.
  const PlanarLegGeometry g =
      test::threeJointLeg(0.18, 0.14, 0.06, limitsDeg(-70, 30), limitsDeg(-20, 120), limitsDeg(-25, 25));
  int clamped = 0;
  for (double q1 = -65 * kDeg; q1 <= 25 * kDeg; q1 += 9 * kDeg) {
    for (double q2 = -15 * kDeg; q2 <= 115 * kDeg; q2 += 9 * kDeg) {
      const Eigen::Vector2d target = test::referenceFoot(g, q1, q2);
      const IkResult r = solveLegIk(g, target, {0.0, 0.0, 0.0});
      expectConsistent(g, target, r);
      ASSERT_TRUE(r.reached()) << "q1 " << q1 << " q2 " << q2 << " residual " << r.residual;
      if (!test::withinLimits(g.paw->ankleLimits, -(q1 + q2))) ++clamped;
    }
  }
  EXPECT_GT(clamped, 50);
}

// The fully stretched leg (a singular Jacobian) reaches targets exactly at full reach.
TEST(LegIkTest, StretchedLegAtFullReach) {
  const PlanarLegGeometry g = test::dogLeg2J();
  for (const double hip : {0.0, 20 * kDeg, -44 * kDeg}) {
    const Eigen::Vector2d target = 0.3 * Eigen::Vector2d(std::sin(hip), -std::cos(hip));
    for (const LegAngles& start : {LegAngles{}, LegAngles{0.5, -1.2, 0.0}}) {
      const IkResult r = solveLegIk(g, target, start);
      expectConsistent(g, target, r);
      EXPECT_TRUE(r.reached()) << "hip " << hip << " residual " << r.residual;
      // Singular: a knee bend q2 shortens the leg by only l1 l2 q2² / (2 (l1 + l2)), so within
      // the 1e-9 m tolerance q2 is known to sqrt(2 · 0.3 · 1e-9 / 0.0225) = 1.6e-4 rad.
      EXPECT_NEAR(r.angles.hip, hip, 3e-4);
      EXPECT_NEAR(r.angles.knee, 0.0, 3e-4);
    }
  }
}

// Hand-worked unreachable targets on the robot-file default legs.
TEST(LegIkTest, UnreachableHandWorked) {
  const PlanarLegGeometry g2 = test::dogLeg2J();
  const PlanarLegGeometry g3 = test::dogLeg3J();

  // Too far below: the stretched leg hangs straight down (0.3 m; 0.35 m with the paw).
  IkResult r = solveLegIk(g2, {0.0, -1.0}, {0.3, -0.4, 0.0});
  EXPECT_EQ(r.status, IkStatus::Closest);
  EXPECT_NEAR(r.residual, 0.7, 1e-12);
  EXPECT_NEAR(r.angles.hip, 0.0, 1e-9);
  EXPECT_NEAR(r.angles.knee, 0.0, 1e-9);
  r = solveLegIk(g3, {0.0, -1.0}, {});
  EXPECT_NEAR(r.residual, 0.65, 1e-12);

  // Too close (the hip itself): the knee bends at most 90°, so the foot stays
  // sqrt(0.15² + 0.15²) = 0.21213203435596426 m from the hip.
  r = solveLegIk(g2, {0.0, 0.0}, {});
  EXPECT_EQ(r.status, IkStatus::Closest);
  EXPECT_NEAR(r.residual, 0.21213203435596426, 1e-12);
  EXPECT_NEAR(r.angles.knee, -90 * kDeg, 1e-12);

  // Beyond the hip limit: straight forward at hip height needs hip 90°; within ±45° the best is
  // the brute-force one.
  const Eigen::Vector2d forward(0.3, 0.0);
  r = solveLegIk(g2, forward, {});
  const test::BruteForce brute = test::bruteForceClosest(g2, forward, 721);
  EXPECT_EQ(r.status, IkStatus::Closest);
  EXPECT_LE(r.residual, brute.best + KinTol::kBruteForceSlack);
  EXPECT_NEAR(r.angles.hip, 45 * kDeg, 1e-12);
}

// Unreachable (and some reachable) targets all around the legs: the returned pose is the closest
// one within the limits. Every grid pose is a pose within the limits, so the IK must do at least
// as well as the best of them (up to rounding); and the true optimum is at most the grid
// resolution (see BruteForce) better than the grid's best, which bounds the IK from below.
TEST(LegIkTest, ClosestPoseMatchesBruteForce) {
  Rng rng(2024);
  const int n = 241;
  double worstGap = 0.0;  // m, IK residual − brute-force best (negative: IK better)
  for (const PlanarLegGeometry& g : test::variedLegs()) {
    std::vector<Eigen::Vector2d> targets = {{0.0, 0.0}, {0.0, 0.6},    {0.0, -0.9},
                                            {0.8, 0.1}, {-0.8, 0.1},   {0.05, -0.05},
                                            {0.3, 0.0}, {-0.3, -0.05}, {0.0, -0.02}};
    for (int i = 0; i < 40; ++i) {
      targets.emplace_back(rng.uniform(-0.5, 0.5), rng.uniform(-0.6, 0.4));
    }
    for (const Eigen::Vector2d& target : targets) {
      const LegAngles start{rng.uniform(g.hipLimits.lo, g.hipLimits.hi),
                            rng.uniform(g.kneeLimits.lo, g.kneeLimits.hi), 0.0};
      const IkResult r = solveLegIk(g, target, start);
      expectConsistent(g, target, r);
      const test::BruteForce brute = test::bruteForceClosest(g, target, n);
      EXPECT_LE(r.residual, brute.best + KinTol::kBruteForceSlack)
          << "target (" << target.x() << ", " << target.y() << ") ik (" << r.angles.hip << ", "
          << r.angles.knee << ") brute (" << brute.hip << ", " << brute.knee << ")";
      EXPECT_GE(r.residual, brute.best - brute.gridResolution);
      worstGap = std::max(worstGap, r.residual - brute.best);
    }
  }
  RecordProperty("worst_gap_to_brute_force_m", scientific(worstGap));
}

// The closest pose does not depend on the warm start (except between equally close poses).
TEST(LegIkTest, ClosestPoseIndependentOfWarmStart) {
  Rng rng(5);
  for (const PlanarLegGeometry& g : test::variedLegs()) {
    for (int i = 0; i < 30; ++i) {
      const Eigen::Vector2d target(rng.uniform(-0.6, 0.6), rng.uniform(-0.7, 0.5));
      const IkResult a = solveLegIk(g, target, {g.hipLimits.lo, g.kneeLimits.hi, 0.0});
      const IkResult b = solveLegIk(g, target, {g.hipLimits.hi, g.kneeLimits.lo, 0.0});
      EXPECT_EQ(a.status, b.status);
      EXPECT_NEAR(a.residual, b.residual, IkOptions{}.tolerance);
    }
  }
}

TEST(LegIkTest, NonFiniteTargetReturnsWarmStart) {
  const PlanarLegGeometry g = test::dogLeg3J();
  const LegAngles start{0.2, -0.9, 0.0};
  for (const Eigen::Vector2d& target :
       {Eigen::Vector2d(kNaN, 0.0), Eigen::Vector2d(0.0, kNaN), Eigen::Vector2d(kInf, 0.0),
        Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(kNaN, kInf)}) {
    const IkResult r = solveLegIk(g, target, start);
    expectConsistent(g, target, r);
    EXPECT_EQ(r.status, IkStatus::InvalidTarget);
    EXPECT_FALSE(r.reached());
    EXPECT_EQ(r.residual, kInf);
    EXPECT_EQ(r.angles.hip, 0.2);
    EXPECT_EQ(r.angles.knee, -0.9);
  }
  // A warm start outside the limits is clamped into them; a non-finite one becomes 0.
  const IkResult r = solveLegIk(g, {kNaN, kNaN}, {5.0, kNaN, kNaN});
  EXPECT_DOUBLE_EQ(r.angles.hip, 45 * kDeg);
  EXPECT_EQ(r.angles.knee, 0.0);
}

TEST(LegIkTest, NonFiniteWarmStartStillSolves) {
  const PlanarLegGeometry g = test::dogLeg2J();
  const Eigen::Vector2d target = test::referenceFoot(g, 0.3, -1.1);
  for (const LegAngles& start :
       {LegAngles{kNaN, kNaN, kNaN}, LegAngles{kInf, -kInf, 0.0}, LegAngles{-1e300, 1e300, 0.0}}) {
    const IkResult r = solveLegIk(g, target, start);
    expectConsistent(g, target, r);
    EXPECT_TRUE(r.reached());
  }
}

// Huge, tiny and extreme finite targets: a pose within the limits, never NaN, and the residual
// finite unless the distance itself overflows (|target| near DBL_MAX). A far target gets the pose
// reaching farthest towards it.
TEST(LegIkTest, ExtremeFiniteTargetsNeverGiveNaN) {
  const double big = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (const PlanarLegGeometry& g : test::variedLegs()) {
    for (const Eigen::Vector2d& target :
         {Eigen::Vector2d(big, big), Eigen::Vector2d(-big, big), Eigen::Vector2d(1e300, 0.0),
          Eigen::Vector2d(0.0, -1e200), Eigen::Vector2d(tiny, -tiny), Eigen::Vector2d(1e6, -3e6)}) {
      const IkResult r = solveLegIk(g, target, {});
      ASSERT_TRUE(std::isfinite(r.angles.hip) && std::isfinite(r.angles.knee));
      EXPECT_TRUE(test::withinLimits(g.hipLimits, r.angles.hip));
      EXPECT_TRUE(test::withinLimits(g.kneeLimits, r.angles.knee));
      EXPECT_FALSE(std::isnan(r.residual)) << target.transpose();
      if (target.cwiseAbs().maxCoeff() < 1e307) {
        EXPECT_TRUE(std::isfinite(r.residual));
      }
      EXPECT_EQ(r.status, IkStatus::Closest);
      // Far away, the closest pose is the one reaching farthest along the target's direction.
      const double scale = target.cwiseAbs().maxCoeff();
      if (scale < 1e3) continue;
      const Eigen::Vector2d direction = (target / scale).normalized();
      const test::BruteForce brute =
          test::bruteForce(g, 101, [&](const Eigen::Vector2d& p) { return -p.dot(direction); });
      EXPECT_LE(-r.p_HFoot.dot(direction), brute.best + 1e-9) << target.transpose();
    }
  }
}

// Odd options still give a usable answer: no Powell iterations at all leaves the exact search.
TEST(LegIkTest, OddOptions) {
  const PlanarLegGeometry g = test::dogLeg3J();
  const Eigen::Vector2d target = test::referenceFoot(g, -0.2, -0.6);
  for (const IkOptions& options :
       {IkOptions{1e-9, 0}, IkOptions{-1.0, 30}, IkOptions{kNaN, 30}, IkOptions{1e-3, -5}}) {
    const IkResult r = solveLegIk(g, target, {}, options);
    expectConsistent(g, target, r);
    EXPECT_LT(r.residual, std::max(1e-3, 1e-12) + 1e-15);
  }
}

}  // namespace
}  // namespace leggen

// Stage 1 of the IK alone, and a cross-check against Eigen's own Powell hybrid solver.
#include "kinematics/powell_dogleg.h"

#include "core/kinematics/kinematics_test_support.h"
#include "leggen/common/rng.h"

#include <gtest/gtest.h>
#include <unsupported/Eigen/NonLinearOptimization>

#include <cmath>

namespace leggen {
namespace {

// F(q) = p_HFoot(q) − target for Eigen::HybridNonLinearSolver, with the analytic Jacobian.
struct EigenFootResidual {
  const PlanarLegGeometry& geometry;
  Eigen::Vector2d target;
  int operator()(const Eigen::VectorXd& q, Eigen::VectorXd& f) const {
    f = computeFootPosition(geometry, q[0], q[1]) - target;
    return 0;
  }
  int df(const Eigen::VectorXd& q, Eigen::MatrixXd& J) const {
    J = computeFootJacobian(geometry, q[0], q[1]);
    return 0;
  }
};

// Small moves from a warm start (the control case): Powell's dog-leg reaches 1e-12 m, and
// lands on the same root as Eigen's HybridNonLinearSolver (MINPACK hybrj) from the same start.
TEST(PowellDoglegTest, AgreesWithEigenHybridSolver) {
  Rng rng(11);
  for (const PlanarLegGeometry& g : {test::dogLeg2J(), test::dogLeg3J()}) {
    for (int i = 0; i < 200; ++i) {
      const double q1 = rng.uniform(-0.6, 0.6), q2 = rng.uniform(-1.4, -0.1);
      const double w1 = q1 + rng.uniform(-0.1, 0.1), w2 = q2 + rng.uniform(-0.1, 0.1);
      const Eigen::Vector2d target = test::referenceFoot(g, q1, q2);

      const kin::PowellResult ours = kin::solvePowellDogleg(g, target, w1, w2, 1e-12, 30);
      EXPECT_LT(ours.residual, 1e-12);
      EXPECT_LE(ours.iterations, 10);  // 3–5 typically; up to 8 next to the straight knee

      EigenFootResidual functor{g, target};
      Eigen::HybridNonLinearSolver<EigenFootResidual> solver(functor);
      Eigen::VectorXd q(2);
      q << w1, w2;
      solver.hybrj1(q, 1e-14);
      ASSERT_LT((computeFootPosition(g, q[0], q[1]) - target).norm(), 1e-10);
      EXPECT_NEAR(ours.hip, q[0], 1e-9);
      EXPECT_NEAR(ours.knee, q[1], 1e-9);
    }
  }
}

// Iterates never leave the limits, even when the target pulls past them; the solve then stops
// at a limit without reaching.
TEST(PowellDoglegTest, StaysWithinLimits) {
  const PlanarLegGeometry g = test::dogLeg2J();  // hip ±45°
  const Eigen::Vector2d target(0.3, 0.0);        // needs hip 90°
  const kin::PowellResult r = kin::solvePowellDogleg(g, target, 0.0, -0.2, 1e-9, 30);
  EXPECT_TRUE(test::withinLimits(g.hipLimits, r.hip));
  EXPECT_TRUE(test::withinLimits(g.kneeLimits, r.knee));
  EXPECT_GT(r.residual, 0.05);
  EXPECT_TRUE(std::isfinite(r.residual));
}

// Out of reach: it gives up after a bounded number of iterations, finite and within limits.
TEST(PowellDoglegTest, GivesUpOnUnreachableTarget) {
  const PlanarLegGeometry g = test::dogLeg2J();
  const kin::PowellResult r = kin::solvePowellDogleg(g, {0.0, 0.0}, 0.1, -0.3, 1e-9, 30);
  EXPECT_LE(r.iterations, 30);
  EXPECT_TRUE(std::isfinite(r.hip) && std::isfinite(r.knee) && std::isfinite(r.residual));
  EXPECT_TRUE(test::withinLimits(g.kneeLimits, r.knee));
}

}  // namespace
}  // namespace leggen

#include "kinematics/powell_dogleg.h"

#include "kinematics/leg_math.h"

#include <Eigen/LU>  // determinant(), inverse()

#include <algorithm>
#include <cmath>
#include <numbers>

namespace leggen::kin {

namespace {

constexpr double kInitialRadius = 1.0;                 // rad, first trust-region radius
constexpr double kMaxRadius = 2.0 * std::numbers::pi;  // rad
constexpr double kMinRadius = 1e-13;                   // rad: below this, no progress
// |det J| / |J|²_F (about 1 / condition number) below which the Newton step is not used.
constexpr double kSingular = 1e-12;
// Iterations in a row without a 10 % decrease of |F| before giving up (MINPACK's nslow idea).
constexpr int kMaxSlowIterations = 8;

// Powell's dog-leg step for the model F + J h inside |h| <= radius.
Eigen::Vector2d doglegStep(const Eigen::Matrix2d& J, const Eigen::Vector2d& F, double radius) {
  // Gradient of ½|F|² and the Cauchy point (model minimum along −g).
  const Eigen::Vector2d g = J.transpose() * F;
  const double gg = g.squaredNorm();
  if (gg == 0.0) return Eigen::Vector2d::Zero();
  const double jgjg = (J * g).squaredNorm();
  if (!(jgjg > 0.0)) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d cauchy = -(gg / jgjg) * g;

  // Newton step, taken whole when it fits in the trust region.
  const bool hasNewton = std::abs(J.determinant()) > kSingular * J.squaredNorm();
  Eigen::Vector2d newton = Eigen::Vector2d::Zero();
  if (hasNewton) {
    newton = -(J.inverse() * F);
    if (newton.norm() <= radius) return newton;
  }

  // Otherwise steepest descent up to the boundary, or the dog-leg segment's crossing of it.
  const double cauchyNorm = cauchy.norm();
  if (cauchyNorm >= radius) return (radius / cauchyNorm) * cauchy;
  if (!hasNewton) return cauchy;
  const Eigen::Vector2d d = newton - cauchy;
  const double a = d.squaredNorm();
  const double b = 2.0 * cauchy.dot(d);
  const double c = cauchyNorm * cauchyNorm - radius * radius;  // < 0
  const double root = std::sqrt(b * b - 4.0 * a * c);
  const double beta = b > 0.0 ? -2.0 * c / (b + root) : (root - b) / (2.0 * a);
  return cauchy + beta * d;
}

}  // namespace

PowellResult solvePowellDogleg(const PlanarLegGeometry& geometry, const Eigen::Vector2d& target, double hip0,
                               double knee0, double tolerance, int maxIterations) {
  const JointLimits& hipLimits = geometry.hipLimits;
  const JointLimits& kneeLimits = geometry.kneeLimits;
  const auto project = [&](const Eigen::Vector2d& q) {
    return Eigen::Vector2d(clampTo(q.x(), hipLimits.lo, hipLimits.hi),
                           clampTo(q.y(), kneeLimits.lo, kneeLimits.hi));
  };

  // Start: the warm start within the limits.
  Eigen::Vector2d q = project(Eigen::Vector2d(hip0, knee0));
  Eigen::Matrix2d J;
  Eigen::Vector2d p = footAndJacobian(geometry, q.x(), q.y(), &J);
  Eigen::Vector2d F = p - target;
  double ff = F.squaredNorm();  // m²
  const double tolerance2 = tolerance * tolerance;

  double radius = kInitialRadius;
  int iterations = 0;
  int slow = 0;
  while (ff > tolerance2 && iterations < maxIterations) {
    ++iterations;

    // Dog-leg step, projected onto the limits.
    const Eigen::Vector2d trial = project(q + doglegStep(J, F, radius));
    const Eigen::Vector2d taken = trial - q;
    const double takenNorm = taken.norm();
    if (takenNorm == 0.0) break;  // stationary, or pushing straight into a limit

    // Actual against predicted decrease of |F|².
    Eigen::Matrix2d trialJ;
    const Eigen::Vector2d trialP = footAndJacobian(geometry, trial.x(), trial.y(), &trialJ);
    const Eigen::Vector2d trialF = trialP - target;
    const double trialFf = trialF.squaredNorm();
    const double actual = ff - trialFf;
    const double predicted = ff - (F + J * taken).squaredNorm();
    const double ratio = predicted > 0.0 ? actual / predicted : 0.0;

    // Trust region update (MINPACK's thresholds).
    if (ratio < 0.1) {
      radius = 0.5 * std::min(radius, takenNorm);
    } else if (ratio >= 0.5) {
      radius = std::min(kMaxRadius, std::max(radius, 2.0 * takenNorm));
    }

    // Accept a step that decreased |F| as the model said it would, at least a little.
    if (actual > 0.0 && ratio >= 1e-4) {
      slow = trialFf <= 0.81 * ff ? 0 : slow + 1;
      q = trial;
      p = trialP;
      J = trialJ;
      F = trialF;
      ff = trialFf;
    } else {
      ++slow;
    }
    if (slow >= kMaxSlowIterations || radius < kMinRadius) break;
  }
  return {q.x(), q.y(), p, std::sqrt(ff), iterations};
}

}  // namespace leggen::kin

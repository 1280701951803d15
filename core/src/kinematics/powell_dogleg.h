// Powell's dog-leg ("hybrid") method for the leg's 2×2 inverse kinematics (internal).
//
// Solves F(q) = p_HFoot(q) − p_HTarget = 0 for q = (hip, knee), warm-started. This is the method
// of MINPACK's hybrj, which Eigen's HybridNonLinearSolver ports: each iteration takes, inside a
// trust region of radius Δ (rad), the dog-leg step between the Newton step −J⁻¹F and the Cauchy
// (steepest descent of ½|F|²) step, and grows or shrinks Δ by how well the linear model
// predicted the actual decrease of |F|². Differences from Eigen's port, and why:
//   - the analytic Jacobian is evaluated every iteration (as cheap as F here) instead of
//     Broyden rank-1 updates;
//   - fixed-size 2×2 Eigen types: Eigen's solver works on dynamic-size matrices and allocates
//     on the heap in every iteration (HouseholderQR, std::vector of Givens rotations), too slow
//     for 100 Hz × legs;
//   - the iterate is projected (clamped) onto the joint-limit box after every step, so it never
//     leaves the limits; the model decrease is measured for the projected step.
// A root finder, it stops without reaching when the target is out of reach or blocked by a limit;
// solveLegIk then runs the exact closest-pose search (extreme_pose.h).
#pragma once

#include "leggen/kinematics/planar_leg.h"

#include <Eigen/Core>

namespace leggen::kin {

struct PowellResult {
  double hip = 0.0;                                   ///< rad, within the limits
  double knee = 0.0;                                  ///< rad, within the limits
  Eigen::Vector2d p_HFoot = Eigen::Vector2d::Zero();  ///< m
  double residual = 0.0;                              ///< |p_HFoot − target|, m
  int iterations = 0;                                 ///< trust-region iterations taken (accepted or not)
};

/// Runs Powell's dog-leg from (hip0, knee0) (clamped into the limits) until the residual is
/// <= tolerance (m), no progress is made, or maxIterations iterations have run. Preconditions: a
/// valid geometry, finite target, hip0, knee0. No allocation; never returns NaN for finite input.
PowellResult solvePowellDogleg(const PlanarLegGeometry& geometry, const Eigen::Vector2d& target, double hip0,
                               double knee0, double tolerance, int maxIterations);

}  // namespace leggen::kin

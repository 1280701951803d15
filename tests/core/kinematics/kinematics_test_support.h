// Test helpers for the kinematics tests: an independent forward kinematics written straight from
// the conventions (docs/method.md and the leg formulas), a brute-force grid search, the closed-form
// two-link solution, the tolerances, and a few leg geometries.
#pragma once

#include "leggen/kinematics/planar_leg.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

namespace leggen::test {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = std::numbers::pi / 180.0;

// Tolerances, in one place.
struct KinTol {
  static constexpr double kHandComputed = 1e-12;  // m: hand-computed FK values (printed to 1e-15)
  static constexpr double kIkPosition = 1e-6;     // m: IK endpoint error for a reachable target
  static constexpr double kIkAngle = 1e-6;        // rad: IK against the closed-form angles
  // m: the IK's closest pose may be worse than the best grid point by rounding only, since every
  // grid point is itself a pose within the limits.
  static constexpr double kBruteForceSlack = 1e-12;
};

inline JointLimits limitsDeg(double lo, double hi) { return {lo * kDeg, hi * kDeg}; }

inline PlanarLegGeometry twoJointLeg(double l1, double l2, JointLimits hip, JointLimits knee) {
  PlanarLegGeometry g;
  g.thighLength = l1;
  g.shinLength = l2;
  g.hipLimits = hip;
  g.kneeLimits = knee;
  return g;
}

inline PlanarLegGeometry threeJointLeg(double l1, double l2, double pawHeight, JointLimits hip,
                                       JointLimits knee, JointLimits ankle) {
  PlanarLegGeometry g = twoJointLeg(l1, l2, hip, knee);
  g.paw = PawGeometry{pawHeight, ankle};
  return g;
}

// The robot-file defaults (robot_spec.h): thigh and shin 0.15 m, hip ±45°, knee −90°…15°,
// paw 0.05 m with the ankle −60°…135°.
inline PlanarLegGeometry dogLeg2J() {
  return twoJointLeg(0.15, 0.15, limitsDeg(-45, 45), limitsDeg(-90, 15));
}
inline PlanarLegGeometry dogLeg3J() {
  return threeJointLeg(0.15, 0.15, 0.05, limitsDeg(-45, 45), limitsDeg(-90, 15), limitsDeg(-60, 135));
}

// A varied set: unequal links, wide and narrow limits, a knee that bends only one way, a leg
// with full-turn joints, a tight ankle that clamps often, and a fixed (lo == hi) ankle.
inline std::vector<PlanarLegGeometry> variedLegs() {
  return {
      dogLeg2J(),
      dogLeg3J(),
      twoJointLeg(0.20, 0.12, limitsDeg(-100, 60), limitsDeg(-150, -5)),
      twoJointLeg(0.10, 0.25, limitsDeg(-180, 180), limitsDeg(-180, 180)),
      threeJointLeg(0.18, 0.14, 0.06, limitsDeg(-70, 30), limitsDeg(-20, 120), limitsDeg(-25, 25)),
      threeJointLeg(0.15, 0.15, 0.05, limitsDeg(-45, 45), limitsDeg(-90, 15), limitsDeg(10, 10)),
  };
}

// Endpoint of a controlled leg, written from the formulas independently of the library:
//   knee = l1 (sin q1, −cos q1); ankle = knee + l2 (sin(q1+q2), −cos(q1+q2));
//   3-joint: q3 = clamp(−(q1+q2), ankle limits), foot = ankle + h (sin(q1+q2+q3), −cos(…)).
inline Eigen::Vector2d referenceFoot(const PlanarLegGeometry& g, double q1, double q2) {
  double x = g.thighLength * std::sin(q1) + g.shinLength * std::sin(q1 + q2);
  double y = -g.thighLength * std::cos(q1) - g.shinLength * std::cos(q1 + q2);
  if (g.paw) {
    const double q3 = std::clamp(-(q1 + q2), g.paw->ankleLimits.lo, g.paw->ankleLimits.hi);
    x += g.paw->height * std::sin(q1 + q2 + q3);
    y -= g.paw->height * std::cos(q1 + q2 + q3);
  }
  return {x, y};
}

inline bool withinLimits(const JointLimits& limits, double q) { return q >= limits.lo && q <= limits.hi; }

// Best of an n × n grid of (hip, knee) over the limits (ends included), and how much better than
// the grid the true optimum can possibly be. Any pose is within half a step (Δ1/2, Δ2/2) of a
// grid point, and the endpoint moves at most (l1 + l2 + h)|dq1| + (l2 + h)|dq2|, so:
//   grid best − gridResolution <= true best <= grid best.
struct BruteForce {
  double best = std::numeric_limits<double>::infinity();
  double hip = 0.0, knee = 0.0;
  double gridResolution = 0.0;  // m
};

template <typename Cost>
BruteForce bruteForce(const PlanarLegGeometry& g, int n, Cost cost) {
  BruteForce result;
  const double h = g.paw ? g.paw->height : 0.0;
  const double d1 = (g.hipLimits.hi - g.hipLimits.lo) / (n - 1);
  const double d2 = (g.kneeLimits.hi - g.kneeLimits.lo) / (n - 1);
  for (int i = 0; i < n; ++i) {
    const double q1 = g.hipLimits.lo + i * d1;
    for (int j = 0; j < n; ++j) {
      const double q2 = g.kneeLimits.lo + j * d2;
      const double c = cost(referenceFoot(g, q1, q2));
      if (c < result.best) result = {c, q1, q2, 0.0};
    }
  }
  result.gridResolution = 0.5 * ((g.thighLength + g.shinLength + h) * d1 + (g.shinLength + h) * d2);
  return result;
}

inline BruteForce bruteForceClosest(const PlanarLegGeometry& g, const Eigen::Vector2d& target, int n) {
  return bruteForce(g, n, [&](const Eigen::Vector2d& p) { return (p - target).norm(); });
}

// Closed-form two-link IK for a 2-joint leg (or a 3-joint leg's ankle point): both branches,
// sign of the knee angle +1 and −1. Empty when out of reach.
struct TwoLinkSolution {
  double q1, q2;
};
inline std::vector<TwoLinkSolution> closedFormTwoLink(double l1, double l2, const Eigen::Vector2d& target) {
  const double d2 = target.squaredNorm();
  const double c2 = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (std::abs(c2) > 1.0) return {};
  std::vector<TwoLinkSolution> solutions;
  for (const double sign : {1.0, -1.0}) {
    const double q2 = sign * std::acos(c2);
    // The target's angle from straight down, minus the angle of the foot seen from the hip in
    // the thigh's frame.
    const double q1 =
        std::atan2(target.x(), -target.y()) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
    solutions.push_back({q1, q2});
  }
  return solutions;
}

// Difference of two angles, wrapped into (−π, π].
inline double angleDiff(double a, double b) { return std::remainder(a - b, 2.0 * kPi); }

}  // namespace leggen::test

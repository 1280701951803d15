// Method (c), Ellipse: every endpoint follows a half-ellipse path, phased by the gait pattern
// (docs/method.md).
//
// Path of one leg, in its hip frame (x forward, y up, m), as a function of the leg's phase
// φ ∈ [0, 1) (gait_pattern.h: φ = frac(t / period − offset)) with stance fraction β:
//
//   stance, 0 <= φ < β:  s = φ / β,              p = (cx + w/2 − w s,         cy)
//   swing,  β <= φ < 1:  σ = (φ − β) / (1 − β),  p = (cx − (w/2) cos(π σ),   cy + h sin(π σ))
//
// The stance moves the endpoint along the ground line (the ellipse's horizontal axis y = cy) from
// the front (cx + w/2) to the back (cx − w/2) at the constant speed w / (β T); the swing brings it
// back to the front over the upper half of the ellipse with semi-axes w/2 and h (h = the lift).
// The path is continuous at φ = 0 and φ = β. The legs move in their x–y plane, so no centre z is
// evolved.
//
// Genome, per pair of legs (the left and right leg of a pair share the values; named by the pair's
// letter: F, M, B for six legs, F, B for four): <P>.cx, <P>.cy, <P>.width, <P>.height (m), in
// that order, pair after pair, front first; then the robot's `period` (s) and `stance` (fraction
// of the cycle on the ground). Bounds (ellipseGeneBounds, docs/method.md), by layout:
//  - paper (the default): with the bounding box [x0, x1] × [y0, y1] of the endpoint's reach,
//    cx ∈ [x0, x1], cy ∈ [y0, y1], width ∈ [0, x1 − x0], height ∈ [0, y1 − y0],
//    period ∈ [0.5, 5] s, stance ∈ [0.05, 0.95];
//  - assisted: with ℓ = thigh + shin and h_paw the paw height (0 without paw), a region where the
//    path stays mostly reachable: cx ∈ [−0.1 ℓ, 0.1 ℓ], cy ∈ [−h_paw − 0.95 ℓ, −h_paw − 0.85 ℓ],
//    width ∈ [0, 0.5 ℓ], height ∈ [0.02 ℓ, 0.12 ℓ], period ∈ [0.5, 3] s, stance ∈ [0.5, 0.9].
//
// Control, every control period Δ at time t, for every leg: the IK angles q*(t + Δ) of the path
// point at t + Δ (warm-started from the previous solution q*(t); the very first solve from the
// rest pose with the knee at the middle of its range), then per joint
//   v = (q*(t + Δ) − q*(t)) / Δ  +  servoVelocity(q*(t) − q(t))           (feed-forward on)
//   v = servoVelocity(q*(t + Δ) − q(t))                                     (feed-forward off)
// limited to the motors' maximum speed. The feed-forward term carries the path's own speed, so
// the servo only removes the error (halving it every period) instead of lagging 2 Δ behind a
// moving target; it tracks better (tests/core/control/ellipse_gait_test.cpp measures both).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "leggen/control/gait.h"
#include "leggen/kinematics/planar_leg.h"

namespace leggen {

/// The half-ellipse path of one leg, in its hip frame, m.
struct EllipsePath {
  double cx = 0.0;      ///< centre x (forward), m
  double cy = 0.0;      ///< centre y (up, negative below the hip): the ground line, m
  double width = 0.0;   ///< full horizontal extent w (the stride), m
  double height = 0.0;  ///< semi-axis h above the ground line (the lift), m
};

/// The path point at `phase` ∈ [0, 1) for a stance fraction `stance` ∈ (0, 1); see above. m.
Eigen::Vector2d ellipsePathPoint(const EllipsePath& path, double stance, double phase);

/// Bounds of the Ellipse genes for a robot; see the file comment.
struct EllipseGeneBounds {
  struct Range {
    double lo, hi;
  };
  Range cx, cy, width, height;  ///< m
  Range period;                 ///< s
  Range stance;                 ///< fraction of the cycle
};
EllipseGeneBounds ellipseGeneBounds(const RobotModel& model, EllipseLayout layout);

GenomeLayout ellipseGenomeLayout(const RobotModel& model, EllipseLayout layout);

/// An Ellipse genome (checked by the caller) expanded to every leg.
struct EllipseTable {
  std::vector<EllipsePath> paths;  ///< per leg (mirrored legs share their pair's values)
  std::vector<double> offsets;     ///< per leg, phase offsets of the pattern (gait_pattern.h)
  double period = 1.0;             ///< s
  double stance = 0.5;             ///< β
};
EllipseTable expandEllipseGenome(const RobotModel& model, GaitPattern pattern,
                                 std::span<const double> genome);

/// The Ellipse controller; see the file comment. Never allocates, throws or writes NaN in
/// control(). Copyable state only (plain vectors), but owned by one walk at a time.
class EllipseController final : public GaitController {
 public:
  EllipseController(EllipseTable table, const PlanarLegGeometry& geometry, double maxSpeed,
                    double controlPeriod, bool feedForward = true);
  void control(double t, std::span<const double> angles, std::span<double> velocities) override;

  /// The path point of leg `leg` at time `t` (s), in its hip frame, m.
  Eigen::Vector2d target(int leg, double t) const;
  /// Largest IK residual (m) met so far: how far the path left the leg's reach.
  double maxResidual() const { return m_maxResidual; }

 private:
  void solveAll(double t);  // m_solved := IK of every leg's path point at t, warm-started

  EllipseTable m_table;
  PlanarLegGeometry m_geometry;
  double m_maxSpeed, m_period;
  bool m_feedForward;
  std::vector<LegAngles> m_solved;  // q*(m_solvedTime) per leg
  double m_solvedTime = 0.0;
  bool m_started = false;
  double m_maxResidual = 0.0;
};

}  // namespace leggen

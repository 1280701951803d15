#include "control/ellipse_gait.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/gait_pattern.h"
#include "control/leg_geometry.h"
#include "control/servo.h"
#include "leggen/kinematics/leg_ik.h"
#include "leggen/kinematics/leg_reach.h"

namespace leggen {

namespace {

constexpr int kGenesPerPair = 4;  // cx, cy, width, height

// The pair's name: a leg's name without its side letter ("F" of "FL", "M1" of "M1R").
std::string pairName(const LegModel& leg) { return leg.name.substr(0, leg.name.size() - 1); }

}  // namespace

Eigen::Vector2d ellipsePathPoint(const EllipsePath& path, double stance, double phase) {
  const double halfWidth = 0.5 * path.width;
  if (phase < stance) {
    // Stance: front to back along the ground line at constant speed.
    const double s = phase / stance;
    return {path.cx + halfWidth - path.width * s, path.cy};
  }
  // Swing: back to front over the upper half-ellipse.
  const double sigma = (phase - stance) / (1.0 - stance);
  const double angle = std::numbers::pi * sigma;
  return {path.cx - halfWidth * std::cos(angle), path.cy + path.height * std::sin(angle)};
}

namespace {

// The paper's layout: every ellipse the leg's whole reach allows. The centre anywhere in the
// bounding box of the endpoint's workspace, the width up to the box's width and the height up to
// its height; parts of such paths lie outside the reach, where the IK gives the closest pose.
// Cycle time and ground time are broad too: a cycle of 0.5 s to 5 s, a foot on the ground for
// 5 % to 95 % of it (less than half leaves a trot without support for a while: evolution decides).
EllipseGeneBounds paperEllipseBounds(const RobotModel& model) {
  const LegReach reach = computeLegReach(makeLegGeometry(model));
  auto range = [](double lo, double hi) {
    return EllipseGeneBounds::Range{roundToNanometre(lo), roundToNanometre(hi)};
  };
  EllipseGeneBounds b;
  b.cx = range(reach.p_HMin.x(), reach.p_HMax.x());
  b.cy = range(reach.p_HMin.y(), reach.p_HMax.y());
  b.width = range(0.0, reach.p_HMax.x() - reach.p_HMin.x());
  b.height = range(0.0, reach.p_HMax.y() - reach.p_HMin.y());
  b.period = {0.5, 5.0};
  b.stance = {0.05, 0.95};
  return b;
}

// The assisted layout: a region pre-shaped so that nearly every path is reachable.
EllipseGeneBounds assistedEllipseBounds(const RobotModel& model) {
  // ℓ: hip to the lower end of the shin with the leg straight; the paw (3-joint legs, kept level)
  // only shifts the endpoint down by its height. For the paper's legs (ℓ = 0.30 m, hip ±45°, knee
  // [−90°, 15°]) the shin's end reaches, at a depth d·ℓ below the hip, every x with
  // |x| <= sqrt(1 − d²) ℓ (0.31 ℓ at d = 0.95, 0.53 ℓ at d = 0.85), no higher than 0.71 ℓ
  // below the hip near x = 0 (knee at −90°), and ahead of the hip only as high as the hip's 45°
  // allows with the knee bent. Hence:
  //  - cy: the ground line 0.85 ℓ to 0.95 ℓ below the hip: the feet well below the hip, legs
  //    nearly straight in stance (the body at 85–95 % of its standing height);
  //  - cx within ±0.1 ℓ and width up to 0.5 ℓ: |cx| + w/2 <= 0.35 ℓ, within the reach at
  //    every depth but the deepest corner;
  //  - height (the lift) 0.02 ℓ to 0.12 ℓ: the top of the swing, at least 0.73 ℓ below the hip,
  //    stays under the 0.71 ℓ ceiling.
  // Measured over 2000 uniform random genomes: 92 % of the paths are reachable everywhere
  // (within 1 mm); no stance point and 2 % of the swing points are not (all in the front half of
  // high swings, where the bent knee would need the hip beyond 45°; up to 2 cm away, where the
  // IK gives the closest reachable pose).
  const double l = model.thighLength() + model.shinLength();
  const double paw = model.pawHeight();
  EllipseGeneBounds b;
  auto range = [](double lo, double hi) {
    return EllipseGeneBounds::Range{roundToNanometre(lo), roundToNanometre(hi)};
  };
  b.cx = range(-0.1 * l, 0.1 * l);
  b.cy = range(-paw - 0.95 * l, -paw - 0.85 * l);
  b.width = range(0.0, 0.5 * l);
  b.height = range(0.02 * l, 0.12 * l);
  // The cycle: 0.5 s (two strides a second; shorter cycles outrun the motors) to 3 s. Stance:
  // from half the cycle (two of four feet down in a trot; less leaves the robot without support)
  // to 0.9 (the swing then takes a tenth of the cycle, already faster than the motors for short
  // periods and wide strides, where the foot lags behind its path: about 15 % of uniform random
  // genomes ask some joint for more than 6 rad/s somewhere in the swing).
  b.period = {0.5, 3.0};
  b.stance = {0.5, 0.9};
  return b;
}

}  // namespace

EllipseGeneBounds ellipseGeneBounds(const RobotModel& model, EllipseLayout layout) {
  return layout == EllipseLayout::Paper ? paperEllipseBounds(model) : assistedEllipseBounds(model);
}

GenomeLayout ellipseGenomeLayout(const RobotModel& model, EllipseLayout bounds) {
  const EllipseGeneBounds b = ellipseGeneBounds(model, bounds);
  GenomeLayout layout;
  for (const LegModel& leg : model.legs()) {
    if (leg.side != Side::Left) continue;  // one set of genes per pair
    const std::string pair = pairName(leg);
    const std::string legs = "legs " + leg.name + " and " + model.legs()[leg.mirror].name;
    layout.push_back(
        {pair + ".cx", b.cx.lo, b.cx.hi, "m", "ellipse centre x (forward of the hip) of " + legs});
    layout.push_back({pair + ".cy", b.cy.lo, b.cy.hi, "m",
                      "ellipse centre y (below the hip): the ground line of the stance, " + legs});
    layout.push_back({pair + ".width", b.width.lo, b.width.hi, "m",
                      "ellipse width: the stride along the ground line, " + legs});
    layout.push_back({pair + ".height", b.height.lo, b.height.hi, "m",
                      "ellipse half-height: the lift of the swing above the ground line, " + legs});
  }
  layout.push_back({"period", b.period.lo, b.period.hi, "s", "duration of one gait cycle"});
  layout.push_back({"stance", b.stance.lo, b.stance.hi, "",
                    "fraction of the cycle a foot spends on the ground line (the rest is the "
                    "swing)"});
  return layout;
}

EllipseTable expandEllipseGenome(const RobotModel& model, GaitPattern pattern,
                                 std::span<const double> genome) {
  EllipseTable table;
  table.paths.resize(model.legCount());
  for (const LegModel& leg : model.legs()) {
    const std::span<const double> genes = genome.subspan(kGenesPerPair * leg.pair, kGenesPerPair);
    table.paths[&leg - model.legs().data()] = {genes[0], genes[1], genes[2], genes[3]};
  }
  const std::size_t robotGenes = kGenesPerPair * (model.legCount() / 2);
  table.period = genome[robotGenes];
  table.stance = genome[robotGenes + 1];
  table.offsets = gaitPhaseOffsets(pattern, model.legCount());
  return table;
}

EllipseController::EllipseController(EllipseTable table, const PlanarLegGeometry& geometry, double maxSpeed,
                                     double controlPeriod, bool feedForward)
    : m_table(std::move(table)),
      m_geometry(geometry),
      m_maxSpeed(maxSpeed),
      m_period(controlPeriod),
      m_feedForward(feedForward),
      m_solved(m_table.paths.size(), ikStartPose(geometry)) {}

Eigen::Vector2d EllipseController::target(int leg, double t) const {
  const double phase = legPhase(t, m_table.period, m_table.offsets[leg]);
  return ellipsePathPoint(m_table.paths[leg], m_table.stance, phase);
}

void EllipseController::solveAll(double t) {
  for (std::size_t l = 0; l < m_solved.size(); ++l) {
    const IkResult ik = solveLegIk(m_geometry, target(static_cast<int>(l), t), m_solved[l]);
    m_solved[l] = ik.angles;
    m_maxResidual = std::max(m_maxResidual, ik.residual);
  }
  m_solvedTime = t;
}

void EllipseController::control(double t, std::span<const double> angles, std::span<double> velocities) {
  // q*(t): normally solved by the previous call (for its t + Δ); solved afresh on the first call
  // or when the calls do not come one control period apart.
  if (!m_started || std::abs(t - m_solvedTime) > 1e-9 * std::max(1.0, std::abs(t))) solveAll(t);
  m_started = true;
  const double next = t + m_period;
  for (std::size_t l = 0; l < m_solved.size(); ++l) {
    // q*(t + Δ), warm-started from q*(t).
    const LegAngles now = m_solved[l];
    const IkResult ik = solveLegIk(m_geometry, target(static_cast<int>(l), next), now);
    m_maxResidual = std::max(m_maxResidual, ik.residual);
    const double goal[2] = {ik.angles.hip, ik.angles.knee};
    const double current[2] = {now.hip, now.knee};
    for (int j = 0; j < 2; ++j) {
      const double q = angles[2 * l + j];
      double v = m_feedForward
                     ? (goal[j] - current[j]) / m_period + servoVelocity(current[j] - q, m_maxSpeed, m_period)
                     : servoVelocity(goal[j] - q, m_maxSpeed, m_period);
      v = std::clamp(v, -m_maxSpeed, m_maxSpeed);
      // A non-finite encoder reading (never from a sane walk) must not become a command.
      velocities[2 * l + j] = std::isfinite(v) ? v : 0.0;
    }
    m_solved[l] = ik.angles;
  }
  m_solvedTime = next;
}

}  // namespace leggen

#include "kinematics/extreme_pose.h"

#include "kinematics/leg_math.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace leggen::kin {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Objective values closer than this (m) count as equal; the pose nearer the hint then wins.
constexpr double kTie = 1e-12;
// A closed-form candidate this far (rad) outside a limit is still taken (and clamped onto it).
constexpr double kLimitSlack = 1e-9;

// One range of s = hip + knee on which p = offset + l1 u(hip) + link u(s + phase).
struct Region {
  double sLo = -kInf;                                // rad
  double sHi = kInf;                                 // rad
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // o_k, m
  double link = 0.0;                                 // L_k, m
  double phase = 0.0;                                // δ_k, rad
};

struct Regions {
  std::array<Region, 3> items;
  int count = 0;
};

// Shin plus a paw held at a fixed ankle angle: l2 u(s) + h u(s + ankle) = L u(s + δ).
Region clampedRegion(double l2, double h, double ankle, double sLo, double sHi) {
  const Eigen::Vector2d w(h * std::sin(ankle), -l2 - h * std::cos(ankle));
  Region region;
  region.sLo = sLo;
  region.sHi = sHi;
  region.link = length(w);
  region.phase = angleFromDown(w);
  return region;
}

Regions makeRegions(const PlanarLegGeometry& geometry) {
  Regions regions;
  const double l2 = geometry.shinLength;
  if (!geometry.paw) {
    regions.items[0].link = l2;
    regions.count = 1;
    return regions;
  }
  const double h = geometry.paw->height;
  const double lo = geometry.paw->ankleLimits.lo;
  const double hi = geometry.paw->ankleLimits.hi;
  // s <= −hi: ankle clamped at hi; −hi <= s <= −lo: paw level; s >= −lo: ankle clamped at lo.
  regions.items[0] = clampedRegion(l2, h, hi, -kInf, -hi);
  regions.items[1].sLo = -hi;
  regions.items[1].sHi = -lo;
  regions.items[1].offset = Eigen::Vector2d(0.0, -h);
  regions.items[1].link = l2;
  regions.items[2] = clampedRegion(l2, h, lo, -lo, kInf);
  regions.count = 3;
  return regions;
}

// A line through joint space: hip = hip0 + hipRate τ, knee = knee0 + kneeRate τ.
struct Line {
  double hip0, hipRate, knee0, kneeRate;
};

// x mod 2π in [0, 2π).
double wrapPositive(double x) {
  const double r = std::fmod(x, kTwoPi);
  return r < 0.0 ? r + kTwoPi : r;
}

class Search {
 public:
  Search(const PlanarLegGeometry& geometry, const PoseObjective& objective, double hintHip, double hintKnee)
      : m_geometry(geometry), m_objective(objective), m_hintHip(hintHip), m_hintKnee(hintKnee) {}

  const ExtremePose& best() const { return m_best; }

  // Scores one pose (clamped into the limits) with the true forward kinematics.
  void consider(double hip, double knee) {
    hip = clampTo(hip, m_geometry.hipLimits.lo, m_geometry.hipLimits.hi);
    knee = clampTo(knee, m_geometry.kneeLimits.lo, m_geometry.kneeLimits.hi);
    const Eigen::Vector2d p = footAndJacobian(m_geometry, hip, knee, nullptr);
    const double value = objectiveValue(p);
    const double cost = m_objective.kind == PoseObjective::Kind::NearestTo ? value : -value;
    const double dHip = hip - m_hintHip, dKnee = knee - m_hintKnee;
    const double distance = dHip * dHip + dKnee * dKnee;  // rad²
    const bool better = cost < m_cost - kTie || (cost <= m_cost + kTie && distance < m_distance);
    if (!m_found || better) {
      m_found = true;
      m_cost = cost;
      m_distance = distance;
      m_best = {hip, knee, p, value};
    }
  }

  // The arc p = centre + r u(τ + phase), τ in [τLo, τHi], traced by `line`: its two ends and
  // the point where the objective is best on the full circle, if it lies on the arc.
  void considerArc(const Eigen::Vector2d& centre, double phase, double tauLo, double tauHi,
                   const Line& line) {
    if (!(tauLo <= tauHi)) return;
    considerOnLine(line, tauLo);
    considerOnLine(line, tauHi);
    const Eigen::Vector2d v = preferredDirection(centre);
    if (v.x() == 0.0 && v.y() == 0.0) return;  // every point of the circle scores the same
    const double tau = tauLo + wrapPositive(angleFromDown(v) - phase - tauLo);
    if (tau <= tauHi) considerOnLine(line, tau);
  }

  // Closed-form two-link solutions reaching the point exactly in `region` (NearestTo only).
  void considerExactReach(const Region& region) {
    const double l1 = m_geometry.thighLength;
    const double link = region.link;
    const Eigen::Vector2d target = m_objective.point - region.offset;
    const double d = length(target);
    if (!(link > 0.0) || !(d > 0.0)) return;  // covered by the folded line and the boundary
    const double cosBend = (d * d - l1 * l1 - link * link) / (2.0 * l1 * link);
    if (!(std::abs(cosBend) <= 1.0)) return;  // out of reach (or overflow): not an exact hit
    for (const double sign : {1.0, -1.0}) {
      const double bend = sign * std::acos(cosBend);  // relative angle of the effective link
      const double hip =
          angleFromDown(target) - std::atan2(link * std::sin(bend), l1 + link * std::cos(bend));
      considerWithinLimits(hip, bend - region.phase);
    }
  }

 private:
  double objectiveValue(const Eigen::Vector2d& p) const {
    switch (m_objective.kind) {
      case PoseObjective::Kind::NearestTo:
      case PoseObjective::Kind::FarthestFrom: return length(p - m_objective.point);
      case PoseObjective::Kind::FarthestAlong: return m_objective.point.dot(p);
    }
    return 0.0;
  }

  // The direction from the centre of a circle towards its best point for the objective.
  Eigen::Vector2d preferredDirection(const Eigen::Vector2d& centre) const {
    switch (m_objective.kind) {
      case PoseObjective::Kind::NearestTo: return m_objective.point - centre;
      case PoseObjective::Kind::FarthestFrom: return centre - m_objective.point;
      case PoseObjective::Kind::FarthestAlong: return m_objective.point;
    }
    return Eigen::Vector2d::Zero();
  }

  void considerOnLine(const Line& line, double tau) {
    consider(line.hip0 + line.hipRate * tau, line.knee0 + line.kneeRate * tau);
  }

  // Tries the 2π shifts of (hip, knee) that land within the limits.
  void considerWithinLimits(double hip, double knee) {
    const JointLimits& hipLimits = m_geometry.hipLimits;
    const JointLimits& kneeLimits = m_geometry.kneeLimits;
    for (int m1 = -1; m1 <= 1; ++m1) {
      const double h = hip + m1 * kTwoPi;
      if (h < hipLimits.lo - kLimitSlack || h > hipLimits.hi + kLimitSlack) continue;
      for (int m2 = -1; m2 <= 1; ++m2) {
        const double k = knee + m2 * kTwoPi;
        if (k < kneeLimits.lo - kLimitSlack || k > kneeLimits.hi + kLimitSlack) continue;
        consider(h, k);
      }
    }
  }

  const PlanarLegGeometry& m_geometry;
  PoseObjective m_objective;
  double m_hintHip;
  double m_hintKnee;
  bool m_found = false;
  double m_cost = kInf;
  double m_distance = kInf;
  ExtremePose m_best;
};

// Hip held at `hip`, knee free: in each region an arc about o_k + l1 u(hip) of radius L_k.
void searchHipFixed(Search& search, const PlanarLegGeometry& geometry, const Regions& regions, double hip) {
  const JointLimits& knee = geometry.kneeLimits;
  for (int k = 0; k < regions.count; ++k) {
    const Region& region = regions.items[k];
    const Eigen::Vector2d centre = region.offset + geometry.thighLength * down(hip);
    const double tauLo = std::max(knee.lo, region.sLo - hip);
    const double tauHi = std::min(knee.hi, region.sHi - hip);
    search.considerArc(centre, hip + region.phase, tauLo, tauHi, {hip, 0.0, 0.0, 1.0});
  }
}

// Knee held at `knee`, hip free, within region k: an arc about o_k, since
// p = o_k + R(hip) [(0, −l1) + L_k u(knee + δ_k)].
void searchKneeFixedInRegion(Search& search, const PlanarLegGeometry& geometry, const Region& region,
                             double knee) {
  const JointLimits& hip = geometry.hipLimits;
  const Eigen::Vector2d arm =
      Eigen::Vector2d(0.0, -geometry.thighLength) + region.link * down(knee + region.phase);
  const double tauLo = std::max(hip.lo, region.sLo - knee);
  const double tauHi = std::min(hip.hi, region.sHi - knee);
  search.considerArc(region.offset, angleFromDown(arm), tauLo, tauHi, {0.0, 1.0, knee, 0.0});
}

// s = hip + knee held at `s` (a region switch), hip free: an arc of radius l1 about the shin and
// paw's fixed contribution g(s).
void searchShinFixed(Search& search, const PlanarLegGeometry& geometry, double s) {
  const double l1 = geometry.thighLength;
  const Eigen::Vector2d centre = footAndJacobian(geometry, 0.0, s, nullptr) - l1 * down(0.0);
  const double tauLo = std::max(geometry.hipLimits.lo, s - geometry.kneeLimits.hi);
  const double tauHi = std::min(geometry.hipLimits.hi, s - geometry.kneeLimits.lo);
  search.considerArc(centre, 0.0, tauLo, tauHi, {0.0, 1.0, s, -1.0});
}

}  // namespace

ExtremePose findExtremePose(const PlanarLegGeometry& geometry, const PoseObjective& objective, double hintHip,
                            double hintKnee) {
  const Regions regions = makeRegions(geometry);
  const JointLimits& hip = geometry.hipLimits;
  const JointLimits& knee = geometry.kneeLimits;
  Search search(geometry, objective, hintHip, hintKnee);

  // Interior of each region: exact reach.
  if (objective.kind == PoseObjective::Kind::NearestTo) {
    for (int k = 0; k < regions.count; ++k) search.considerExactReach(regions.items[k]);
  }

  // Interior of each region: effective arm stretched or folded (knee + δ_k ≡ 0 mod π).
  for (int k = 0; k < regions.count; ++k) {
    const Region& region = regions.items[k];
    const double mLo = std::ceil((knee.lo + region.phase) / kPi);
    const double mHi = std::floor((knee.hi + region.phase) / kPi);
    for (double m = mLo; m <= mHi; m += 1.0) {
      searchKneeFixedInRegion(search, geometry, region, m * kPi - region.phase);
    }
  }

  // Boundary: hip at a limit, knee at a limit, and (3-joint legs) the ankle's switch lines.
  searchHipFixed(search, geometry, regions, hip.lo);
  searchHipFixed(search, geometry, regions, hip.hi);
  for (const double kneeLimit : {knee.lo, knee.hi}) {
    for (int k = 0; k < regions.count; ++k) {
      searchKneeFixedInRegion(search, geometry, regions.items[k], kneeLimit);
    }
  }
  if (geometry.paw) {
    searchShinFixed(search, geometry, -geometry.paw->ankleLimits.hi);
    searchShinFixed(search, geometry, -geometry.paw->ankleLimits.lo);
  }
  return search.best();
}

}  // namespace leggen::kin

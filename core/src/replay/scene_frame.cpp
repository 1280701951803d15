#include "leggen/replay/scene_frame.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "leggen/sim/start_height.h"

namespace leggen {
namespace {

using V3 = std::array<double, 3>;

// Rotates v by the inverse of unit quaternion q (w, x, y, z): world → part frame.
V3 rotateInverse(const std::array<double, 4>& q, const V3& v) {
  const double w = q[0], x = -q[1], y = -q[2], z = -q[3];
  // t = 2 · (q.xyz × v); v' = v + w t + q.xyz × t
  const V3 t{2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])};
  return {v[0] + w * t[0] + (y * t[2] - z * t[1]), v[1] + w * t[1] + (z * t[0] - x * t[2]),
          v[2] + w * t[2] + (x * t[1] - y * t[0])};
}

}  // namespace

SceneFrame restFrame(const RobotModel& model) { return restFrame(model, WorldSpec{}); }

SceneFrame restFrame(const RobotModel& model, const WorldSpec& world) {
  SceneFrame f;
  f.parts = restPose(model, world);
  const std::vector<RobotPart> parts = robotParts(model);
  // The endpoint of each leg is its last part (shin or paw); at rest it is just above the ground.
  f.p_WEndpoint.assign(model.legCount(), {0, 0, 0});
  f.touching.assign(model.legCount(), 0);
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].leg >= 0) f.p_WEndpoint[parts[i].leg] = f.parts[i].p_W;
  return f;
}

int pickPart(const std::vector<RobotPart>& parts, const std::vector<PartPose>& poses, const V3& origin,
             const V3& direction, double* hitDistance) {
  int best = -1;
  double bestT = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < parts.size() && i < poses.size(); ++i) {
    // The ray in the part's frame, then the slab test against the box.
    const V3 rel{origin[0] - poses[i].p_W[0], origin[1] - poses[i].p_W[1], origin[2] - poses[i].p_W[2]};
    const V3 o = rotateInverse(poses[i].q_W, rel);
    const V3 d = rotateInverse(poses[i].q_W, direction);
    double tMin = 0.0, tMax = std::numeric_limits<double>::infinity();
    bool hit = true;
    for (int a = 0; a < 3 && hit; ++a) {
      const double half = 0.5 * parts[i].size[a];
      if (std::abs(d[a]) < 1e-12) {
        hit = std::abs(o[a]) <= half;
        continue;
      }
      double t0 = (-half - o[a]) / d[a], t1 = (half - o[a]) / d[a];
      if (t0 > t1) std::swap(t0, t1);
      tMin = std::max(tMin, t0);
      tMax = std::min(tMax, t1);
      hit = tMin <= tMax;
    }
    if (hit && tMin < bestT) {
      bestT = tMin;
      best = static_cast<int>(i);
    }
  }
  if (hitDistance) *hitDistance = bestT;
  return best;
}

std::string describePart(const RobotPart& part) {
  char text[160];
  std::snprintf(text, sizeof text, "%s: %.3f \u00d7 %.3f \u00d7 %.3f m", part.name.c_str(), part.size[0],
                part.size[1], part.size[2]);
  return text;
}

}  // namespace leggen

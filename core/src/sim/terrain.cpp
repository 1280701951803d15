#include "leggen/sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "leggen/common/assert.h"
#include "leggen/common/rng.h"

namespace leggen {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// Smoothstep weight: 0 at 0, 1 at 1, flat at both ends, so the heights' slope is continuous at
// the lattice points.
double smooth(double t) { return t * t * (3.0 - 2.0 * t); }

// Seeded value noise: uniform values in [0, 1) at the lattice points (every `wavelength`),
// blended by smoothstep; sampled four times per wavelength, times `amplitude`.
TerrainHeightfield roughGround(const GroundSpec& g) {
  constexpr int kSamplesPerWavelength = 4;
  TerrainHeightfield hf;
  hf.x0 = g.x[0];
  hf.z0 = g.z[0];
  hf.spacing = g.wavelength / kSamplesPerWavelength;
  hf.nx = static_cast<int>(std::floor((g.x[1] - g.x[0]) / hf.spacing + 1e-9)) + 1;
  hf.nz = static_cast<int>(std::floor((g.z[1] - g.z[0]) / hf.spacing + 1e-9)) + 1;
  const int lx = (hf.nx - 1) / kSamplesPerWavelength + 2, lz = (hf.nz - 1) / kSamplesPerWavelength + 2;
  Rng rng(static_cast<std::uint64_t>(g.seed));
  std::vector<double> lattice(static_cast<std::size_t>(lx) * lz);
  for (double& v : lattice) v = rng.uniform();
  auto node = [&](int i, int k) { return lattice[static_cast<std::size_t>(k) * lx + i]; };
  hf.heights.resize(static_cast<std::size_t>(hf.nx) * hf.nz);
  for (int k = 0; k < hf.nz; ++k) {
    const int b = k / kSamplesPerWavelength;
    const double wz = smooth(static_cast<double>(k % kSamplesPerWavelength) / kSamplesPerWavelength);
    for (int i = 0; i < hf.nx; ++i) {
      const int a = i / kSamplesPerWavelength;
      const double wx = smooth(static_cast<double>(i % kSamplesPerWavelength) / kSamplesPerWavelength);
      const double low = node(a, b) + (node(a + 1, b) - node(a, b)) * wx;
      const double high = node(a, b + 1) + (node(a + 1, b + 1) - node(a, b + 1)) * wx;
      hf.heights[static_cast<std::size_t>(k) * hf.nx + i] = g.amplitude * (low + (high - low) * wz);
    }
  }
  const auto [lo, hi] = std::minmax_element(hf.heights.begin(), hf.heights.end());
  hf.minHeight = *lo;
  hf.maxHeight = *hi;
  return hf;
}

}  // namespace

bool TerrainBox::covers(double x, double z) const {
  // The point in the box's own frame: the inverse of the turn about +y.
  const double dx = x - centre[0], dz = z - centre[2];
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double u = c * dx - s * dz, w = s * dx + c * dz;
  return std::fabs(u) <= size[0] / 2.0 && std::fabs(w) <= size[2] / 2.0;
}

double TerrainHeightfield::at(double x, double z) const {
  const double u = (x - x0) / spacing, v = (z - z0) / spacing;
  if (!(u >= 0.0 && v >= 0.0 && u <= nx - 1 && v <= nz - 1)) return 0.0;
  const int i = std::min(static_cast<int>(u), nx - 2), k = std::min(static_cast<int>(v), nz - 2);
  const double dx = u - i, dz = v - k;
  auto h = [&](int a, int b) { return heights[static_cast<std::size_t>(b) * nx + a]; };
  // ODE's triangles: (i, k), (i + 1, k), (i, k + 1) below the diagonal, (i + 1, k + 1) above.
  if (dx + dz <= 1.0) return h(i, k) + (h(i + 1, k) - h(i, k)) * dx + (h(i, k + 1) - h(i, k)) * dz;
  return h(i + 1, k + 1) + (h(i + 1, k) - h(i + 1, k + 1)) * (1.0 - dz) +
         (h(i, k + 1) - h(i + 1, k + 1)) * (1.0 - dx);
}

Terrain::Terrain(const WorldSpec& world) {
  const GroundSpec& g = world.ground;
  if (g.kind == GroundKind::Slope) {
    const double a = radians(g.angleDeg);
    m_normal = {-std::sin(a), std::cos(a), 0.0};
    m_slopeTan = std::tan(a);
  } else if (g.kind == GroundKind::Rough) {
    m_heightfield = roughGround(g);
  }
  for (const FeatureSpec& f : world.features) {
    switch (f.kind) {
      case FeatureKind::Steps:
        for (int i = 0; i < f.count; ++i) {
          const double from = f.startX + i * f.depth;
          const double to = i + 1 == f.count ? std::max(kStepsEndX, from + f.depth) : from + f.depth;
          addBox((from + to) / 2.0, 0.0, to - from, f.width, (i + 1) * f.height, 0.0);
        }
        break;
      case FeatureKind::Obstacles:
        if (!f.boxes.empty()) {
          for (const ObstacleBox& b : f.boxes)
            addBox(b.at[0], b.at[1], b.size[0], b.size[2], b.size[1], radians(b.yawDeg));
        } else {
          Rng rng(static_cast<std::uint64_t>(f.seed));
          for (int i = 0; i < f.count; ++i) {
            const double x = rng.uniform(f.x[0], f.x[1]);
            const double z = rng.uniform(f.z[0], f.z[1]);
            const double yaw = rng.uniform(0.0, std::numbers::pi / 2.0);
            addBox(x, z, f.size[0], f.size[2], f.size[1], yaw);
          }
        }
        break;
      case FeatureKind::FrictionPatch:
        m_patches.push_back({f.x[0], f.x[1], f.z[0], f.z[1], f.friction});
        break;
    }
  }
}

double Terrain::baseHeight(double x, double z) const {
  if (m_heightfield) return m_heightfield->at(x, z);
  return m_slopeTan == 0.0 ? 0.0 : x * m_slopeTan;
}

double Terrain::lowestBaseUnder(const TerrainBox& b) const {
  if (m_heightfield) return std::min(0.0, m_heightfield->minHeight);
  // A plane: its lowest point over the footprint is at a corner.
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  double lowest = baseHeight(b.centre[0], b.centre[2]);
  for (double su : {-0.5, 0.5})
    for (double sw : {-0.5, 0.5}) {
      const double u = su * b.size[0], w = sw * b.size[2];
      lowest = std::min(lowest, baseHeight(b.centre[0] + u * c + w * s, b.centre[2] - u * s + w * c));
    }
  return lowest;
}

void Terrain::addBox(double x, double z, double sx, double sz, double heightAboveGround, double yaw) {
  TerrainBox b;
  b.centre = {x, 0.0, z};
  b.size = {sx, 0.0, sz};
  b.yaw = yaw;
  const double top = baseHeight(x, z) + heightAboveGround;
  const double bottom = lowestBaseUnder(b) - kBoxFooting;
  b.size[1] = top - bottom;
  b.centre[1] = (top + bottom) / 2.0;
  m_boxes.push_back(b);
}

double Terrain::heightAt(double x, double z) const {
  double h = baseHeight(x, z);
  for (const TerrainBox& b : m_boxes)
    if (b.covers(x, z)) h = std::max(h, b.top());
  return h;
}

double Terrain::highestOver(double x0, double x1, double z0, double z1) const {
  LEG_ASSERT(x0 <= x1 && z0 <= z1, "an empty rectangle");
  constexpr double kStep = 0.005;
  const int nx = static_cast<int>(std::ceil((x1 - x0) / kStep)),
            nz = static_cast<int>(std::ceil((z1 - z0) / kStep));
  double highest = heightAt(x0, z0);
  for (int i = 0; i <= nx; ++i)
    for (int k = 0; k <= nz; ++k)
      highest = std::max(highest, heightAt(std::min(x0 + i * kStep, x1), std::min(z0 + k * kStep, z1)));
  // A box narrower than the sampling could fall between samples: take its top if its centre lies
  // inside (enough for placing a robot; the walk settles onto the rest).
  for (const TerrainBox& b : m_boxes)
    if (b.centre[0] >= x0 && b.centre[0] <= x1 && b.centre[2] >= z0 && b.centre[2] <= z1)
      highest = std::max(highest, b.top());
  return highest;
}

double Terrain::frictionAt(double x, double z, double robot) const {
  double mu = robot;
  for (const FrictionRegion& p : m_patches)
    if (p.covers(x, z)) mu = p.friction;
  return mu;
}

}  // namespace leggen

// The ground of a world (leggen/sim/world_spec.h) made concrete: the plane's normal, the rough
// ground's heights, every box (steps and obstacles) placed, and the friction patches. Built once
// from a checked WorldSpec; every random draw (heights, obstacle places) comes from the world's
// seeds through leggen::Rng, so the same file gives the same terrain everywhere. The walk turns it
// into ODE geoms (src/sim/ode_world.h); heightAt() is the same surface, for placing and checking.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "leggen/sim/world_spec.h"

namespace leggen {

/// A static box: centre, full size (x, y, z) and a turn about the vertical (rad; a point
/// (u, w) of the box's own x–z plane lies at centre + (u cos yaw + w sin yaw, −u sin yaw + w cos
/// yaw) as ODE's rotation about +y puts it).
struct TerrainBox {
  std::array<double, 3> centre{};
  std::array<double, 3> size{};
  double yaw = 0.0;
  double top() const { return centre[1] + size[1] / 2.0; }
  bool covers(double x, double z) const;  ///< (x, z) within the box's footprint
};

/// Heights on a square grid: sample (i, k) at x = x0 + i·spacing, z = z0 + k·spacing, stored at
/// heights[k·nx + i]. Between samples the surface is ODE's: each cell split into two triangles by
/// the diagonal from (i + 1, k) to (i, k + 1).
struct TerrainHeightfield {
  double x0 = 0.0, z0 = 0.0, spacing = 0.05;
  int nx = 0, nz = 0;
  std::vector<double> heights;
  double minHeight = 0.0, maxHeight = 0.0;
  double width() const { return (nx - 1) * spacing; }  ///< along x, m
  double depth() const { return (nz - 1) * spacing; }  ///< along z, m
  /// The surface at (x, z); 0 outside the grid.
  double at(double x, double z) const;
};

/// A region x0 ≤ x ≤ x1, z0 ≤ z ≤ z1 of the ground with its own friction coefficient.
struct FrictionRegion {
  double x0, x1, z0, z1, friction;
  bool covers(double x, double z) const { return x >= x0 && x <= x1 && z >= z0 && z <= z1; }
};

class Terrain {
 public:
  /// Precondition: checkWorld(world) passes.
  explicit Terrain(const WorldSpec& world);

  /// The ground plane's unit normal (tilted for a slope; the plane goes through the origin).
  const std::array<double, 3>& groundNormal() const { return m_normal; }
  const std::optional<TerrainHeightfield>& heightfield() const { return m_heightfield; }
  const std::vector<TerrainBox>& boxes() const { return m_boxes; }
  const std::vector<FrictionRegion>& frictionPatches() const { return m_patches; }

  /// The base ground's height at (x, z): the plane, or the rough ground's surface.
  double baseHeight(double x, double z) const;
  /// The top of everything at (x, z): the base ground or a box standing on it.
  double heightAt(double x, double z) const;
  /// The highest point of the surface over the rectangle [x0, x1] × [z0, z1]: sampled every
  /// 5 mm, and the top of every box whose centre lies inside it (for placing a robot).
  double highestOver(double x0, double x1, double z0, double z1) const;
  /// The friction coefficient at (x, z): the last friction patch that covers it, else `robot`.
  double frictionAt(double x, double z, double robot) const;

  /// How far a box's geom reaches below the lowest base ground under it, m: no gap shows below a
  /// box standing on a slope or on rough ground.
  static constexpr double kBoxFooting = 0.05;
  /// The heightfield's solid thickness below its lowest sample (ODE's `thickness`), m.
  static constexpr double kHeightfieldThickness = 0.2;

 private:
  void addBox(double x, double z, double sx, double sz, double heightAboveGround, double yaw);
  double lowestBaseUnder(const TerrainBox& footprint) const;

  std::array<double, 3> m_normal{0.0, 1.0, 0.0};
  double m_slopeTan = 0.0;  // rise per metre along x
  std::optional<TerrainHeightfield> m_heightfield;
  std::vector<TerrainBox> m_boxes;
  std::vector<FrictionRegion> m_patches;
};

}  // namespace leggen

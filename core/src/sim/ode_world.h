// An ODE world with its own threading object, a contact group, a ground plane and any terrain,
// owned RAII.
#pragma once

#include <ode/ode.h>

#include <array>
#include <vector>

#include "leggen/sim/terrain.h"
#include "sim/contact_model.h"

namespace leggen::sim {

/// Owns one dWorld (with its own self-threaded implementation, so worlds in different threads
/// never share ODE's threading object), the contact joint group, the ground plane, the terrain's
/// static geoms (addTerrain) and every geom registered with it. Not copyable or movable: bodies
/// and geoms point into it.
class OdeWorld {
 public:
  /// Gravity in m/s² along −y; the world's ERP/CFM from a spring–damper (kp, kd) at step h.
  /// `groundNormal` (unit) tilts the ground plane through the origin (default flat, +y).
  OdeWorld(double gravity, double kp, double kd, double h,
           const std::array<double, 3>& groundNormal = {0.0, 1.0, 0.0});
  ~OdeWorld();
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  dWorldID id() const { return m_world; }
  dGeomID ground() const { return m_ground; }

  /// A box geom attached to `body`, owned by the world. Geoms are not in any space: the walk
  /// collides each of them with the ground directly, the only pairs that can touch.
  dGeomID addBox(dBodyID body, const std::array<double, 3>& size);

  /// Collides `geom` (one added by addBox) with the ground and adds up to `maxContacts` contact
  /// joints with the given surface. Returns the number of contacts made. At most 8 contacts.
  /// With `frictionAlongSlip`, each contact's first friction direction follows its slip velocity
  /// (or, while it sticks, the part's friction force of the step before), so the friction pyramid
  /// meets a load with the same bound μN in every direction; without, ODE's fixed directions,
  /// which resist a diagonal load with up to √2 μN.
  int collideWithGround(dGeomID geom, const dSurfaceParameters& surface, int maxContacts,
                        bool frictionAlongSlip);

  /// Adds the terrain's static geoms (the rough ground's heightfield, every box) and its friction
  /// patches (their μ times `frictionScale`, as the robot's is). The ground plane stays (its
  /// normal is the constructor's: give it the terrain's groundNormal()). Call once, before the
  /// first collideWithTerrain.
  void addTerrain(const Terrain& terrain, double frictionScale);

  /// collideWithGround against the plane and every terrain geom a part's bounding sphere can
  /// reach, up to `maxContacts` contacts per pair and kMaxContacts in all. Each contact's μ is
  /// the friction patch's where the contact point lies (the last patch covering it), else the
  /// surface's.
  int collideWithTerrain(dGeomID geom, const dSurfaceParameters& surface, int maxContacts,
                         bool frictionAlongSlip);
  /// Has ODE's heightfield collider size its buffers, once, for parts up to `partDiameter` (m)
  /// across in any pose, so that they do not grow during a walk (the collider enlarges them
  /// whenever a part covers more cells than before). Changes no contact. No-op without a
  /// heightfield.
  void prepareHeightfield(double partDiameter);
  /// The terrain's static geoms (for tests), in addTerrain's order: the heightfield, then the boxes.
  std::vector<dGeomID> terrainGeoms() const;

  /// Steps the world by h seconds with dWorldStep or, if iterations > 0, dWorldQuickStep, then
  /// removes this step's contact joints. Throws OdeError if ODE fails inside the step; the world
  /// may then only be destroyed.
  void step(double h, int quickStepIterations);

  static constexpr int kMaxContacts = 8;

 private:
  // One part's contacts with the ground in the current step, and the direction of the friction
  // force they made in the step before (a unit vector in the contact plane).
  struct GroundContacts {
    std::array<dJointFeedback, kMaxContacts> feedback{};
    int count = 0;  // contacts whose feedback is recorded this step
    std::array<double, 3> normal{0.0, 1.0, 0.0};
    std::array<double, 3> friction{1.0, 0.0, 0.0};
    bool hasFriction = false;
  };

  struct TerrainGeom {
    dGeomID geom;
    std::array<double, 6> aabb;  // min x, max x, min y, max y, min z, max z
  };

  void alignFriction(dContact& contact, dBodyID body, const GroundContacts& record) const;
  // Adds up to `room` contacts of `geom` (on `body`) with `other` after the `first` already made.
  int addContacts(dGeomID geom, dGeomID other, const dSurfaceParameters& surface, int room, int first,
                  bool frictionAlongSlip, bool perPointFriction);
  GroundContacts& contactsOf(dGeomID geom);
  double frictionAt(double x, double z, double mu) const;  // a patch's μ, else mu
  void recordFriction();  // after a step: each part's friction direction, from the feedback

  dWorldID m_world = nullptr;
  dThreadingImplementationID m_threading = nullptr;
  dJointGroupID m_contacts = nullptr;
  dGeomID m_ground = nullptr;
  std::vector<dGeomID> m_geoms;
  std::vector<GroundContacts> m_groundContacts;  // per geom, in m_geoms' order
  std::vector<TerrainGeom> m_terrain;            // static geoms besides the plane
  dHeightfieldDataID m_heightfieldData = nullptr;
  std::vector<FrictionRegion> m_patches;  // μ already scaled
  bool m_stepFailed = false;              // ODE broke a step off: see ~OdeWorld
};

}  // namespace leggen::sim

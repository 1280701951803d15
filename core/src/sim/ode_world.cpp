#include "sim/ode_world.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <vector>

#include "leggen/common/assert.h"
#include "sim/ode_runtime.h"

namespace leggen::sim {

OdeWorld::OdeWorld(double gravity, double kp, double kd, double h,
                   const std::array<double, 3>& groundNormal) {
  prepareThreadForOde();
  m_world = dWorldCreate();
  // A threading object of this world's own: ODE's default one is shared by all worlds, and two
  // worlds stepped in two threads at once then abort inside ODE (measured on ODE 0.16).
  m_threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(m_world, dThreadingImplementationGetFunctions(m_threading),
                                       m_threading);
  dWorldSetGravity(m_world, 0.0, -gravity, 0.0);
  const ErpCfm soft = springDamperToErpCfm(kp, kd, h);
  dWorldSetERP(m_world, soft.erp);
  dWorldSetCFM(m_world, soft.cfm);
  // No auto-disable: a resting robot must stay simulated exactly as a moving one.
  dWorldSetAutoDisableFlag(m_world, 0);
  m_contacts = dJointGroupCreate(0);
  m_ground = dCreatePlane(nullptr, groundNormal[0], groundNormal[1], groundNormal[2], 0.0);
}

OdeWorld::~OdeWorld() {
  for (dGeomID g : m_geoms) dGeomDestroy(g);
  for (const TerrainGeom& t : m_terrain) dGeomDestroy(t.geom);
  if (m_heightfieldData) dGeomHeightfieldDataDestroy(m_heightfieldData);
  dGeomDestroy(m_ground);
  dJointGroupDestroy(m_contacts);
  dWorldSetStepThreadingImplementation(m_world, nullptr, nullptr);
  dWorldDestroy(m_world);
  if (m_stepFailed) {
    // A step that ODE broke off left jobs in the threading object's list, and freeing it then
    // fails ODE's own check (and would end the process). It is kept, reachable, for the rest of
    // the process, with the step memory it holds: about 160 kB per walk that ended so, which is
    // rare (and the 80 bytes of the job the step was running, which only ODE could reach:
    // tests/lsan.supp). Never destroyed, so that it still holds them when a leak checker looks.
    static std::mutex mutex;
    static auto* const abandoned = new std::vector<dThreadingImplementationID>;
    const std::lock_guard lock(mutex);
    abandoned->push_back(m_threading);
  } else {
    dThreadingFreeImplementation(m_threading);
  }
}

dGeomID OdeWorld::addBox(dBodyID body, const std::array<double, 3>& size) {
  dGeomID g = dCreateBox(nullptr, size[0], size[1], size[2]);
  dGeomSetBody(g, body);
  dGeomSetData(g, reinterpret_cast<void*>(static_cast<std::uintptr_t>(m_geoms.size())));
  m_geoms.push_back(g);
  m_groundContacts.emplace_back();
  return g;
}

namespace {

// Below this slip speed (m/s) a contact point counts as sticking: the soft contacts let a loaded
// foot creep by far less.
constexpr double kMinSlipSpeed = 1e-3;
// Below this tangential force (N) a part's friction has no direction worth keeping.
constexpr double kMinFrictionForce = 1e-9;

double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// `v` less its part along the unit normal `n`, normalised into `out`; false when it is shorter
// than `minLength`.
bool tangentDirection(const double* v, const double* n, double minLength, double* out) {
  const double along = dot3(v, n);
  const double t[3] = {v[0] - along * n[0], v[1] - along * n[1], v[2] - along * n[2]};
  const double length = std::sqrt(dot3(t, t));
  if (!(length > minLength)) return false;
  for (int k = 0; k < 3; ++k) out[k] = t[k] / length;
  return true;
}

}  // namespace

int OdeWorld::collideWithGround(dGeomID geom, const dSurfaceParameters& surface, int maxContacts,
                                bool frictionAlongSlip) {
  LEG_ASSERT(maxContacts >= 1 && maxContacts <= kMaxContacts, "maxContacts must be 1..8");
  return addContacts(geom, m_ground, surface, maxContacts, 0, frictionAlongSlip, false);
}

int OdeWorld::addContacts(dGeomID geom, dGeomID other, const dSurfaceParameters& surface, int room, int first,
                          bool frictionAlongSlip, bool perPointFriction) {
  std::array<dContactGeom, kMaxContacts> points;
  const int n = dCollide(geom, other, room, points.data(), sizeof(dContactGeom));
  dBodyID body = dGeomGetBody(geom);
  GroundContacts& record = contactsOf(geom);
  record.count = frictionAlongSlip ? first + n : 0;
  for (int i = 0; i < n; ++i) {
    dContact contact{};
    contact.surface = surface;
    contact.geom = points[i];
    if (perPointFriction) contact.surface.mu = frictionAt(points[i].pos[0], points[i].pos[2], surface.mu);
    if (frictionAlongSlip) alignFriction(contact, body, record);
    dJointID joint = dJointCreateContact(m_world, m_contacts, &contact);
    dJointAttach(joint, body, nullptr);
    if (frictionAlongSlip) {
      record.normal = {points[i].normal[0], points[i].normal[1], points[i].normal[2]};
      dJointSetFeedback(joint, &record.feedback[first + i]);
    }
  }
  return n;
}

double OdeWorld::frictionAt(double x, double z, double mu) const {
  for (const FrictionRegion& p : m_patches)
    if (p.covers(x, z)) mu = p.friction;
  return mu;
}

void OdeWorld::addTerrain(const Terrain& terrain, double frictionScale) {
  LEG_ASSERT(m_terrain.empty() && !m_heightfieldData, "the terrain is added once");
  if (const auto& hf = terrain.heightfield()) {
    m_heightfieldData = dGeomHeightfieldDataCreate();
    // Copied (ODE keeps its own heights), not wrapped; bounds given so ODE's box around it is tight.
    dGeomHeightfieldDataBuildDouble(m_heightfieldData, hf->heights.data(), 1, hf->width(), hf->depth(),
                                    hf->nx, hf->nz, 1.0, 0.0, Terrain::kHeightfieldThickness, 0);
    dGeomHeightfieldDataSetBounds(m_heightfieldData, hf->minHeight, hf->maxHeight);
    dGeomID g = dCreateHeightfield(nullptr, m_heightfieldData, 1);
    // ODE puts a heightfield's centre at its position.
    dGeomSetPosition(g, hf->x0 + hf->width() / 2.0, 0.0, hf->z0 + hf->depth() / 2.0);
    m_terrain.push_back({g,
                         {hf->x0, hf->x0 + hf->width(), hf->minHeight - Terrain::kHeightfieldThickness,
                          hf->maxHeight, hf->z0, hf->z0 + hf->depth()}});
  }
  for (const TerrainBox& b : terrain.boxes()) {
    dGeomID g = dCreateBox(nullptr, b.size[0], b.size[1], b.size[2]);
    dGeomSetPosition(g, b.centre[0], b.centre[1], b.centre[2]);
    dMatrix3 R;
    dRFromAxisAndAngle(R, 0.0, 1.0, 0.0, b.yaw);
    dGeomSetRotation(g, R);
    // The footprint's box: the turned rectangle's half extents along x and z.
    const double c = std::fabs(std::cos(b.yaw)), s = std::fabs(std::sin(b.yaw));
    const double hx = (b.size[0] * c + b.size[2] * s) / 2.0, hz = (b.size[0] * s + b.size[2] * c) / 2.0;
    m_terrain.push_back({g,
                         {b.centre[0] - hx, b.centre[0] + hx, b.centre[1] - b.size[1] / 2.0,
                          b.centre[1] + b.size[1] / 2.0, b.centre[2] - hz, b.centre[2] + hz}});
  }
  for (FrictionRegion p : terrain.frictionPatches()) {
    p.friction *= frictionScale;
    m_patches.push_back(p);
  }
}

void OdeWorld::prepareHeightfield(double partDiameter) {
  if (!m_heightfieldData) return;
  const TerrainGeom& hf = m_terrain.front();
  // A cube as wide as any part's box around it, in the middle of the heightfield and reaching
  // over all its heights: it covers as many cells as a part can.
  const double top = hf.aabb[3], bottom = top - 2.0 * partDiameter;
  dGeomID probe = dCreateBox(nullptr, partDiameter, top - bottom + partDiameter, partDiameter);
  dGeomSetPosition(probe, (hf.aabb[0] + hf.aabb[1]) / 2.0, (top + bottom) / 2.0 + partDiameter / 2.0,
                   (hf.aabb[4] + hf.aabb[5]) / 2.0);
  std::array<dContactGeom, kMaxContacts> points;
  dCollide(probe, hf.geom, kMaxContacts, points.data(), sizeof(dContactGeom));
  dGeomDestroy(probe);
}

std::vector<dGeomID> OdeWorld::terrainGeoms() const {
  std::vector<dGeomID> out;
  for (const TerrainGeom& t : m_terrain) out.push_back(t.geom);
  return out;
}

int OdeWorld::collideWithTerrain(dGeomID geom, const dSurfaceParameters& surface, int maxContacts,
                                 bool frictionAlongSlip) {
  LEG_ASSERT(maxContacts >= 1 && maxContacts <= kMaxContacts, "maxContacts must be 1..8");
  const bool perPoint = !m_patches.empty();
  int n = addContacts(geom, m_ground, surface, maxContacts, 0, frictionAlongSlip, perPoint);
  if (m_terrain.empty()) return n;
  // The part's bounding sphere: its centre and half its box's diagonal.
  const dReal* p = dGeomGetPosition(geom);
  dVector3 lengths;
  dGeomBoxGetLengths(geom, lengths);
  const double r =
      0.5 * std::sqrt(lengths[0] * lengths[0] + lengths[1] * lengths[1] + lengths[2] * lengths[2]);
  for (const TerrainGeom& t : m_terrain) {
    if (n >= kMaxContacts) break;
    const auto& b = t.aabb;
    if (p[0] + r < b[0] || p[0] - r > b[1] || p[1] + r < b[2] || p[1] - r > b[3] || p[2] + r < b[4] ||
        p[2] - r > b[5])
      continue;
    n += addContacts(geom, t.geom, surface, std::min(maxContacts, kMaxContacts - n), n, frictionAlongSlip,
                     perPoint);
  }
  return n;
}

void OdeWorld::alignFriction(dContact& contact, dBodyID body, const GroundContacts& record) const {
  const dContactGeom& g = contact.geom;
  dVector3 v;
  dBodyGetPointVel(body, g.pos[0], g.pos[1], g.pos[2], v);
  double direction[3];
  if (tangentDirection(v, g.normal, kMinSlipSpeed, direction)) {
    // Sliding: Coulomb's kinetic friction, μN against the slip and nothing across it (mu2 0), so
    // a sideways load turns the slip instead of meeting a second bound.
    contact.surface.mode |= dContactFDir1 | dContactMu2;
    contact.surface.mu2 = 0.0;
  } else if (record.hasFriction && tangentDirection(record.friction.data(), g.normal, 0.0, direction)) {
    // Sticking: the pyramid turned to the friction the part needed in the step before, so a load
    // in any direction meets the same bound μN once it grows beyond it.
    contact.surface.mode |= dContactFDir1;
  } else {
    return;  // nothing known yet: ODE's default directions
  }
  for (int k = 0; k < 3; ++k) contact.fdir1[k] = direction[k];
}

OdeWorld::GroundContacts& OdeWorld::contactsOf(dGeomID geom) {
  const auto index = reinterpret_cast<std::uintptr_t>(dGeomGetData(geom));
  LEG_ASSERT(index < m_groundContacts.size(), "a geom not added to this world");
  return m_groundContacts[index];
}

void OdeWorld::recordFriction() {
  for (GroundContacts& record : m_groundContacts) {
    double total[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < record.count; ++i)
      for (int k = 0; k < 3; ++k) total[k] += record.feedback[i].f1[k];
    double direction[3];
    record.hasFriction =
        record.count > 0 && tangentDirection(total, record.normal.data(), kMinFrictionForce, direction);
    if (record.hasFriction) record.friction = {direction[0], direction[1], direction[2]};
    record.count = 0;
  }
}

void OdeWorld::step(double h, int quickStepIterations) {
  try {
    if (quickStepIterations > 0) {
      dWorldSetQuickStepNumIterations(m_world, quickStepIterations);
      dWorldQuickStep(m_world, h);
    } else {
      dWorldStep(m_world, h);
    }
  } catch (const OdeError&) {
    m_stepFailed = true;
    throw;
  }
  recordFriction();
  dJointGroupEmpty(m_contacts);
}

}  // namespace leggen::sim

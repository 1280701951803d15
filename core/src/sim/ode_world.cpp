#include "sim/ode_world.h"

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
  std::array<dContactGeom, kMaxContacts> points;
  const int n = dCollide(geom, m_ground, maxContacts, points.data(), sizeof(dContactGeom));
  dBodyID body = dGeomGetBody(geom);
  GroundContacts& record = contactsOf(geom);
  record.count = frictionAlongSlip ? n : 0;
  for (int i = 0; i < n; ++i) {
    dContact contact{};
    contact.surface = surface;
    contact.geom = points[i];
    if (frictionAlongSlip) alignFriction(contact, body, record);
    dJointID joint = dJointCreateContact(m_world, m_contacts, &contact);
    dJointAttach(joint, body, nullptr);
    if (frictionAlongSlip) {
      record.normal = {points[i].normal[0], points[i].normal[1], points[i].normal[2]};
      dJointSetFeedback(joint, &record.feedback[i]);
    }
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

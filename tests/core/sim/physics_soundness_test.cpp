// The contact physics is sound (docs/physics.md): friction holds and lets go at the friction
// angle, and resists a push with the same force in every direction. (Whether the time step is
// fine enough is judged on evolved champions against the reference check, not here.)
#include <gtest/gtest.h>

#include <ode/ode.h>

#include <cmath>
#include <numbers>

#include "leggen/sim/walk.h"
#include "sim/contact_model.h"
#include "sim/ode_world.h"
#include "test_support.h"

namespace leggen {
namespace {

// A 1 kg, 0.2 m cube set on a plane tilted by `slopeDeg` about z, with the walk's ground contact
// (mu 1, soft, 4 points) at the default time step. Returns how far it moved along the slope in
// `seconds`.
double slideOnSlope(double slopeDeg, double seconds) {
  const Params params = defaultParams();
  const PhysicsParams& ph = params.physics;
  const double a = slopeDeg * std::numbers::pi / 180.0;
  // Plane normal n = (−sin a, cos a, 0): the surface rises along +x; downhill is −x.
  sim::OdeWorld world(ph.gravity, ph.jointStiffness, ph.jointDamping, ph.timeStep,
                      {-std::sin(a), std::cos(a), 0.0});
  dBodyID box = dBodyCreate(world.id());
  dMass m;
  dMassSetBoxTotal(&m, 1.0, 0.2, 0.2, 0.2);
  dBodySetMass(box, &m);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 0, 1, a);  // the box's y axis along n: it sits flat on the slope
  dBodySetRotation(box, R);
  const double h = 0.1 + 0.0005;
  dBodySetPosition(box, -std::sin(a) * h, std::cos(a) * h, 0.0);
  dGeomID geom = world.addBox(box, {0.2, 0.2, 0.2});
  const dSurfaceParameters surface =
      sim::groundSurface(1.0, ph.contactStiffness, ph.contactDamping, ph.timeStep);
  const dVector3 start = {dBodyGetPosition(box)[0], dBodyGetPosition(box)[1], 0};
  const int steps = static_cast<int>(std::lround(seconds / ph.timeStep));
  for (int i = 0; i < steps; ++i) {
    world.collideWithGround(geom, surface, ph.maxContacts, ph.frictionDirections == FrictionDirections::Slip);
    world.step(ph.timeStep, 0);
  }
  const dReal* p = dBodyGetPosition(box);
  return std::hypot(p[0] - start[0], p[1] - start[1]);
}

// A 1 kg flat box (0.4 × 0.1 × 0.4 m, so it slides long before it could tip) resting on flat
// ground with the walk's contact (mu 1), pushed for `seconds` by a horizontal force of
// `forceInWeights` × its weight at `angleDeg` from +x towards +z, through its centre of mass.
// (ODE's world x and z; the box is turned by 10°.)
// Returns how far it moved along the push and across it.
struct Push {
  double along, across;
};
Push pushBox(double angleDeg, double forceInWeights, FrictionDirections directions, double seconds = 1.0) {
  const PhysicsParams& ph = defaultParams().physics;
  sim::OdeWorld world(ph.gravity, ph.jointStiffness, ph.jointDamping, ph.timeStep);
  dBodyID box = dBodyCreate(world.id());
  dMass m;
  dMassSetBoxTotal(&m, 1.0, 0.4, 0.1, 0.4);
  dBodySetMass(box, &m);
  dBodySetPosition(box, 0.0, 0.05, 0.0);
  // Turned by 10° about the vertical, so no push runs along a symmetry line of its corners.
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 1, 0, 10.0 * std::numbers::pi / 180.0);
  dBodySetRotation(box, R);
  dGeomID geom = world.addBox(box, {0.4, 0.1, 0.4});
  const dSurfaceParameters surface =
      sim::groundSurface(1.0, ph.contactStiffness, ph.contactDamping, ph.timeStep);
  const double a = angleDeg * std::numbers::pi / 180.0;
  const double force = forceInWeights * ph.gravity;
  // Settle on the ground first, then push.
  for (int i = 0; i < 50; ++i) {
    world.collideWithGround(geom, surface, ph.maxContacts, directions == FrictionDirections::Slip);
    world.step(ph.timeStep, 0);
  }
  const double x0 = dBodyGetPosition(box)[0], z0 = dBodyGetPosition(box)[2];
  const int steps = static_cast<int>(std::lround(seconds / ph.timeStep));
  for (int i = 0; i < steps; ++i) {
    world.collideWithGround(geom, surface, ph.maxContacts, directions == FrictionDirections::Slip);
    dBodyAddForce(box, force * std::cos(a), 0.0, force * std::sin(a));
    world.step(ph.timeStep, 0);
  }
  const double dx = dBodyGetPosition(box)[0] - x0, dz = dBodyGetPosition(box)[2] - z0;
  return {dx * std::cos(a) + dz * std::sin(a), -dx * std::sin(a) + dz * std::cos(a)};
}

// Coulomb friction is the same in every direction: pushed with 1.5 × its weight (mu 1), the box
// slides along the push with a = (1.5 − 1) g = 4.905 m/s², ½ a t² = 2.4525 m in 1 s, whatever the
// push's direction; pushed with 0.8 × its weight, it stays put in every direction.
TEST(PhysicsSoundnessTest, FrictionIsTheSameInEveryDirection) {
  const double expected = 0.5 * 0.5 * 9.81 * 1.0 * 1.0;
  for (double angle : {0.0, 30.0, 45.0, 60.0, 90.0, 135.0, 200.0}) {
    const Push slide = pushBox(angle, 1.5, FrictionDirections::Slip);
    EXPECT_NEAR(slide.along, expected, 0.03 * expected) << angle << "°";
    EXPECT_LT(std::abs(slide.across), 0.01 * expected) << angle << "°";
    const Push hold = pushBox(angle, 0.8, FrictionDirections::Slip);
    EXPECT_LT(std::hypot(hold.along, hold.across), 1e-3) << angle << "°";
  }
}

// Why the default directions are not the default: ODE's friction pyramid bounds each of its two
// fixed directions by mu N on its own, so a push at 45° of 1.2 × the weight (0.85 × along each)
// is held, while the same push along x slides: (1.2 − 1) g / 2 = 0.981 m in 1 s.
TEST(PhysicsSoundnessTest, FixedFrictionDirectionsHoldADiagonalPushThatSlidesAlongAnAxis) {
  EXPECT_LT(std::abs(pushBox(45.0, 1.2, FrictionDirections::Fixed).along), 1e-3);
  EXPECT_NEAR(pushBox(0.0, 1.2, FrictionDirections::Fixed).along, 0.981, 0.03 * 0.981);
  EXPECT_NEAR(pushBox(45.0, 1.2, FrictionDirections::Slip).along, 0.981, 0.03 * 0.981);
}

// mu = 1: the friction angle is atan(1) = 45°. Below it the box must stay put (it settles by the
// contacts' compliance, well under a millimetre); above it, it slides with acceleration
// g (sin a − mu cos a): at 55°, 9.81 × (0.8192 − 0.5736) = 2.409 m/s², so ½ a t² = 4.82 m in 2 s.
// The friction pyramid of dContactApprox1 is exact for a slide along one of its axes (x here).
TEST(PhysicsSoundnessTest, BoxHoldsBelowTheFrictionAngleAndSlidesAbove) {
  EXPECT_LT(slideOnSlope(35.0, 2.0), 1e-3);
  EXPECT_LT(slideOnSlope(44.0, 2.0), 1e-3);
  const double a = 55.0 * std::numbers::pi / 180.0;
  const double expected = 0.5 * 9.81 * (std::sin(a) - std::cos(a)) * 2.0 * 2.0;
  EXPECT_NEAR(slideOnSlope(55.0, 2.0), expected, 0.05 * expected);
}

}  // namespace
}  // namespace leggen

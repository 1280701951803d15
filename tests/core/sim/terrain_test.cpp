// Terrain physics is as sound as the plane's (docs/world-file.md, docs/physics.md): the surface
// ODE collides with is the one the terrain describes, a box on a slope world holds and slides
// where μ says, a paw dropped on rough ground at the walk's speeds comes to rest on it, a robot
// stands on every preset, and walks on a world repeat to the last bit (and the flat world file
// gives exactly the walks without a world).
#include <gtest/gtest.h>

#include <ode/ode.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <thread>

#include "control/servo.h"
#include "leggen/common/rng.h"
#include "leggen/control/genome_file.h"
#include "leggen/sim/terrain.h"
#include "leggen/sim/walk.h"
#include "leggen/sim/world_spec.h"
#include "sim/contact_model.h"
#include "sim/ode_world.h"
#include "test_support.h"

namespace leggen {
namespace {

constexpr double kPi = std::numbers::pi;

WorldSpec preset(const std::string& name) {
  return readWorldSpec(testing::repoPath("resources/worlds/" + name + ".json"));
}

const char* const kPresets[] = {"flat",      "slope_up_5", "slope_down_5",      "steps_2cm",
                                "rough_1cm", "obstacles",  "low_friction_patch"};

sim::OdeWorld worldFor(const Terrain& terrain) {
  const PhysicsParams& ph = defaultParams().physics;
  return sim::OdeWorld(ph.gravity, ph.jointStiffness, ph.jointDamping, ph.timeStep, terrain.groundNormal());
}

// The highest point ODE finds straight down at (x, z): a ray from 2 m up against the ground plane
// and every terrain geom.
double odeSurfaceAt(sim::OdeWorld& world, double x, double z) {
  dGeomID ray = dCreateRay(nullptr, 4.0);
  dGeomRaySet(ray, x, 2.0, z, 0.0, -1.0, 0.0);
  double highest = -1e9;
  std::vector<dGeomID> geoms = world.terrainGeoms();
  geoms.push_back(world.ground());
  for (dGeomID g : geoms) {
    dContactGeom c;
    if (dCollide(ray, g, 1, &c, sizeof c) > 0) highest = std::max(highest, c.pos[1]);
  }
  dGeomDestroy(ray);
  return highest;
}

// ODE collides with the surface heightAt() describes: rough ground (its triangles), steps and
// turned obstacles (their tops), and a slope, at random points.
TEST(TerrainTest, OdeCollidesWithTheSurfaceTheTerrainDescribes) {
  for (const char* name : {"rough_1cm", "steps_2cm", "obstacles", "slope_up_5", "slope_down_5"}) {
    const Terrain terrain(preset(name));
    sim::OdeWorld world = worldFor(terrain);
    world.addTerrain(terrain, 1.0);
    // Random points, and points just inside and just outside each box's corners (in its frame).
    std::vector<std::array<double, 2>> points;
    Rng rng(7);
    for (int i = 0; i < 400; ++i) points.push_back({rng.uniform(-1.0, 12.0), rng.uniform(-1.5, 1.5)});
    for (const TerrainBox& b : terrain.boxes()) {
      if (b.size[0] > 1.0) continue;  // the steps: their edges are met by the random points
      const double c = std::cos(b.yaw), s = std::sin(b.yaw);
      for (double f : {0.45, 0.55})
        for (double su : {-f, f})
          for (double sw : {-f, f}) {
            const double u = su * b.size[0], w = sw * b.size[2];
            points.push_back({b.centre[0] + u * c + w * s, b.centre[2] - u * s + w * c});
          }
    }
    int onBoxes = 0;
    for (const auto& [x, z] : points) {
      const double expected = terrain.heightAt(x, z);
      EXPECT_NEAR(odeSurfaceAt(world, x, z), expected, 1e-9) << name << " at " << x << ", " << z;
      if (expected > terrain.baseHeight(x, z)) ++onBoxes;
    }
    // The points did land on the features.
    if (std::string(name) == "steps_2cm" || std::string(name) == "obstacles") {
      EXPECT_GT(onBoxes, 10) << name;
    }
  }
  // The rough ground's heights span [0, amplitude] and vary.
  const Terrain rough(preset("rough_1cm"));
  ASSERT_TRUE(rough.heightfield());
  EXPECT_GE(rough.heightfield()->minHeight, 0.0);
  EXPECT_LE(rough.heightfield()->maxHeight, 0.01);
  EXPECT_GT(rough.heightfield()->maxHeight - rough.heightfield()->minHeight, 0.005);
}

// A steps world: step i (from 0) has its top at (i + 1) × height over [start + i·depth,
// start + (i + 1)·depth), the flat ground before the first.
TEST(TerrainTest, StepsRiseByTheirHeightEveryDepth) {
  const Terrain t(preset("steps_2cm"));  // height 0.02, depth 0.3, from x = 0.5
  EXPECT_EQ(t.heightAt(0.4, 0.0), 0.0);
  EXPECT_NEAR(t.heightAt(0.6, 0.0), 0.02, 1e-12);
  EXPECT_NEAR(t.heightAt(0.5 + 0.3 * 4 + 0.1, 0.0), 0.10, 1e-12);
  EXPECT_NEAR(t.heightAt(50.0, 0.0), 0.60, 1e-12);  // the top of the 30th step goes on
}

// A 1 kg, 0.2 m cube set flat on a slope world (the plane through the origin, tilted by the
// world's angle), with the walk's contact at μ `mu` and the default step. Returns how far it
// moved in `seconds` (and the x of its move, to tell which way).
struct Slide {
  double distance, dx;
};
Slide slideOnWorld(const WorldSpec& spec, double mu, double seconds) {
  const PhysicsParams& ph = defaultParams().physics;
  const Terrain terrain(spec);
  sim::OdeWorld world = worldFor(terrain);
  world.addTerrain(terrain, 1.0);
  const double a = spec.ground.angleDeg * kPi / 180.0;
  dBodyID box = dBodyCreate(world.id());
  dMass m;
  dMassSetBoxTotal(&m, 1.0, 0.2, 0.2, 0.2);
  dBodySetMass(box, &m);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 0, 0, 1, a);  // the box's y axis along the normal: flat on the slope
  dBodySetRotation(box, R);
  const double h = 0.1 + 0.0005;
  dBodySetPosition(box, -std::sin(a) * h, std::cos(a) * h, 0.0);
  dGeomID geom = world.addBox(box, {0.2, 0.2, 0.2});
  const dSurfaceParameters surface =
      sim::groundSurface(mu, ph.contactStiffness, ph.contactDamping, ph.timeStep);
  const double x0 = dBodyGetPosition(box)[0], y0 = dBodyGetPosition(box)[1];
  const int steps = static_cast<int>(std::lround(seconds / ph.timeStep));
  for (int i = 0; i < steps; ++i) {
    world.collideWithTerrain(geom, surface, ph.maxContacts, true);
    world.step(ph.timeStep, 0);
  }
  const dReal* p = dBodyGetPosition(box);
  return {std::hypot(p[0] - x0, p[1] - y0), p[0] - x0};
}

WorldSpec slope(double angleDeg) {
  WorldSpec w;
  w.name = "slope";
  w.ground.kind = GroundKind::Slope;
  w.ground.angleDeg = angleDeg;
  return w;
}

WorldSpec withPatch(WorldSpec w, double mu) {
  FeatureSpec patch;
  patch.kind = FeatureKind::FrictionPatch;
  patch.x = {-2.0, 2.0};
  patch.z = {-2.0, 2.0};
  patch.friction = mu;
  w.features.push_back(patch);
  return w;
}

// Below the friction angle (tan a < μ) the box holds; above it slides ½ g (sin a − μ cos a) t²,
// up or down the slope, with the patch's μ where a friction patch lies.
TEST(TerrainTest, BoxOnASlopeWorldHoldsBelowTheFrictionAngleAndSlidesAsPredicted) {
  const double g = defaultParams().physics.gravity;
  const double a = 20.0 * kPi / 180.0;  // tan 20° = 0.364
  // μ 1 and μ 0.5 hold (friction angles 45° and 26.6°).
  EXPECT_LT(slideOnWorld(slope(20.0), 1.0, 1.0).distance, 1e-3);
  EXPECT_LT(slideOnWorld(slope(20.0), 0.5, 1.0).distance, 1e-3);
  // A patch of μ 0.2 (11.3°) under the box: it slides, 0.756 m in 1 s, downhill (−x).
  const double expected = 0.5 * g * (std::sin(a) - 0.2 * std::cos(a));
  const Slide up = slideOnWorld(withPatch(slope(20.0), 0.2), 0.5, 1.0);
  EXPECT_NEAR(up.distance, expected, 0.05 * expected);
  EXPECT_LT(up.dx, 0.0);
  // Down the slope (−20°: falling along +x) it slides towards +x.
  const Slide down = slideOnWorld(withPatch(slope(-20.0), 0.2), 0.5, 1.0);
  EXPECT_NEAR(down.distance, expected, 0.05 * expected);
  EXPECT_GT(down.dx, 0.0);
  // A patch of μ 0.5 under a box whose own μ is 0.2 holds it: the patch's μ is the one used.
  EXPECT_LT(slideOnWorld(withPatch(slope(20.0), 0.5), 0.2, 1.0).distance, 1e-3);
}

// A paw-sized box (a TetraL3J paw: 0.08 × 0.05 × 0.09 m, 0.2 kg), tilted, dropped on rough ground
// (5 cm bumps every 20 cm, steeper than the preset) so that it meets it at `speed`. During the
// first step that meets the surface no corner goes deeper below it than one step's travel at
// the speed it had (the contact is found at the step's start: (v + g h) h); afterwards, as it
// tips and bounces, its centre never sinks by more than that either (it cannot pass through);
// and 1.5 s later it rests on the surface: touching it, still, no corner more than 0.5 mm below.
void dropOnRoughGround(double speed, double x, double z) {
  const PhysicsParams& ph = defaultParams().physics;
  WorldSpec spec;
  spec.name = "rough";
  spec.ground.kind = GroundKind::Rough;
  spec.ground.amplitude = 0.05;
  spec.ground.wavelength = 0.2;
  spec.ground.seed = 3;
  spec.ground.x = {-1.0, 1.0};
  spec.ground.z = {-1.0, 1.0};
  const Terrain terrain(spec);
  sim::OdeWorld world = worldFor(terrain);
  world.addTerrain(terrain, 1.0);
  const std::array<double, 3> size{0.08, 0.05, 0.09};
  dBodyID box = dBodyCreate(world.id());
  dMass m;
  dMassSetBoxTotal(&m, 0.2, size[0], size[1], size[2]);
  dBodySetMass(box, &m);
  dMatrix3 R;
  dRFromEulerAngles(R, 0.3, 0.2, 0.1);
  dBodySetRotation(box, R);
  const double g = ph.gravity;
  const double drop = speed * speed / (2.0 * g);  // free fall from rest to `speed`
  const double half = 0.5 * std::sqrt(size[0] * size[0] + size[1] * size[1] + size[2] * size[2]);
  const double top = terrain.highestOver(x - half, x + half, z - half, z + half);
  dBodySetPosition(box, x, top + half + drop, z);
  dGeomID geom = world.addBox(box, size);
  const dSurfaceParameters surface =
      sim::groundSurface(1.0, ph.contactStiffness, ph.contactDamping, ph.timeStep);
  auto deepest = [&] {  // the deepest corner below the surface (negative: all above)
    double depth = -1e9;
    for (double sx : {-0.5, 0.5})
      for (double sy : {-0.5, 0.5})
        for (double sz : {-0.5, 0.5}) {
          dVector3 p;
          dBodyGetRelPointPos(box, sx * size[0], sy * size[1], sz * size[2], p);
          depth = std::max(depth, terrain.heightAt(p[0], p[2]) - p[1]);
        }
    return depth;
  };
  const double h = ph.timeStep;
  double firstImpact = -1e9, bound = 0.0, impactSpeed = 0.0, closest = 1e9;
  int contacts = 0;
  const int steps = static_cast<int>(std::lround((std::sqrt(2.0 * (drop + half) / g) + 1.5) / h));
  for (int i = 0; i < steps; ++i) {
    // Falling without turning (it starts at rest), every corner moves at the body's speed.
    const double falling = -dBodyGetLinearVel(box)[1];
    contacts = world.collideWithTerrain(geom, surface, ph.maxContacts, true);
    world.step(h, 0);
    const double depth = deepest();
    if (firstImpact == -1e9 && depth > 0.0) {
      firstImpact = depth;
      impactSpeed = falling;
      bound = (falling + g * h) * h;
    }
    const dReal* p = dBodyGetPosition(box);
    closest = std::min(closest, p[1] - terrain.heightAt(p[0], p[2]));
  }
  const dReal* v = dBodyGetLinearVel(box);
  EXPECT_GT(firstImpact, 0.0) << "speed " << speed;            // it met the ground between steps
  EXPECT_GE(impactSpeed, speed - g * h) << "speed " << speed;  // and as fast as meant, or faster
  EXPECT_LE(firstImpact, bound) << "speed " << speed;
  // A vertical line through the centre leaves the box at least half its thinnest side below it.
  EXPECT_GT(closest, size[1] / 2.0 - bound) << "speed " << speed;
  EXPECT_GT(contacts, 0) << "speed " << speed;
  EXPECT_LT(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), 0.01) << "speed " << speed;
  EXPECT_LE(deepest(), 0.0005) << "speed " << speed;
}

TEST(TerrainTest, APawDroppedOnRoughGroundComesToRestOnIt) {
  for (double speed : {1.0, 1.5, 2.0}) {
    dropOnRoughGround(speed, 0.13, -0.21);
    dropOnRoughGround(speed, -0.37, 0.42);
  }
}

// Servoes every hip and knee to 0: the robot stands on straight legs.
class HoldController : public GaitController {
 public:
  explicit HoldController(double maxSpeed) : m_max(maxSpeed) {}
  void control(double, std::span<const double> q, std::span<double> v) override {
    for (std::size_t i = 0; i < q.size(); ++i) v[i] = servoVelocity(-q[i], m_max, 0.01);
  }

 private:
  double m_max;
};

class StandOnPresetTest : public ::testing::TestWithParam<const char*> {};

// Every robot stands on every preset for 3 s with its joints held at 0: it is not stopped (no
// fall, no blow-up), has at least two feet down on average (held rigid on uneven ground it rests
// on three contact points or more, which two feet can give: one on an edge), stays still once
// settled (under 1 mm from 1 s to 3 s: a 5° slope is far below the friction angle of μ 1; the
// first second has it drop its 1 mm and tilt onto a slope), and its body stays at its standing
// height above the ground under it (within 3 cm: a slope or a bump tilts it a little).
TEST_P(StandOnPresetTest, EveryRobotStandsOnIt) {
  const WorldSpec world = preset(GetParam());
  const Terrain terrain(world);
  for (const char* name : testing::kPaperRobots) {
    const RobotModel model = loadRobot(testing::repoPath(std::string("robots/") + name + ".json"));
    Params params = defaultParams();
    params.walk.time = 3.0;
    HoldController hold(model.spec().motors.maxSpeed);
    WalkOptions options;
    options.world = &world;
    std::array<double, 3> body{};
    std::array<double, 3> settled{};  // the body at 1 s
    options.onSample = [&](const WalkSample& s) {
      body = s.p_WBody;
      if (std::abs(s.time - 1.0) < 1e-9) settled = s.p_WBody;
    };
    const WalkResult r = runWalk(model, params, hold, options);
    EXPECT_EQ(r.outcome, WalkOutcome::Completed) << name << ": " << r.reason;
    EXPECT_GE(r.contacts, 2.0) << name;
    EXPECT_LT(std::hypot(body[0] - settled[0], body[1] - settled[1], body[2] - settled[2]), 1e-3) << name;
    EXPECT_NEAR(body[1] - terrain.heightAt(body[0], body[2]), model.standingHeight(), 0.03) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, StandOnPresetTest, ::testing::ValuesIn(kPresets));

std::vector<double> randomAnglesGenome(const RobotModel& model, const Params& params, std::uint64_t seed) {
  Rng rng(seed);
  return randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, model, params), rng);
}

void expectSame(const WalkResult& a, const WalkResult& b, const std::string& what) {
  EXPECT_EQ(a.outcome, b.outcome) << what;
  EXPECT_EQ(a.distance, b.distance) << what;
  EXPECT_EQ(a.instability, b.instability) << what;
  EXPECT_EQ(a.contacts, b.contacts) << what;
  EXPECT_EQ(a.fitness, b.fitness) << what;
  EXPECT_EQ(a.samples, b.samples) << what;
}

// The same world and genome give bit-identical walks, one after the other and in two threads at
// once; and the walk does depend on the world (the rough ground is not the flat one).
TEST(TerrainTest, WalksOnAWorldRepeatToTheLastBitInAnyThread) {
  const RobotModel model = loadRobot(testing::repoPath("robots/tetra_l3j.json"));
  Params params = defaultParams();
  params.walk.time = 4.0;
  const std::vector<double> genome = randomAnglesGenome(model, params, 11);
  for (const char* name : {"rough_1cm", "obstacles", "steps_2cm", "slope_up_5", "low_friction_patch"}) {
    const WorldSpec world = preset(name);
    WalkOptions options;
    options.world = &world;
    const WalkResult first = runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome, options);
    const WalkResult second = runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome, options);
    expectSame(first, second, name);
    WalkResult inThread[2];
    std::thread a([&] {
      inThread[0] = runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome, options);
    });
    std::thread b([&] {
      inThread[1] = runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome, options);
    });
    a.join();
    b.join();
    expectSame(first, inThread[0], std::string(name) + " thread 1");
    expectSame(first, inThread[1], std::string(name) + " thread 2");
  }
  const WorldSpec rough = preset("rough_1cm");
  WalkOptions onRough;
  onRough.world = &rough;
  EXPECT_NE(runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome, onRough).distance,
            runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome).distance);
}

// The flat world file gives exactly the walks without a world, for every paper robot.
TEST(TerrainTest, TheFlatWorldFileGivesExactlyTheWalksWithoutAWorld) {
  const WorldSpec flat = preset("flat");
  ASSERT_TRUE(isFlat(flat));
  for (const char* name : testing::kPaperRobots) {
    const RobotModel model = loadRobot(testing::repoPath(std::string("robots/") + name + ".json"));
    Params params = defaultParams();
    params.walk.time = 3.0;
    const std::vector<double> genome = randomAnglesGenome(model, params, 5);
    WalkOptions options;
    options.world = &flat;
    expectSame(runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome),
               runWalk(model, params, GaitMethod::Angles, GaitPattern::Trot, genome, options), name);
  }
}

}  // namespace
}  // namespace leggen

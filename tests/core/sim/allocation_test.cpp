// The walk loop does not allocate per physics step: the number of heap allocations of a walk
// does not grow with its length. Every malloc-family call of this test binary is counted (ODE
// allocates with malloc, C++ with operator new, which calls malloc).
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdio>
#include <tuple>

#include "leggen/control/genome_file.h"
#include "leggen/sim/perturbation.h"
#include "leggen/sim/walk.h"
#include "test_support.h"

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);

static std::atomic<long> g_allocations{0};

void* malloc(std::size_t n) {
  ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
  ++g_allocations;
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}

namespace leggen {
namespace {

long allocationsOfWalk(const RobotModel& m, Params params, double seconds, GaitMethod method,
                       GaitPattern pattern, const std::vector<double>& genome) {
  params.walk.time = seconds;
  const long before = g_allocations.load();
  const WalkResult r = runWalk(m, params, method, pattern, genome);
  EXPECT_EQ(r.outcome, WalkOutcome::Completed) << r.reason;
  return g_allocations.load() - before;
}

// A 20 s walk takes 1 500 more steps than a 5 s one; if anything allocated per step, the
// difference would be in the thousands. Everything is allocated while the world is built and
// in the first steps (ODE sizes its step arena and contact group then and reuses them), so the
// counts are equal. (These walks are deterministic, so the equality is too.)
TEST(AllocationTest, WalkAllocationsDoNotGrowWithItsLength) {
  for (const auto& [robot, method, pattern] :
       {std::tuple{"hexa_l3j", GaitMethod::Angles, GaitPattern::Trot},
        std::tuple{"tetra_l2j", GaitMethod::Ellipse, GaitPattern::Walk},
        std::tuple{"hexa_l2j", GaitMethod::Locus, GaitPattern::Trot}}) {
    SCOPED_TRACE(robot);
    const RobotModel m = loadRobot(testing::repoPath(std::string("robots/") + robot + ".json"));
    const Params params = defaultParams();
    Rng rng(4);
    const std::vector<double> genome = randomGenome(genomeLayout(method, pattern, m, params), rng);
    allocationsOfWalk(m, params, 1.0, method, pattern, genome);  // warm-up: ODE's first-use set-up
    const long shortWalk = allocationsOfWalk(m, params, 5.0, method, pattern, genome);
    const long longWalk = allocationsOfWalk(m, params, 20.0, method, pattern, genome);
    EXPECT_GT(shortWalk, 0);  // building the world does allocate: the counter works
    EXPECT_EQ(longWalk, shortWalk) << "5 s walk: " << shortWalk << ", 20 s walk: " << longWalk;
    std::printf("%s: %ld allocations in a 5 s walk, %ld in a 20 s walk\n", robot, shortWalk, longWalk);
  }
}

// The same on the worlds that add geoms (rough ground, steps, obstacles): the terrain is built
// with the world, before the loop.
TEST(AllocationTest, WalkAllocationsOnAWorldDoNotGrowWithItsLength) {
  for (const char* name : {"rough_1cm", "steps_2cm", "obstacles", "low_friction_patch"}) {
    const WorldSpec world =
        readWorldSpec(testing::repoPath(std::string("resources/worlds/") + name + ".json"));
    const RobotModel m = loadRobot(testing::repoPath("robots/tetra_l2j.json"));
    Params params = defaultParams();
    Rng rng(4);
    const std::vector<double> genome =
        randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, m, params), rng);
    WalkOptions options;
    options.world = &world;
    auto allocations = [&](double seconds) {
      params.walk.time = seconds;
      const long before = g_allocations.load();
      const WalkResult r = runWalk(m, params, GaitMethod::Angles, GaitPattern::Trot, genome, options);
      const long made = g_allocations.load() - before;
      EXPECT_EQ(r.outcome, WalkOutcome::Completed) << name << ": " << r.reason;
      return made;
    };
    allocations(1.0);  // warm-up
    const long shortWalk = allocations(5.0);
    const long longWalk = allocations(20.0);
    EXPECT_GT(shortWalk, 0);
    EXPECT_EQ(longWalk, shortWalk) << name << ": 5 s walk: " << shortWalk << ", 20 s walk: " << longWalk;
    std::printf("%s: %ld allocations in a 5 s walk, %ld in a 20 s walk\n", name, shortWalk, longWalk);
  }
}

// A drawn world's disturbances (encoder noise, a control delay, pushes) allocate nothing as the
// walk goes: the delay line is a ring sized before the loop.
TEST(AllocationTest, AWalkOnADrawnWorldAllocatesNoMoreForBeingLonger) {
  const WorldSpec world = readWorldSpec(testing::repoPath("resources/worlds/perturbed.json"));
  const RobotModel m = loadRobot(testing::repoPath("robots/tetra_l3j.json"));
  Params params = defaultParams();
  Rng rng(4);
  const std::vector<double> genome =
      randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, m, params), rng);
  PerturbationDraw draw = drawPerturbation(world.perturbations, 3);
  draw.controlDelay = 2;
  draw.encoderNoise = 0.02;
  draw.pushes = {{2.0, {1.0, 0.0, 0.0}}, {4.0, {0.0, 0.0, 1.0}}};
  WalkOptions options;
  options.disturbance = &draw;
  auto allocations = [&](double seconds) {
    params.walk.time = seconds;
    auto c = makeGaitController(GaitMethod::Angles, GaitPattern::Trot, m, params, genome);
    const long before = g_allocations.load();
    runWalk(m, params, *c, options);
    return g_allocations.load() - before;
  };
  allocations(1.0);  // warm-up
  const long shortWalk = allocations(5.0);
  const long longWalk = allocations(20.0);
  EXPECT_GT(shortWalk, 0);
  EXPECT_EQ(longWalk, shortWalk) << "5 s walk: " << shortWalk << ", 20 s walk: " << longWalk;
}

}  // namespace
}  // namespace leggen

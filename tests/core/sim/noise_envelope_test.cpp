#include "leggen/sim/noise_envelope.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "leggen/control/genome_file.h"
#include "leggen/run/reference_check.h"
#include "leggen/sim/walk.h"
#include "test_support.h"

namespace leggen {
namespace {

RobotModel tetra() { return loadRobot(testing::repoPath("robots/tetra_l2j.json")); }

std::vector<double> randomGenes(const RobotModel& m, const Params& p, std::uint64_t seed) {
  Rng rng(seed);
  return randomGenome(genomeLayout(GaitMethod::Angles, GaitPattern::Trot, m, p), rng);
}

Params noisy() {
  Params p = defaultParams();
  p.walk.time = 3.0;
  p.noise.friction = 0.2;
  p.noise.contactSoftness = 0.5;
  p.noise.timeStepSubdivisions = 2;
  return p;
}

TEST(NoiseEnvelopeTest, OffByDefaultAndThenNothingChanges) {
  const Params p = defaultParams();
  EXPECT_FALSE(noiseEnabled(p.noise));
  const NoiseDraw none = drawNoise(p, std::vector<double>{0.1, 0.2});
  EXPECT_EQ(none.frictionScale, 1.0);
  EXPECT_EQ(none.stiffnessScale, 1.0);
  EXPECT_EQ(none.dampingScale, 1.0);
  EXPECT_EQ(none.timeStep, p.physics.timeStep);
}

// A noisy walk is the nominal walk of the perturbed parameters (a second way to the same
// numbers), the same genome twice gives the same walk, and it is not the nominal walk.
TEST(NoiseEnvelopeTest, AWalkIsTheWalkOfItsOwnDrawAndRepeatsExactly) {
  const RobotModel m = tetra();
  const Params p = noisy();
  for (std::uint64_t seed : {1, 2, 3}) {
    const std::vector<double> genes = randomGenes(m, p, seed);
    const WalkResult a = runWalk(m, p, GaitMethod::Angles, GaitPattern::Trot, genes);
    const WalkResult b = runWalk(m, p, GaitMethod::Angles, GaitPattern::Trot, genes);
    EXPECT_EQ(a.distance, b.distance);
    EXPECT_EQ(a.instability, b.instability);
    const NoiseDraw d = drawNoise(p, genes);
    Params fixed = noisyParams(p, d);
    fixed.noise = NoiseParams{};
    WalkOptions options;
    options.frictionScale = d.frictionScale;
    auto controller = makeGaitController(GaitMethod::Angles, GaitPattern::Trot, m, p, genes);
    const WalkResult c = runWalk(m, fixed, *controller, options);
    EXPECT_EQ(a.distance, c.distance) << seed;
    EXPECT_EQ(a.contacts, c.contacts) << seed;
    Params nominal = p;
    nominal.noise = NoiseParams{};
    EXPECT_NE(a.distance, runWalk(m, nominal, GaitMethod::Angles, GaitPattern::Trot, genes).distance);
  }
}

// Over 600 genomes the draws fill their ranges evenly: friction and softness within
// [1 − x, 1 + x] reaching near both ends, mean near 1 (a uniform's mean over 600 draws is within
// 0.02 of 1 for x = 0.2 with more than 99.9 % probability: sd 0.2 / sqrt(3 · 600) = 0.0047); the
// step is 0.01, 0.005 or 0.00333 s, each about a third of the time (binomial sd 0.019).
TEST(NoiseEnvelopeTest, DrawsFillTheirRanges) {
  const RobotModel m = tetra();
  const Params p = noisy();
  double lo = 2, hi = 0, sum = 0, softLo = 2, softHi = 0;
  std::map<long, int> steps;
  const int n = 600;
  for (int i = 0; i < n; ++i) {
    const NoiseDraw d = drawNoise(p, randomGenes(m, p, 100 + i));
    lo = std::min(lo, d.frictionScale);
    hi = std::max(hi, d.frictionScale);
    sum += d.frictionScale;
    softLo = std::min({softLo, d.stiffnessScale, d.dampingScale});
    softHi = std::max({softHi, d.stiffnessScale, d.dampingScale});
    const double r = p.physics.controlPeriod / d.timeStep;
    EXPECT_NEAR(r, std::round(r), 1e-9);
    ++steps[std::lround(r)];
  }
  EXPECT_GE(lo, 0.8);
  EXPECT_LT(lo, 0.81);
  EXPECT_LE(hi, 1.2);
  EXPECT_GT(hi, 1.19);
  EXPECT_NEAR(sum / n, 1.0, 0.02);
  EXPECT_GE(softLo, 0.5);
  EXPECT_LT(softLo, 0.52);
  EXPECT_LE(softHi, 1.5);
  EXPECT_GT(softHi, 1.48);
  ASSERT_EQ(steps.size(), 3u);
  for (const auto& [subdivisions, count] : steps) {
    EXPECT_GE(subdivisions, 1);
    EXPECT_LE(subdivisions, 3);
    EXPECT_NEAR(count / double(n), 1.0 / 3.0, 0.08) << subdivisions;
  }
}

TEST(NoiseEnvelopeTest, TheSeedGivesOtherDrawsAndTheReferenceHasNone) {
  const RobotModel m = tetra();
  Params p = noisy();
  const std::vector<double> genes = randomGenes(m, p, 7);
  const double before = drawNoise(p, genes).frictionScale;
  p.noise.seed = 1;
  EXPECT_NE(drawNoise(p, genes).frictionScale, before);
  EXPECT_FALSE(noiseEnabled(referenceParams(p, 0.001).noise));
}

}  // namespace
}  // namespace leggen

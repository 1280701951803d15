// Checks on walks shared by the gait tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "leggen/control/genome_file.h"
#include "leggen/sim/walk.h"

namespace leggen::testing {

/// Expects two lists of walks to be the same to the last bit: outcome, D, G, B, F and samples.
inline void expectSameResults(const std::vector<WalkResult>& a, const std::vector<WalkResult>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].outcome, b[i].outcome) << i;
    EXPECT_EQ(a[i].distance, b[i].distance) << i;
    EXPECT_EQ(a[i].instability, b[i].instability) << i;
    EXPECT_EQ(a[i].contacts, b[i].contacts) << i;
    EXPECT_EQ(a[i].fitness, b[i].fitness) << i;
    EXPECT_EQ(a[i].samples, b[i].samples) << i;
  }
}

/// Whether a check of random genomes lets a walk's physics blow up, provided the walk stops there
/// cleanly (a reason, the failure fitness, finite figures).
enum class BlowUps { None, StoppedCleanly };

/// Walks random genomes (seeds 1..seeds) of `method` and `pattern` for the parameters' walk
/// time and checks that none blew up (or, with BlowUps::StoppedCleanly, that those that did were
/// stopped cleanly): each walked its full time (all samples) or was stopped by the fall rule
/// (earlier, with a reason), with finite figures either way. Returns how many blew up.
inline int expectRandomGenomesWalkSafely(const RobotModel& m, const Params& params, GaitMethod method,
                                         GaitPattern pattern, std::uint64_t seeds,
                                         BlowUps allowed = BlowUps::None) {
  int blownUp = 0;
  const GenomeLayout layout = genomeLayout(method, pattern, m, params);
  const long samples = std::lround(params.walk.time / params.physics.controlPeriod);
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    Rng rng(seed);
    const WalkResult r = runWalk(m, params, method, pattern, randomGenome(layout, rng));
    if (r.outcome == WalkOutcome::BlewUp) {
      ++blownUp;
      EXPECT_EQ(allowed, BlowUps::StoppedCleanly) << "seed " << seed << ": " << r.reason;
      EXPECT_EQ(r.fitness, params.walk.failureFitness) << "seed " << seed;
    }
    EXPECT_TRUE(std::isfinite(r.distance) && std::isfinite(r.instability) && std::isfinite(r.contacts) &&
                std::isfinite(r.fitness))
        << "seed " << seed;
    if (r.outcome == WalkOutcome::Completed) {
      EXPECT_DOUBLE_EQ(r.simulatedTime, params.walk.time) << "seed " << seed;
      EXPECT_EQ(r.samples, samples) << "seed " << seed;
    } else {
      EXPECT_LT(r.simulatedTime, params.walk.time) << "seed " << seed;
      EXPECT_FALSE(r.reason.empty()) << "seed " << seed;
    }
  }
  return blownUp;
}

/// The same genome walked twice gives bit-identical figures.
inline void expectWalksTwiceIdentically(const RobotModel& m, const Params& params, GaitMethod method,
                                        GaitPattern pattern, const std::vector<double>& genome) {
  const WalkResult a = runWalk(m, params, method, pattern, genome);
  const WalkResult b = runWalk(m, params, method, pattern, genome);
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.instability, b.instability);
  EXPECT_EQ(a.contacts, b.contacts);
  EXPECT_EQ(a.fitness, b.fitness);
  EXPECT_EQ(a.simulatedTime, b.simulatedTime);
}

}  // namespace leggen::testing

#include "control/gait_pattern.h"

#include <cmath>

#include "leggen/common/assert.h"

namespace leggen {

std::vector<double> gaitPhaseOffsets(GaitPattern pattern, int legCount) {
  LEG_ASSERT(legCount >= 2 && legCount % 2 == 0, "gaitPhaseOffsets: an even number of legs");
  const int pairs = legCount / 2;
  std::vector<double> offsets(legCount, 0.0);
  for (int p = 0; p < pairs; ++p) {
    for (int side = 0; side < 2; ++side) {
      double& o = offsets[2 * p + side];
      if (pattern == GaitPattern::Trot)
        o = ((p + side) % 2) * 0.5;  // diagonal groups half a cycle apart
      else
        o = static_cast<double>(pairs - 1 - p) / (2.0 * pairs) + 0.5 * side;  // wave, back first
    }
  }
  return offsets;
}

double legPhase(double t, double period, double offset) {
  const double x = t / period - offset;
  const double phase = x - std::floor(x);
  // x − floor(x) rounds up to 1 for tiny negative x; the cycle's start is 0.
  return phase < 1.0 ? phase : 0.0;
}

}  // namespace leggen

#include "leggen/sim/noise_envelope.h"

#include <bit>
#include <cmath>
#include <cstdint>

#include "leggen/common/rng.h"

namespace leggen {

bool noiseEnabled(const NoiseParams& noise) {
  return noise.friction > 0.0 || noise.contactSoftness > 0.0 || noise.timeStepSubdivisions > 0;
}

NoiseDraw drawNoise(const Params& params, std::span<const double> genome) {
  const NoiseParams& noise = params.noise;
  NoiseDraw p;
  p.timeStep = params.physics.timeStep;
  if (!noiseEnabled(noise)) return p;
  // The genome's bits, folded into one seed: any change of any gene gives another stream.
  std::uint64_t seed = Rng::deriveSeed(static_cast<std::uint64_t>(noise.seed), genome.size());
  for (std::size_t i = 0; i < genome.size(); ++i)
    seed = Rng::deriveSeed(seed, i, std::bit_cast<std::uint64_t>(genome[i]));
  Rng rng(seed);
  // Always the same draws in the same order, whichever parts are on.
  const double friction = rng.uniform(-1.0, 1.0);
  const double stiffness = rng.uniform(-1.0, 1.0);
  const double damping = rng.uniform(-1.0, 1.0);
  const auto extra = rng.below(static_cast<std::uint64_t>(noise.timeStepSubdivisions) + 1);
  p.frictionScale = 1.0 + noise.friction * friction;
  p.stiffnessScale = 1.0 + noise.contactSoftness * stiffness;
  p.dampingScale = 1.0 + noise.contactSoftness * damping;
  const long nominal = std::lround(params.physics.controlPeriod / params.physics.timeStep);
  p.timeStep = params.physics.controlPeriod / static_cast<double>(nominal + static_cast<long>(extra));
  if (extra == 0) p.timeStep = params.physics.timeStep;  // exactly the nominal step
  return p;
}

Params noisyParams(const Params& params, const NoiseDraw& perturbation) {
  Params p = params;
  p.physics.contactStiffness *= perturbation.stiffnessScale;
  p.physics.contactDamping *= perturbation.dampingScale;
  p.physics.timeStep = perturbation.timeStep;
  return p;
}

}  // namespace leggen

// A noise envelope for walks (docs/physics.md): each walk draws, from a seed made of its genome,
// small variations of the ground's friction, the contacts' softness and the time step, so that
// evolution cannot settle on one discretisation of the physics. The same genome always draws the
// same variations, so a walk stays a function of its robot, parameters and genome (replays and
// resumes are exact); two genomes that differ in any bit draw independent ones.
#pragma once

#include <span>

#include "leggen/robot/params.h"

namespace leggen {

/// The variations one walk draws.
struct NoiseDraw {
  double frictionScale = 1.0;   ///< multiplies the robot's friction coefficient
  double stiffnessScale = 1.0;  ///< multiplies physics.contact_stiffness
  double dampingScale = 1.0;    ///< multiplies physics.contact_damping
  double timeStep = 0.0;        ///< s, a whole fraction of the control period
};

/// Whether `noise` varies anything.
bool noiseEnabled(const NoiseParams& noise);

/// The variations of the walk of `genome` under `params` (none when the noise is off: scales 1,
/// the nominal step). Friction and each softness scale are uniform in [1 − x, 1 + x]; the step is
/// control_period / n with n uniform in n0 … n0 + subdivisions, n0 = control_period / time_step.
NoiseDraw drawNoise(const Params& params, std::span<const double> genome);

/// `params` with the perturbation's softness and step (the friction scale goes to the walk).
Params noisyParams(const Params& params, const NoiseDraw& perturbation);

}  // namespace leggen

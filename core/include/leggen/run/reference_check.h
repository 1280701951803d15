// The reference check of a champion (docs/physics.md): the same genome walked again at finer time
// steps, to tell what the champion really does from what it gained from the discretisation of
// the step it was evolved at. Walking is chaotic, so one fine step is no reference by itself: the
// check walks at several (each half the one before) and keeps the walk of the median distance.
#pragma once

#include <span>
#include <vector>

#include "leggen/run/evaluator.h"

namespace leggen {

/// One walk of the check.
struct ReferenceWalk {
  double timeStep = 0.0;  ///< s
  WalkResult result;
};

struct ReferenceCheck {
  std::vector<ReferenceWalk> walks;  ///< coarsest step first
  std::size_t median = 0;            ///< index in `walks` of the walk of the median distance
  const ReferenceWalk& reference() const { return walks.at(median); }
};

/// The parameters of the reference walk at `timeStep`: `params` with that time step, the exact
/// solver (dWorldStep; QuickStep's iterations are an approximation, and its random reordering
/// would make walks in threads differ), friction along the slip (the fixed directions are a
/// known error, never a reference) and no noise envelope.
Params referenceParams(const Params& params, double timeStep);

/// The time steps of a check: `verify.timeStep` / 2^i, i = 0 .. verify.steps − 1 (s).
std::vector<double> referenceTimeSteps(const VerifyParams& verify);

/// Walks `genes` under `setup` at each of `timeSteps` (in parallel, at most `threads` at once;
/// the result does not depend on it) and picks the median. For an even count the lower of the
/// two middle distances is the median. Precondition: `timeSteps` is not empty.
/// @throws InputError on a bad genome.
ReferenceCheck checkAtReference(const WalkSetup& setup, std::span<const double> genes,
                                const std::vector<double>& timeSteps, int threads = 2);

/// The check of `walks` (coarsest step first): the walk of the median distance picked as in
/// checkAtReference. Precondition: `walks` is not empty.
ReferenceCheck referenceCheckOf(std::vector<ReferenceWalk> walks);

/// Whether `check` walked exactly at `timeSteps`.
bool sameTimeSteps(const ReferenceCheck& check, const std::vector<double>& timeSteps);

/// |D_reference / D − 1|, the check's relative gap in distance; infinite when D is 0 and the
/// reference is not.
double referenceGap(double distance, double referenceDistance);

}  // namespace leggen

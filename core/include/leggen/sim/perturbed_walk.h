// Walks on drawn worlds (leggen/sim/perturbation.h), and how a genome is scored on a world that
// has a perturbation set.
//
// The controller is always made for the nominal robot (it does not know the world it meets);
// the physics gets the drawn robot, terrain, friction and disturbances.
//
// Seeds: during evolution the k-th world of a genome is drawn from a seed made of the genome's
// bits, so its score is a function of the genome alone (replays and resumes are exact, and the
// same genome always meets the same worlds); a robustness trial's world is drawn from its index
// alone, so every champion is measured on the same worlds.
#pragma once

#include <cstdint>
#include <span>

#include "leggen/sim/perturbation.h"
#include "leggen/sim/walk.h"

namespace leggen {

/// Which drawn world a walk is on: a trial of the world's perturbation set, varying `kinds`
/// (0: the nominal world).
struct PerturbationTrial {
  int index = 0;
  PerturbationKinds kinds = kAllPerturbationKinds;
};

/// The seed of robustness trial `index`, the same for every genome.
std::uint64_t trialSeed(int index);
/// The seed of the k-th world `genome` is scored on during evolution.
std::uint64_t genomeWorldSeed(std::span<const double> genome, int k);

/// One walk of `genome` on the world `draw` makes of `world` (the world's perturbation set is
/// not drawn again). @throws InputError on a bad genome, or a drawn robot outside the robot
/// file's ranges.
WalkResult runDrawnWalk(const RobotModel& model, const Params& params, GaitMethod method, GaitPattern pattern,
                        std::span<const double> genome, const WorldSpec& world, const PerturbationDraw& draw,
                        const WalkOptions& options = {});

/// Whether scoreGenome scores a genome over drawn worlds (not a trial): `world` varies something
/// and params.robustness.worlds > 0.
bool scoresOverDrawnWorlds(const Params& params, const WorldSpec* world);
/// The walks scoreGenome makes for one genome: 1, or K on a world that varies something.
int walksPerGenome(const Params& params, const WorldSpec* world, const PerturbationTrial* trial = nullptr);

/// What a run scores `genome` by, on options.world:
///  - with `trial`: the one walk on that trial's world;
///  - on a world whose perturbation set varies something, with params.robustness.worlds = K > 0:
///    K walks on the genome's drawn worlds; F is their mean or quantile (params.robustness), D, G
///    and B their means, the outcome the worst one (blew up, then fell), and the time and samples
///    their sums;
///  - otherwise the genome's walk on the nominal world (runWalk).
WalkResult scoreGenome(const RobotModel& model, const Params& params, GaitMethod method, GaitPattern pattern,
                       std::span<const double> genome, const WalkOptions& options,
                       const PerturbationTrial* trial = nullptr);

}  // namespace leggen

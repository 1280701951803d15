// Method (b), Locus: a finite-state machine of endpoint positions, turned into joint angles by
// inverse kinematics (docs/method.md).
//
// Genome, for each learned state s (the first S/2 of the S states) and each leg: the endpoint's
// target at the end of state s, s<s>.<leg>.x and s<s>.<leg>.y (m, in the leg's plane, relative to
// the hip: x forward, y up; the endpoint is the bottom of the level paw, or the shin's tip), then
// the state's speed constant s<s>.k in [velocity_min, velocity_max]. The same order as Angles,
// with (x, y) in place of (hip, knee). Mirrored states s + S/2 give leg l the targets of its mirror
// leg in state s, and the same k.
//
// Bounds: x and y range over the bounding box of the leg's reach (computeLegReach): every
// endpoint position the joint limits allow is inside, and each side of the box is touched by
// some pose. For the paper's legs: x ∈ [−0.2561, 0.2360] m, y ∈ [−0.30, 0] m (2 joints) and
// y ∈ [−0.35, −0.05] m (3 joints, paw 0.05 m). The workspace is an arc-shaped band, not a box:
// about a quarter of the box is reachable, and a target out of reach gives the closest reachable
// pose within the limits (never a failure).
//
// Controller: at construction, inverse kinematics once per learned state and leg, warm-started
// from the same leg's solution of the previous state (the first state from the rest pose with the
// knee at the middle of its range, ikStartPose); the mirrored states take the mirror legs' joint
// angles, so the mirrored half is the exact left/right swap in joint angles too. The resulting
// joint-angle table drives the same synchronised JointStateMachine as Angles.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "control/angles_gait.h"
#include "leggen/control/gait.h"

namespace leggen {

/// Endpoint targets of every state (mirrored states included), leg-major: x, y of leg 0, x, y of
/// leg 1, ... (m, hip frame); and each state's k.
struct LocusTable {
  std::vector<std::vector<double>> targets;  ///< [state][2 × leg], m
  std::vector<double> k;                     ///< [state]
};

GenomeLayout locusGenomeLayout(const RobotModel& model, const GaitParams& gait);
/// Expands a genome (checked by the caller) into the table, mirroring the learned half.
LocusTable expandLocusGenome(const RobotModel& model, const GaitParams& gait, std::span<const double> genome);

/// The joint angles (hip, knee per leg, rad) of every state, by inverse kinematics as described
/// above, with the same k. `residuals`, if given, receives per state and leg the distance (m)
/// from the reached endpoint to the target (0 up to rounding when the target is reachable).
AnglesTable solveLocusTable(const RobotModel& model, const LocusTable& table,
                            std::vector<std::vector<double>>* residuals = nullptr);

/// The Locus controller for a checked genome: solveLocusTable, then a JointStateMachine.
std::unique_ptr<GaitController> makeLocusController(const RobotModel& model, const Params& params,
                                                    std::span<const double> genome);

}  // namespace leggen

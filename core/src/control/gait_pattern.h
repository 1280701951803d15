// Gait patterns as phase offsets (docs/genome-file.md), for the phased Ellipse method.
//
// Every leg runs the same cycle of period T; leg l runs it delayed by its phase offset o_l, a
// fraction of the cycle in [0, 1): its phase at time t is φ_l(t) = frac(t / T − o_l), so leg l
// reaches any point of the cycle (the start of its swing, say) o_l·T later than a leg with offset
// 0. Legs are numbered as in RobotModel: pairs front to back, leg 2p the left leg of pair p, leg
// 2p + 1 the right one.
//
//   Trot: diagonal legs in phase, the two diagonal groups half a cycle apart:
//         o(2p + side) = ((p + side) mod 2) / 2, side 0 = left, 1 = right.
//         Four legs: FL, BR at 0 and FR, BL at 1/2. Six legs, the tripod: FL, MR, BL at 0 and
//         FR, ML, BR at 1/2.
//   Walk: one leg at a time, a back-to-front wave on each side, the sides half a cycle apart.
//         With P pairs: o(left leg of pair p) = (P − 1 − p) / (2P), o(right leg) = that + 1/2.
//         Four legs: BL 0, FL 1/4, BR 1/2, FR 3/4 (the four-beat lateral sequence).
//         Six legs: BL 0, ML 1/6, FL 1/3, BR 1/2, MR 2/3, FR 5/6.
//         The offsets are L distinct multiples of 1/L, so the legs start their swings one at a
//         time, T/L apart; with a stance fraction of at least 1 − 1/L no two legs swing at once.
#pragma once

#include <vector>

#include "leggen/control/gait.h"

namespace leggen {

/// Phase offset o_l of every leg, in [0, 1), for `legCount` legs (even, >= 2); see above.
std::vector<double> gaitPhaseOffsets(GaitPattern pattern, int legCount);

/// φ = frac(t / period − offset), in [0, 1): where in its cycle a leg with `offset` is at `t` (s).
/// Precondition: period > 0.
double legPhase(double t, double period, double offset);

}  // namespace leggen

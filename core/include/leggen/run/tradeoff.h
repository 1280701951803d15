// The speed–stability trade-off of walks: which walks are on the front of distance D (more is
// better) against instability G (less is better), and how much of the plane the front covers.
//
// A walk can be on the front only if it completed and stood on about half its legs:
// |B − L/2| <= contactTolerance, the same contact rule the single-objective fitness F rewards with
// its (B − L/2)² term, kept as a constraint so the front stays two-dimensional and can be drawn on
// the D–G scatter. The hypervolume is the area the front dominates up to the reference point
// (D = 0 m, G = referenceInstability): walks that go nowhere or shake more than the reference add
// nothing. One rule for the window, the report and the multi-objective optimizer's scores.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "leggen/ga/optimizer.h"
#include "leggen/run/run_folder.h"

namespace leggen {

struct TradeoffRule {
  int legCount = 4;                   ///< L
  double contactTolerance = 1.0;      ///< largest |B − L/2| of a walk on the front
  double referenceInstability = 2.0;  ///< rad/s, G of the hypervolume's reference point
};

/// The rule of a run's walks: its robot's legs, the tolerance and reference of its parameters.
TradeoffRule tradeoffRule(const WalkSetup& setup);

/// How far `walk` is from being allowed on the front: 0 when it is; otherwise the excess of
/// |B − L/2| over the tolerance, plus L when it did not complete (fell, blew up, crashed), so
/// every unfinished walk ranks behind every finished one.
double tradeoffViolation(const WalkResult& walk, const TradeoffRule& rule);

/// A walk's score for the optimizer: F, and with `objectives` = 2 (NSGA-II's default) the
/// objectives (−D, G) to minimise with tradeoffViolation as the constraint; with 3, (−D, G,
/// |B − L/2|) with only an unfinished walk infeasible. No objectives for single-objective runs.
Optimizer::Score tradeoffScore(const WalkResult& walk, const TradeoffRule& rule, std::size_t objectives);

/// Indices (ascending) of the walks on the front: feasible, and no other feasible walk has
/// D' >= D and G' <= G with one of them strict. Of walks with the same D and G, the first is kept.
std::vector<std::size_t> tradeoffFront(std::span<const WalkResult> walks, const TradeoffRule& rule);

/// The area (m · rad/s) dominated by the feasible walks, bounded by the reference point.
double tradeoffHypervolume(std::span<const WalkResult> walks, const TradeoffRule& rule);

/// For each generation present in `rows` (ascending), the hypervolume of every walk up to and
/// including it: how the run's front grew.
struct GenerationHypervolume {
  int generation = 0;
  double hypervolume = 0.0;
  std::size_t frontSize = 0;
};
std::vector<GenerationHypervolume> hypervolumeByGeneration(const std::vector<WalkRow>& rows,
                                                           const TradeoffRule& rule);

}  // namespace leggen

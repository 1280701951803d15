// Pareto dominance, non-dominated fronts, crowding distance and hypervolume: the geometry of
// multi-objective selection (NSGA-II) and of drawing and judging its fronts. Every objective is
// MINIMISED. Pure functions: no state, safe to call from any thread.
#pragma once

#include <cstddef>
#include <vector>

#include "leggen/ga/genome.h"

namespace leggen {

/// A point in objective space, one value per objective.
using ObjectiveVector = std::vector<double>;

/// a Pareto-dominates b: a is no worse in every objective and better in at least one.
/// Precondition: a.size() == b.size().
bool dominates(const ObjectiveVector& a, const ObjectiveVector& b);

/// Constrained domination (violation 0 = feasible, larger = worse): a feasible point beats an
/// infeasible one, of two infeasible points the smaller violation wins, and two feasible points
/// compare by Pareto dominance. Two infeasible points of equal violation dominate neither way.
bool constrainedDominates(const ObjectiveVector& a, double violationA, const ObjectiveVector& b,
                          double violationB);

/// Fast non-dominated sort under constrained domination: fronts[0] holds the points no other
/// point dominates, fronts[1] those dominated only by fronts[0], and so on. Indices ascend within
/// each front; every index appears once. `violations` may be empty (all feasible), else one per
/// point. Precondition: every point has the same number of objectives.
std::vector<std::vector<std::size_t>> nonDominatedFronts(const std::vector<ObjectiveVector>& points,
                                                         const std::vector<double>& violations = {});

/// Crowding distance of each member of `front` (indices into `points`), in the order of `front`:
/// for each objective the members are ordered by it (ties by their position in `front`, a stable
/// sort, so the result is deterministic); the two ends get +infinity and every other member adds
/// (next - previous) / (max - min) of its neighbours (nothing when max == min). A front of one or
/// two members is all +infinity.
std::vector<double> crowdingDistance(const std::vector<ObjectiveVector>& points,
                                     const std::vector<std::size_t>& front);

/// Indices, ascending, of the evaluated, feasible (violation 0) members with objectives that no
/// other such member dominates: the front a run has found. Equal points are all kept.
/// Precondition: those members have the same number of objectives.
std::vector<std::size_t> paretoFront(const std::vector<Individual>& population);

/// The volume of the region dominated by `points` and bounded by `reference` (Lebesgue measure of
/// the union of the boxes [p, reference]), exact for 2 and 3 objectives. A point that is not
/// strictly better than the reference in every objective adds nothing.
/// Preconditions: reference has 2 or 3 values; every point as many; all finite.
double hypervolume(const std::vector<ObjectiveVector>& points, const ObjectiveVector& reference);

}  // namespace leggen

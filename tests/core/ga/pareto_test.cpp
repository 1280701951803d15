#include "leggen/ga/pareto.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "leggen/common/rng.h"

namespace leggen {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Fronts = std::vector<std::vector<std::size_t>>;

TEST(ParetoTest, Dominance) {
  EXPECT_TRUE(dominates({1, 2}, {2, 3}));
  EXPECT_TRUE(dominates({1, 2}, {1, 3}));   // equal in one, better in the other
  EXPECT_FALSE(dominates({1, 2}, {1, 2}));  // equal points: neither
  EXPECT_FALSE(dominates({1, 3}, {2, 2}));  // a trade-off: neither way
  EXPECT_FALSE(dominates({2, 2}, {1, 3}));
  EXPECT_FALSE(dominates({2, 3}, {1, 2}));
  EXPECT_TRUE(dominates({0, 0, 1}, {0, 0, 2}));
}

TEST(ParetoTest, ConstrainedDominance) {
  // Feasible beats infeasible whatever the objectives.
  EXPECT_TRUE(constrainedDominates({5, 5}, 0.0, {0, 0}, 0.1));
  EXPECT_FALSE(constrainedDominates({0, 0}, 0.1, {5, 5}, 0.0));
  // Of two infeasible points the smaller violation wins, whatever the objectives.
  EXPECT_TRUE(constrainedDominates({9, 9}, 0.1, {0, 0}, 0.5));
  EXPECT_FALSE(constrainedDominates({0, 0}, 0.5, {9, 9}, 0.1));
  // Equal violations: neither.
  EXPECT_FALSE(constrainedDominates({0, 0}, 0.2, {1, 1}, 0.2));
  EXPECT_FALSE(constrainedDominates({1, 1}, 0.2, {0, 0}, 0.2));
  // Both feasible: Pareto dominance.
  EXPECT_TRUE(constrainedDominates({1, 2}, 0.0, {2, 3}, 0.0));
  EXPECT_FALSE(constrainedDominates({1, 3}, 0.0, {2, 2}, 0.0));
}

// p0 (1,5), p1 (2,3), p2 (4,1), p3 (3,4), p4 (5,5), p5 = p1, p6 (4,2). By hand: nothing has
// f1 <= 1 but p0, nothing f2 <= 1 but p2, p1 and p5 only tie each other: front 0 = {0, 1, 2, 5}.
// p3 and p6 are beaten by p1 and p2 only, and not by each other: front 1. p4 is beaten by p3.
const std::vector<ObjectiveVector> kPoints{{1, 5}, {2, 3}, {4, 1}, {3, 4}, {5, 5}, {2, 3}, {4, 2}};

TEST(ParetoTest, FrontsOfAHandMadeSet) {
  EXPECT_EQ(nonDominatedFronts(kPoints), (Fronts{{0, 1, 2, 5}, {3, 6}, {4}}));
}

// The same points with p2 (violation 0.5) and p6 (0.2) infeasible: among the feasible ones p3 is
// beaten by p1 and p4 by p3; the infeasible ones follow, the smaller violation first.
TEST(ParetoTest, FrontsWithConstraints) {
  const std::vector<double> violations{0, 0, 0.5, 0, 0, 0, 0.2};
  EXPECT_EQ(nonDominatedFronts(kPoints, violations), (Fronts{{0, 1, 5}, {3}, {4}, {6}, {2}}));
}

TEST(ParetoTest, FrontsOfEmptyAndSingleSets) {
  EXPECT_TRUE(nonDominatedFronts({}).empty());
  EXPECT_EQ(nonDominatedFronts({{1, 1}}), (Fronts{{0}}));
}

// a (0,4), b (1,2), c (2,1), d (5,0). First objective: order a b c d, span 5: b gets (2 - 0)/5 =
// 0.4, c (5 - 1)/5 = 0.8. Second: order d c b a, span 4: c gets (2 - 0)/4 = 0.5, b (4 - 1)/4 =
// 0.75. So b = 1.15, c = 1.3, the ends infinite.
TEST(ParetoTest, CrowdingDistanceByHand) {
  const std::vector<ObjectiveVector> points{{0, 4}, {1, 2}, {2, 1}, {5, 0}};
  const std::vector<double> d = crowdingDistance(points, {0, 1, 2, 3});
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0], kInf);
  EXPECT_DOUBLE_EQ(d[1], 1.15);
  EXPECT_DOUBLE_EQ(d[2], 1.3);
  EXPECT_EQ(d[3], kInf);
  // Only the members of the front count, in the front's order.
  const std::vector<double> part = crowdingDistance(points, {3, 1, 0});
  // b alone in the middle: (5 - 0)/5 + (4 - 0)/4 = 2.
  EXPECT_EQ(part, (std::vector<double>{kInf, 2.0, kInf}));
}

// (0,3), (1,1), (1,1), (3,0): the two equal points are ordered by their position in the front.
// Front {0,1,2,3}: first objective, p1 gets (1 - 0)/3, p2 (3 - 1)/3; the second objective orders
// p3 p1 p2 p0 and gives the same: p1 = 2/3, p2 = 4/3. Given in reverse, p2 comes first and the
// shares swap.
TEST(ParetoTest, CrowdingTiesFollowTheFrontsOrder) {
  const std::vector<ObjectiveVector> points{{0, 3}, {1, 1}, {1, 1}, {3, 0}};
  const std::vector<double> forward = crowdingDistance(points, {0, 1, 2, 3});
  EXPECT_EQ(forward[0], kInf);
  EXPECT_DOUBLE_EQ(forward[1], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(forward[2], 4.0 / 3.0);
  EXPECT_EQ(forward[3], kInf);
  const std::vector<double> reverse = crowdingDistance(points, {3, 2, 1, 0});
  EXPECT_DOUBLE_EQ(reverse[1], 2.0 / 3.0);  // p2
  EXPECT_DOUBLE_EQ(reverse[2], 4.0 / 3.0);  // p1
}

TEST(ParetoTest, CrowdingOfSmallAndFlatFronts) {
  const std::vector<ObjectiveVector> points{{1, 1}, {1, 2}, {1, 3}};
  EXPECT_EQ(crowdingDistance(points, {1}), (std::vector<double>{kInf}));
  EXPECT_EQ(crowdingDistance(points, {0, 2}), (std::vector<double>{kInf, kInf}));
  // The first objective is flat (span 0, no NaN); the second gives the middle (3 - 1)/2.
  EXPECT_EQ(crowdingDistance(points, {0, 1, 2}), (std::vector<double>{kInf, 1.0, kInf}));
}

TEST(ParetoTest, ParetoFrontOfAPopulation) {
  std::vector<Individual> pop(6);
  const std::vector<ObjectiveVector> objectives{{1, 5}, {2, 3}, {0, 0}, {3, 4}, {0, 0}, {4, 1}};
  for (std::size_t i = 0; i < pop.size(); ++i) {
    pop[i].genes = {0.0};
    pop[i].objectives = objectives[i];
    pop[i].evaluated = true;
  }
  pop[2].violation = 1.0;    // infeasible: left out, though it would dominate everything
  pop[4].evaluated = false;  // not scored yet: left out
  EXPECT_EQ(paretoFront(pop), (std::vector<std::size_t>{0, 1, 5}));  // 3 is beaten by 1
}

// Boxes by hand: (1,3), (2,2), (3,1) under (4,4) are a staircase of 3 + 2 + 1 = 6 unit squares.
TEST(HypervolumeTest, TwoObjectivesByHand) {
  const ObjectiveVector ref{4, 4};
  EXPECT_DOUBLE_EQ(hypervolume({{1, 3}, {2, 2}, {3, 1}}, ref), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({{3, 1}, {1, 3}, {2, 2}}, ref), 6.0);  // any order
  // A dominated point, points on or beyond the reference's faces: nothing more.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 3}, {2, 2}, {3, 1}, {3, 3}, {4, 0}, {0, 4}, {5, -1}}, ref), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({}, ref), 0.0);
  EXPECT_DOUBLE_EQ(hypervolume({{0.5, 0.25}}, {1, 1}), 0.5 * 0.75);
}

// One box: 1 × 2 × 3. Two boxes, (0,0,1) and (1,1,0) under (2,2,2): 4 + 2 minus their overlap
// [1,2]^3 = 1, so 5.
TEST(HypervolumeTest, ThreeObjectivesByHand) {
  EXPECT_DOUBLE_EQ(hypervolume({{1, 1, 1}}, {2, 3, 4}), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({{0, 0, 1}, {1, 1, 0}}, {2, 2, 2}), 5.0);
  EXPECT_DOUBLE_EQ(hypervolume({{0, 0, 1}, {1, 1, 0}, {1, 1, 1}, {0, 0, 2}}, {2, 2, 2}), 5.0);
  EXPECT_DOUBLE_EQ(hypervolume({{1, 1, 1}, {1, 1, 1}}, {2, 2, 2}), 1.0);  // duplicates count once
}

// Inclusion-exclusion over every non-empty subset S: the union's volume is
// sum (-1)^(|S|+1) prod_i (ref_i - max_{p in S} p_i), the boxes' intersections being boxes.
double inclusionExclusion(const std::vector<ObjectiveVector>& points, const ObjectiveVector& ref) {
  const std::size_t n = points.size();
  double total = 0.0;
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    ObjectiveVector corner(ref.size(), -kInf);
    int members = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!(mask & (1u << k))) continue;
      ++members;
      for (std::size_t i = 0; i < ref.size(); ++i) corner[i] = std::max(corner[i], points[k][i]);
    }
    double box = 1.0;
    for (std::size_t i = 0; i < ref.size(); ++i) box *= std::max(0.0, ref[i] - corner[i]);
    total += (members % 2 == 1 ? box : -box);
  }
  return total;
}

TEST(HypervolumeTest, MatchesInclusionExclusionOnRandomSets) {
  Rng rng(7);
  for (std::size_t m : {2u, 3u}) {
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<ObjectiveVector> points(1 + rng.below(9));
      for (ObjectiveVector& p : points) {
        p.resize(m);
        for (double& x : p) x = rng.uniform(-0.2, 1.2);  // some beyond the reference
      }
      const ObjectiveVector ref(m, 1.0);
      EXPECT_NEAR(hypervolume(points, ref), inclusionExclusion(points, ref), 1e-12) << m << " " << trial;
    }
  }
}

// Integer points in [0, 10)^3 under (10, 10, 10): the volume is the number of unit cells [c, c+1]
// that some point's box covers (a cell is covered when a point is <= its lower corner).
TEST(HypervolumeTest, MatchesAGridCountOnIntegerPoints) {
  Rng rng(11);
  for (std::size_t m : {2u, 3u}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<ObjectiveVector> points(1 + rng.below(40));
      for (ObjectiveVector& p : points) {
        p.resize(m);
        for (double& x : p) x = static_cast<double>(rng.below(10));
      }
      long cells = 0;
      const int zMax = m == 3 ? 10 : 1;
      for (int x = 0; x < 10; ++x) {
        for (int y = 0; y < 10; ++y) {
          for (int z = 0; z < zMax; ++z) {
            cells += std::any_of(points.begin(), points.end(), [&](const ObjectiveVector& p) {
              return p[0] <= x && p[1] <= y && (m == 2 || p[2] <= z);
            });
          }
        }
      }
      EXPECT_EQ(hypervolume(points, ObjectiveVector(m, 10.0)), static_cast<double>(cells))
          << m << " " << trial;
    }
  }
}

}  // namespace
}  // namespace leggen

// Helpers shared by the NSGA-II tests: multi-objective test problems and a driver.
#pragma once

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "leggen/ga/nsga2.h"
#include "leggen/ga/pareto.h"

namespace leggen::testing {

using MultiObjective = std::function<Optimizer::Score(const Genes&)>;

/// Zitzler, Deb and Thiele's ZDT1, ZDT2 and ZDT3 on [0, 1]^n, both objectives minimised:
/// f1 = x1, g = 1 + 9 sum_{i>1} x_i / (n - 1), f2 = g h(f1, g) with h = 1 - sqrt(f1/g),
/// 1 - (f1/g)^2 and 1 - sqrt(f1/g) - (f1/g) sin(10 pi f1). The scalar fitness (unused by the
/// selection) is -(f1 + f2).
inline MultiObjective zdt(int id) {
  return [id](const Genes& x) {
    double sum = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
    const double g = 1.0 + 9.0 * sum / static_cast<double>(x.size() - 1);
    const double f1 = x[0];
    const double r = f1 / g;
    double h = 1.0 - std::sqrt(r);
    if (id == 2) h = 1.0 - r * r;
    if (id == 3) h = 1.0 - std::sqrt(r) - r * std::sin(10.0 * std::numbers::pi * f1);
    const double f2 = g * h;
    return Optimizer::Score{-(f1 + f2), {f1, f2}, 0.0};
  };
}

/// Scores every pending genome, last index first (the order must not matter to the optimizer).
inline void scorePendingObjectives(Optimizer& opt, const MultiObjective& f) {
  const std::vector<std::size_t> pending = opt.pendingEvaluations();
  for (auto it = pending.rbegin(); it != pending.rend(); ++it)
    opt.setScore(*it, f(opt.population()[*it].genes));
}

inline void runToEnd(Optimizer& opt, const MultiObjective& f) {
  for (;;) {
    scorePendingObjectives(opt, f);
    if (opt.done()) return;
    opt.advance();
  }
}

inline std::vector<ObjectiveVector> objectivesOf(const std::vector<Individual>& members) {
  std::vector<ObjectiveVector> points;
  for (const Individual& ind : members) points.push_back(ind.objectives);
  return points;
}

}  // namespace leggen::testing

#include "leggen/run/reference_check.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>
#include <thread>

#include "leggen/sim/walk.h"

namespace leggen {

Params referenceParams(const Params& params, double timeStep) {
  Params p = params;
  p.physics.timeStep = timeStep;
  p.physics.frictionDirections = FrictionDirections::Slip;
  p.physics.stepper = Stepper::Step;
  p.noise = NoiseParams{};
  return p;
}

std::vector<double> referenceTimeSteps(const VerifyParams& verify) {
  std::vector<double> steps;
  for (int i = 0; i < verify.steps; ++i) steps.push_back(verify.timeStep / (1 << i));
  return steps;
}

ReferenceCheck checkAtReference(const WalkSetup& setup, std::span<const double> genes,
                                const std::vector<double>& timeSteps, int threads) {
  const RobotModel model = buildRobotModel(setup.robot, setup.robotSource);
  ReferenceCheck check;
  check.walks.resize(timeSteps.size());
  for (std::size_t i = 0; i < timeSteps.size(); ++i) check.walks[i].timeStep = timeSteps[i];
  // Each walk builds its own world, so walks in threads give what they give alone. The finest
  // steps cost the most: take them first.
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(timeSteps.size());
  auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < timeSteps.size();) {
      const std::size_t i = timeSteps.size() - 1 - k;
      try {
        check.walks[i].result =
            scoreGenome(model, referenceParams(setup.params, timeSteps[i]), setup.method, setup.pattern,
                        genes, worldOptions(setup), setup.trial ? &*setup.trial : nullptr);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::clamp(threads, 1, static_cast<int>(timeSteps.size()));
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);

  return referenceCheckOf(std::move(check.walks));
}

ReferenceCheck referenceCheckOf(std::vector<ReferenceWalk> walks) {
  ReferenceCheck check;
  check.walks = std::move(walks);
  std::vector<std::size_t> order(check.walks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return check.walks[a].result.distance < check.walks[b].result.distance;
  });
  check.median = order[(order.size() - 1) / 2];
  return check;
}

bool sameTimeSteps(const ReferenceCheck& check, const std::vector<double>& timeSteps) {
  if (check.walks.size() != timeSteps.size()) return false;
  for (std::size_t i = 0; i < timeSteps.size(); ++i)
    if (check.walks[i].timeStep != timeSteps[i]) return false;
  return true;
}

double referenceGap(double distance, double referenceDistance) {
  if (distance == 0.0) return referenceDistance == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return std::abs(referenceDistance / distance - 1.0);
}

}  // namespace leggen

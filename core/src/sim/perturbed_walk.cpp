#include "leggen/sim/perturbed_walk.h"

#include <bit>
#include <vector>

#include "leggen/common/assert.h"
#include "leggen/common/error.h"
#include "leggen/common/rng.h"
#include "leggen/control/expressed_genome.h"
#include "leggen/stats/descriptive.h"

namespace leggen {
namespace {

// Tags that keep the two seed streams apart.
constexpr std::uint64_t kTrialStream = 0x7472'6961'6c73ULL;   // "trials"
constexpr std::uint64_t kGenomeStream = 0x6765'6e6f'6d65ULL;  // "genome"

int severity(WalkOutcome outcome) {
  switch (outcome) {
    case WalkOutcome::Completed: return 0;
    case WalkOutcome::Fell: return 1;
    case WalkOutcome::BlewUp: return 2;
    case WalkOutcome::Crashed: return 3;
  }
  return 0;
}

WalkResult combine(const std::vector<WalkResult>& walks, const RobustnessParams& rule) {
  WalkResult r;
  std::vector<double> fitness;
  const double n = static_cast<double>(walks.size());
  for (std::size_t k = 0; k < walks.size(); ++k) {
    const WalkResult& w = walks[k];
    r.distance += w.distance / n;
    r.instability += w.instability / n;
    r.contacts += w.contacts / n;
    r.simulatedTime += w.simulatedTime;
    r.samples += w.samples;
    fitness.push_back(w.fitness);
    if (severity(w.outcome) > severity(r.outcome)) {
      r.outcome = w.outcome;
      r.reason = "world " + std::to_string(k + 1) + " of " + std::to_string(walks.size()) + ": " + w.reason;
    }
  }
  r.fitness = rule.score == RobustScore::Mean ? mean(fitness) : quantile(fitness, rule.quantile);
  return r;
}

}  // namespace

std::uint64_t trialSeed(int index) {
  return Rng::deriveSeed(kTrialStream, static_cast<std::uint64_t>(index));
}

std::uint64_t genomeWorldSeed(std::span<const double> genome, int k) {
  std::uint64_t seed = Rng::deriveSeed(kGenomeStream, genome.size());
  for (std::size_t i = 0; i < genome.size(); ++i)
    seed = Rng::deriveSeed(seed, i, std::bit_cast<std::uint64_t>(genome[i]));
  return Rng::deriveSeed(seed, static_cast<std::uint64_t>(k));
}

WalkResult runDrawnWalk(const RobotModel& model, const Params& params, GaitMethod method, GaitPattern pattern,
                        std::span<const double> genome, const WorldSpec& world, const PerturbationDraw& draw,
                        const WalkOptions& options) {
  const ExpressedGenome expressed = expressGenome(method, pattern, model, params, genome);
  const RobotModel& robot = expressed.robot(model);
  std::unique_ptr<GaitController> controller =
      makeGaitController(method, pattern, robot, params, expressed.gaitGenes);
  const RobotModel drawn = buildRobotModel(perturbedRobot(robot.spec(), draw), robot.name() + " (perturbed)");
  const WorldSpec drawnWorld = perturbedWorld(world, draw);
  WalkOptions o = options;
  o.world = &drawnWorld;
  o.frictionScale *= draw.frictionScale;
  o.disturbance = &draw;
  return runWalk(drawn, params, *controller, genome, o);
}

bool scoresOverDrawnWorlds(const Params& params, const WorldSpec* world) {
  return world && variesAnything(world->perturbations) && params.robustness.worlds > 0;
}

int walksPerGenome(const Params& params, const WorldSpec* world, const PerturbationTrial* trial) {
  return !trial && scoresOverDrawnWorlds(params, world) ? params.robustness.worlds : 1;
}

WalkResult scoreGenome(const RobotModel& model, const Params& params, GaitMethod method, GaitPattern pattern,
                       std::span<const double> genome, const WalkOptions& options,
                       const PerturbationTrial* trial) {
  const WorldSpec* world = options.world;
  if (trial) {
    LEG_DEMAND(world, "a perturbation trial needs a world");
    const PerturbationDraw draw =
        drawPerturbation(world->perturbations, trialSeed(trial->index), trial->kinds);
    return runDrawnWalk(model, params, method, pattern, genome, *world, draw, options);
  }
  if (!scoresOverDrawnWorlds(params, world)) return runWalk(model, params, method, pattern, genome, options);
  std::vector<WalkResult> walks;
  for (int k = 0; k < params.robustness.worlds; ++k) {
    const PerturbationDraw draw = drawPerturbation(world->perturbations, genomeWorldSeed(genome, k));
    walks.push_back(runDrawnWalk(model, params, method, pattern, genome, *world, draw, options));
  }
  return combine(walks, params.robustness);
}

}  // namespace leggen

#include "leggen/sim/bench.h"

#include <time.h>

#include <cmath>
#include <numbers>

#include "control/leg_geometry.h"
#include "leggen/ga/optimizer.h"
#include "leggen/ga/optimizer_settings.h"
#include "leggen/kinematics/leg_ik.h"
#include "sim/ode_world.h"
#include "sim/robot_body.h"

namespace leggen {

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double timeBareOdeWalk(const RobotModel& model, const Params& params, const std::vector<double>& commands,
                       long steps) {
  const PhysicsParams& ph = params.physics;
  const long stepsPerControl = std::lround(ph.controlPeriod / ph.timeStep);
  const int iterations = ph.stepper == Stepper::QuickStep ? ph.quickStepIterations : 0;
  const double start = processCpuSeconds();
  {
    // Built exactly as a walk builds its world (sim/walk.cpp): same start pose, same contacts.
    sim::OdeWorld world(ph.gravity, ph.jointStiffness, ph.jointDamping, ph.timeStep);
    const dSurfaceParameters surface = sim::groundSurface(
        model.spec().materials.friction, ph.contactStiffness, ph.contactDamping, ph.timeStep);
    const sim::RobotBodies robot = sim::buildRobotBodies(world, model, {0.0, sim::startHeight(model), 0.0},
                                                         {1, 0, 0, 0, 1, 0, 0, 0, 1}, ph.jointMotor);
    std::vector<dJointID> motors;
    for (const sim::LegBodies& leg : robot.legs) {
      motors.push_back(leg.hipMotor);
      motors.push_back(leg.kneeMotor);
      if (leg.ankle) motors.push_back(leg.ankleMotor);
    }
    dRandSetSeed(0);
    std::size_t next = 0;
    for (long s = 0; s < steps; ++s) {
      if (s % stepsPerControl == 0)
        for (dJointID m : motors)
          if (next < commands.size()) sim::setMotorSpeed(m, commands[next++]);
      for (dGeomID g : robot.geoms)
        world.collideWithGround(g, surface, ph.maxContacts,
                                ph.frictionDirections == FrictionDirections::Slip);
      world.step(ph.timeStep, iterations);
    }
  }
  return processCpuSeconds() - start;
}

double measureIkSolvesPerSecond(const RobotModel& model, std::size_t solves) {
  const PlanarLegGeometry leg = makeLegGeometry(model);
  // A stride of 0.1 m along the ground line 0.27 m below the hip (0.05 m lower with a paw), back
  // over a 3 cm high half-ellipse, sampled as a 1 s cycle at 100 Hz.
  const double groundY = -(0.9 * (model.thighLength() + model.shinLength()) + model.pawHeight());
  LegAngles pose = ikStartPose(leg);
  double sink = 0.0;
  const double start = processCpuSeconds();
  for (std::size_t i = 0; i < solves; ++i) {
    const double phase = static_cast<double>(i % 100) / 100.0;
    Eigen::Vector2d target;
    if (phase < 0.5) {
      target = {0.05 - 0.2 * phase, groundY};
    } else {
      const double a = std::numbers::pi * (1.0 - 2.0 * (phase - 0.5));
      target = {0.05 * std::cos(a + std::numbers::pi), groundY + 0.03 * std::sin(a)};
    }
    const IkResult r = solveLegIk(leg, target, pose);
    pose = r.angles;
    sink += r.residual;
  }
  const double seconds = processCpuSeconds() - start;
  return std::isfinite(sink) && seconds > 0 ? static_cast<double>(solves) / seconds : 0.0;
}

double measureGaSecondsPerGeneration(std::size_t genes, int population, int generations) {
  OptimizerSettings settings;
  settings.ga.population = population;
  settings.ga.generations = generations;
  std::vector<GeneBounds> bounds(genes, GeneBounds{-1.0, 1.0});
  std::unique_ptr<Optimizer> ga = makeOptimizer(settings, bounds, 1);
  const double start = processCpuSeconds();
  for (int g = 0; g <= generations; ++g) {
    for (std::size_t i : ga->pendingEvaluations()) {
      double f = 0.0;
      for (double x : ga->population()[i].genes) f -= x * x;
      ga->setFitness(i, f);
    }
    if (ga->done()) break;
    ga->advance();
  }
  return (processCpuSeconds() - start) / (generations + 1);
}

}  // namespace leggen

// The field list of the parameter file: one visit() per section, shared by the reader, the
// writer and the parameter catalog (leggen/robot/param_catalog.h). A new parameter is one line here,
// with its range, unit and help, and a member with its default in leggen/robot/params.h.
#pragma once

#include <cstdint>

#include "io/json_archive.h"
#include "leggen/robot/params.h"

namespace leggen {

namespace params_detail {
constexpr io::Need kOpt = io::Need::Optional;
// A day of simulated time: beyond it a walk would not end in any useful time.
constexpr double kMaxWalkTime = 86400.0;
// Physical settings span what a real walk could meet; beyond these ODE's arithmetic breaks down.
inline io::Rule upTo(double hi, const char* unit) { return io::Rule{0.0, hi, true, false, unit}; }
}  // namespace params_detail

using params_detail::kMaxWalkTime;
using params_detail::kOpt;
using params_detail::upTo;

template <class A>
void visit(A& a, GaSettings& s) {
  a.field("crossover", s.crossover, kOpt, io::within(0.0, 1.0, ""),
          "Probability that a pair of parents is recombined by uniform crossover");
  a.field(
      "mutation", s.mutation, kOpt, io::within(0.0, 1.0, ""),
      "GAlib's mutation probability: a per-gene coin when p × genes < 1, else ⌈p × genes⌉ Gaussian steps");
  a.field("population", s.population, kOpt, io::within(1, 100000, ""), "Individuals per generation");
  a.field("generations", s.generations, kOpt, io::within(0, 1000000, ""),
          "Generations bred after the initial one: a run has generations + 1 populations");
  a.choice("scaling", s.scaling, kOpt, {{"shift", ScalingMode::Shift}, {"faithful", ScalingMode::Faithful}},
           "Fitness scaling before roulette selection: GAlib's as it is (faithful), or after shifting the "
           "scores so the worst is zero (shift)");
  a.field("elitism", s.elitism, kOpt,
          "The previous generation's best replaces the new generation's worst when it is better than the new "
          "best");
}

template <class A>
void visit(A& a, CmaEsSettings& s) {
  a.field("population", s.population, kOpt, io::within(0, 100000, ""),
          "λ, the walks per generation; 0 means the default 4 + ⌊3 ln n⌋ for n genes");
  a.field("sigma0", s.sigma0, kOpt, io::Rule{0.0, 0.5, true, false, ""},
          "Initial step size as a fraction of each gene's range");
}

template <class A>
void visit(A& a, Nsga2Settings& s) {
  a.field("population", s.population, kOpt, io::within(8, 100000, ""),
          "Individuals per generation, a multiple of 4 (two binary tournaments per four parents)");
  a.field("generations", s.generations, kOpt, io::within(0, 1000000, ""),
          "Generations bred after the initial one: a run has generations + 1 populations");
  a.field("crossover", s.crossover, kOpt, io::within(0.0, 1.0, ""),
          "Probability that a pair of parents is recombined by simulated binary crossover (SBX)");
  a.field("eta_c", s.etaC, kOpt, io::within(0.0, 100.0, ""),
          "SBX distribution index: larger keeps children nearer their parents");
  a.field("mutation", s.mutation, kOpt, io::within(0.0, 1.0, ""),
          "Per-gene probability of polynomial mutation; 0 means 1 / genes");
  a.field("eta_m", s.etaM, kOpt, io::within(0.0, 100.0, ""),
          "Polynomial mutation distribution index: larger makes smaller steps");
  a.field("objectives", s.objectives, kOpt, io::within(2, 3, ""), "Objectives each walk is scored on");
}

// The optimizer's kind and budget live in their own section; its settings in "ga", "cmaes" and
// "nsga2".
struct OptimizerChoice {
  OptimizerSettings& s;
};

template <class A>
void visit(A& a, OptimizerChoice& c) {
  a.choice("kind", c.s.kind, kOpt,
           {{"ga", OptimizerKind::Ga}, {"cmaes", OptimizerKind::CmaEs}, {"nsga2", OptimizerKind::Nsga2}},
           "The paper's simple GA, bounded CMA-ES, or multi-objective NSGA-II");
  double budget = static_cast<double>(c.s.maxEvaluations);
  a.field("max_evaluations", budget, kOpt, io::within(0, 1e12, ""),
          "Walks a run may use; 0 means the nominal budget, population × (generations + 1) of the GA "
          "(nsga2: of NSGA-II)");
  c.s.maxEvaluations = static_cast<std::int64_t>(budget);
}

template <class A>
void visit(A& a, GaitParams& s) {
  a.field("states", s.states, kOpt, io::within(2, 64, ""),
          "States per gait cycle, even: the first half is learned, the second half mirrored");
  a.field("velocity_min", s.velocityMin, kOpt, io::within(0.0, 1.0, ""),
          "Lower bound of each state's speed constant k (Angles and Locus)");
  a.field("velocity_max", s.velocityMax, kOpt, io::within(0.0, 1.0, ""),
          "Upper bound of each state's speed constant k (Angles and Locus)");
  a.choice("speed_rule", s.speedRule, kOpt,
           {{"paper", SpeedRule::Paper}, {"servo_fraction", SpeedRule::ServoFraction}},
           "How k sets the joints' speeds: the paper's eq. 1, V = k × way with k in 1/s (paper), or k × the "
           "motors' maximum speed for the longest way (servo_fraction)");
  a.choice("ellipse_layout", s.ellipseLayout, kOpt,
           {{"paper", EllipseLayout::Paper}, {"assisted", EllipseLayout::Assisted}},
           "Bounds of the Ellipse genome: the leg's whole reach (paper), or a region of reachable paths only "
           "(assisted)");
  a.field("state_time_limit", s.stateTimeLimit, kOpt, upTo(kMaxWalkTime, "s"),
          "A state passes to the next after this long even if some joint has not arrived");
  a.field("arrival_tolerance_deg", s.arrivalToleranceDeg, kOpt, io::Rule{0.0, 90.0, true, false, "deg"},
          "A joint this close to its target has arrived");
}

template <class A>
void visit(A& a, WalkParams& s) {
  a.field("time", s.time, kOpt, io::Rule{0.0, kMaxWalkTime, true, false, "s"}, "Simulated time of a walk");
  a.field("fall_time", s.fallTime, kOpt, upTo(kMaxWalkTime, "s"),
          "Every endpoint off the ground for longer than this ends the walk");
  // Bounded so that a generation's mean and deviation stay finite (an F is of order 1 to 10).
  a.field("failure_fitness", s.failureFitness, kOpt, io::within(-1e6, 1e6, ""),
          "F of a walk whose physics blew up");
  a.field("max_linear_speed", s.maxLinearSpeed, kOpt, upTo(1e6, "m/s"),
          "A body faster than this means the physics blew up");
  a.field("max_angular_speed", s.maxAngularSpeed, kOpt, upTo(1e7, "rad/s"),
          "A body spinning faster than this means the physics blew up");
}

template <class A>
void visit(A& a, PhysicsParams& s) {
  a.choice("stepper", s.stepper, kOpt, {{"step", Stepper::Step}, {"quickstep", Stepper::QuickStep}},
           "dWorldStep (exact, draws no random numbers) or dWorldQuickStep (iterative)");
  a.field("quickstep_iterations", s.quickStepIterations, kOpt, io::within(1, 10000, ""),
          "Iterations of dWorldQuickStep (quickstep only)");
  a.field("time_step", s.timeStep, kOpt, io::Rule{0.0, 0.1, true, false, "s"}, "The physics step");
  a.field("control_period", s.controlPeriod, kOpt, io::Rule{0.0, 1.0, true, false, "s"},
          "The controller's and sensors' period, a whole multiple of the time step");
  a.field("gravity", s.gravity, kOpt, io::within(0.0, 1000.0, "m/s²"), "Gravity, along −y");
  a.field("contact_stiffness", s.contactStiffness, kOpt, upTo(1e12, "N/m"),
          "Ground contacts as a spring: its stiffness (converted to ERP/CFM for the time step)");
  a.field("contact_damping", s.contactDamping, kOpt, io::within(0.0, 1e12, "N·s/m"),
          "Ground contacts as a spring: its damping");
  a.field("joint_stiffness", s.jointStiffness, kOpt, upTo(1e12, "N/m"),
          "The world's joint error correction as a spring: its stiffness");
  a.field("joint_damping", s.jointDamping, kOpt, io::within(0.0, 1e12, "N·s/m"),
          "The world's joint error correction as a spring: its damping");
  a.field("max_contacts", s.maxContacts, kOpt, io::within(1, 8, ""), "Contact points per part–ground pair");
  a.choice("friction_directions", s.frictionDirections, kOpt,
           {{"slip", FrictionDirections::Slip}, {"fixed", FrictionDirections::Fixed}},
           "Friction along the slip, the same in every direction (slip), or ODE's fixed directions (fixed)");
  a.choice("joint_motor", s.jointMotor, kOpt, {{"hinge", JointMotor::Hinge}, {"amotor", JointMotor::AMotor}},
           "The hinge's own motor, which ODE gives full torque for a step as a joint leaves a stop (hinge), "
           "or a separate angular motor solved in every step (amotor)");
}

template <class A>
void visit(A& a, NoiseParams& s) {
  a.field("friction", s.friction, kOpt, io::within(0.0, 0.9, ""),
          "Each walk's friction coefficient × U[1 − f, 1 + f] (0: off)");
  a.field("contact_softness", s.contactSoftness, kOpt, io::within(0.0, 0.9, ""),
          "Each walk's contact stiffness and damping, each × U[1 − s, 1 + s] (0: off)");
  a.field("time_step_subdivisions", s.timeStepSubdivisions, kOpt, io::within(0, 16, ""),
          "Each walk's step is control_period / (n0 + U{0 … k}) (0: off)");
  a.field("seed", s.seed, kOpt, io::within(0, 2147483647, ""),
          "Mixed into every walk's draw of the noise envelope");
}

template <class A>
void visit(A& a, RobustnessParams& s) {
  a.field(
      "worlds", s.worlds, kOpt, io::within(0, 1000, ""),
      "On a world with perturbations: the worlds drawn per genome, each walked (0: the nominal world only)");
  a.choice("score", s.score, kOpt, {{"mean", RobustScore::Mean}, {"quantile", RobustScore::Quantile}},
           "A genome's fitness over its drawn worlds: their mean F (mean) or a quantile of F (quantile)");
  a.field("quantile", s.quantile, kOpt, io::within(0.0, 1.0, ""),
          "The quantile of F used with score quantile (0.25: the lower quartile; 0: the worst world)");
}

template <class A>
void visit(A& a, TradeoffParams& s) {
  a.field(
      "contact_tolerance", s.contactTolerance, kOpt, io::within(0.0, 8.0, ""),
      "Largest |B − L/2| of a walk on the speed–stability front (NSGA-II: larger is a constraint violation)");
  a.field("reference_instability", s.referenceInstability, kOpt, io::Rule{0.0, 1000.0, true, false, "rad/s"},
          "G of the hypervolume's reference point (with D = 0 m): walks less stable than this add nothing");
}

template <class A>
void visit(A& a, VerifyParams& s) {
  a.field("time_step", s.timeStep, kOpt, io::within(0.0, 0.1, "s"),
          "The coarsest reference step of the champion's check (0: no check); it is walked again at this "
          "step, its half, ...");
  a.field("steps", s.steps, kOpt, io::within(1, 8, ""), "How many reference steps, each half the one before");
}

template <class A>
void visit(A& a, SensorParams& s) {
  a.choice("gyroscope", s.gyroscope, kOpt, {{"body", GyroFrame::Body}, {"world", GyroFrame::World}},
           "The gyroscope reads the body's angular velocity in the body's own frame (body) or in the world "
           "frame (world)");
}

template <class A>
void visit(A& a, Params& s) {
  OptimizerChoice choice{s.optimizer};
  a.object("optimizer", choice, kOpt);
  a.object("ga", s.optimizer.ga, kOpt);
  a.object("cmaes", s.optimizer.cmaes, kOpt);
  a.object("nsga2", s.optimizer.nsga2, kOpt);
  a.object("gait", s.gait, kOpt);
  a.object("walk", s.walk, kOpt);
  a.object("physics", s.physics, kOpt);
  a.object("sensors", s.sensors, kOpt);
  a.object("verify", s.verify, kOpt);
  a.object("noise", s.noise, kOpt);
  a.object("robustness", s.robustness, kOpt);
  a.object("tradeoff", s.tradeoff, kOpt);
}

}  // namespace leggen

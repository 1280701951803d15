// Measurements for `leggen-cli bench` (docs/benchmark.md). Timing lives here and in the bench
// command, never in tests.
#pragma once

#include <cstddef>
#include <vector>

#include "leggen/control/gait.h"
#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"

namespace leggen {

/// CPU seconds used by this process so far (CLOCK_PROCESS_CPUTIME_ID).
double processCpuSeconds();

/// CPU seconds of a "bare" walk: the same world, bodies, joints, motors and ground contacts as a
/// walk of `model` under `params`, for the same `steps`, stepped by a loop that only calls ODE:
/// it sets the joint velocity `commands` a walk recorded (WalkOptions::recordCommands) once per
/// control period, collides each part with the ground, steps and empties the contacts. No
/// controller, no sensors, no checks: it moves exactly as the recorded walk did, at the physics
/// cost that walk cannot go below.
double timeBareOdeWalk(const RobotModel& model, const Params& params, const std::vector<double>& commands,
                       long steps);

/// Inverse-kinematics solves per second (one core) of the model's leg, warm-started, tracking a
/// half-ellipse endpoint path as the Ellipse gait does at 100 Hz. `solves` solves are timed.
double measureIkSolvesPerSecond(const RobotModel& model, std::size_t solves = 400000);

/// CPU seconds per generation of the paper's GA alone (no walks): `generations` generations of
/// `population` with `genes` genes scored by a cheap function, averaged.
double measureGaSecondsPerGeneration(std::size_t genes, int population, int generations);

}  // namespace leggen

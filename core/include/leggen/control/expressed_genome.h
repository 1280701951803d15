// A genome of a robot with design ranges (co-design, leggen/robot/robot_design.h), turned into the
// robot it describes and the gait genes for that robot.
//
// Layout of such a genome (genomeLayout): first one design gene per range, in design-gene order
// ("design.<dimension>", in the dimension's unit, bounded by the range), then the gait method's
// genes. Gait genes in metres (Locus targets, Ellipse centres and sizes) depend on the leg's
// dimensions, so they are expressed relative to the leg: each is a fraction u ∈ [0, 1] of its
// range on the designed robot, the gene in metres being lo + u (hi − lo) with [lo, hi] the bounds
// the method gives that robot's legs (docs/method.md). Every genome so stays within the bounds of
// every design. Genes in other units (joint angles, speed constants, the period, the stance) are
// unchanged. A robot without ranges has the method's layout alone.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "leggen/control/gait.h"

namespace leggen {

struct ExpressedGenome {
  std::optional<RobotModel> designed;  ///< the robot the design genes describe (unset: no design)
  std::vector<double> gaitGenes;       ///< the method's genes for that robot, in metres where so

  /// The robot to walk: the designed one, or `nominal` for a robot without design ranges.
  const RobotModel& robot(const RobotModel& nominal) const { return designed ? *designed : nominal; }
};

/// Splits and expresses `genome` (checked against genomeLayout: size and bounds).
/// @throws InputError on a genome of the wrong size or out of bounds.
ExpressedGenome expressGenome(GaitMethod method, GaitPattern pattern, const RobotModel& model,
                              const Params& params, std::span<const double> genome);

/// The design genes of `genome`'s layout for `model` (0 without design ranges).
std::size_t designGeneCount(const RobotModel& model);

}  // namespace leggen

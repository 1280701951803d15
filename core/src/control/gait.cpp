#include "leggen/control/gait.h"

#include <algorithm>

#include "control/angles_gait.h"
#include "control/ellipse_gait.h"
#include "control/leg_geometry.h"
#include "control/locus_gait.h"
#include "control/method_genome.h"
#include "io/json_archive.h"
#include "leggen/common/assert.h"
#include "leggen/common/error.h"
#include "leggen/robot/robot_design.h"

namespace leggen {

std::string toString(GaitMethod method) {
  switch (method) {
    case GaitMethod::Angles: return "angles";
    case GaitMethod::Locus: return "locus";
    case GaitMethod::Ellipse: return "ellipse";
  }
  return "?";
}

std::string toString(GaitPattern pattern) { return pattern == GaitPattern::Trot ? "trot" : "walk"; }

GaitMethod parseGaitMethod(const std::string& text, const std::string& what) {
  for (GaitMethod m : {GaitMethod::Angles, GaitMethod::Locus, GaitMethod::Ellipse})
    if (text == toString(m)) return m;
  throw InputError(what + ": must be one of angles, locus, ellipse; got \"" + text + "\"");
}

GaitPattern parseGaitPattern(const std::string& text, const std::string& what) {
  for (GaitPattern p : {GaitPattern::Trot, GaitPattern::Walk})
    if (text == toString(p)) return p;
  throw InputError(what + ": must be one of trot, walk; got \"" + text + "\"");
}

bool gaitCombinationAllowed(GaitMethod method, GaitPattern pattern, std::string* why) {
  if (method != GaitMethod::Ellipse && pattern == GaitPattern::Walk) {
    if (why)
      *why = "the " + toString(method) +
             " method evolves the timing of every leg in its states, so it takes no phase "
             "pattern: it runs as trot (the paper's setting for it)";
    return false;
  }
  return true;
}

namespace {

void requireAvailable(GaitMethod method, GaitPattern pattern) {
  std::string why;
  if (!gaitCombinationAllowed(method, pattern, &why))
    throw InputError("method " + toString(method) + " with pattern " + toString(pattern) +
                     ": not possible: " + why);
}

}  // namespace

void checkGenome(const GenomeLayout& layout, std::span<const double> genome) {
  if (genome.size() != layout.size())
    throw InputError("genome: must have " + std::to_string(layout.size()) + " genes, got " +
                     std::to_string(genome.size()));
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < layout.size(); ++i) {
    const GeneInfo& g = layout[i];
    if (!(genome[i] >= g.lo && genome[i] <= g.hi))
      problems.push_back("genome: " + g.name + ": must be " +
                         io::describeRule(io::within(g.lo, g.hi, g.unit.c_str())) + ", got " +
                         io::formatNumber(genome[i]));
  }
  if (!problems.empty()) throw InputError(problems);
}

GenomeLayout methodGenomeLayout(GaitMethod method, GaitPattern pattern, const RobotModel& model,
                                const Params& params) {
  requireAvailable(method, pattern);
  switch (method) {
    case GaitMethod::Angles: return anglesGenomeLayout(model, params.gait);
    case GaitMethod::Locus: return locusGenomeLayout(model, params.gait);
    case GaitMethod::Ellipse: return ellipseGenomeLayout(model, params.gait.ellipseLayout);
  }
  return {};
}

GenomeLayout genomeLayout(GaitMethod method, GaitPattern pattern, const RobotModel& model,
                          const Params& params) {
  GenomeLayout gait = methodGenomeLayout(method, pattern, model, params);
  if (!hasDesign(model.spec())) return gait;
  GenomeLayout layout;
  const std::vector<DesignDimension> dimensions = designDimensions(model.spec());
  for (const DesignRange& r : orderedDesignRanges(model.spec())) {
    const auto d = std::ranges::find(dimensions, r.dimension, &DesignDimension::key);
    layout.push_back({"design." + r.dimension, r.range[0], r.range[1], d->unit, "design: " + d->meaning});
  }
  for (GeneInfo g : gait) {
    if (g.unit == "m") {
      g.meaning +=
          "; a fraction of its range on the designed robot (nominal robot: " + io::formatNumber(g.lo) +
          " to " + io::formatNumber(g.hi) + " m)";
      g.lo = 0.0;
      g.hi = 1.0;
      g.unit = "";
    }
    layout.push_back(std::move(g));
  }
  return layout;
}

std::unique_ptr<GaitController> makeGaitController(GaitMethod method, GaitPattern pattern,
                                                   const RobotModel& model, const Params& params,
                                                   std::span<const double> genome) {
  LEG_DEMAND(!hasDesign(model.spec()),
             "a robot with design ranges walks as the robot its genome designs (expressGenome)");
  checkGenome(genomeLayout(method, pattern, model, params), genome);
  const double maxSpeed = model.spec().motors.maxSpeed;
  const double period = params.physics.controlPeriod;
  switch (method) {
    case GaitMethod::Angles:
      return std::make_unique<JointStateMachine>(expandAnglesGenome(model, params.gait, genome), maxSpeed,
                                                 period, params.gait);
    case GaitMethod::Locus: return makeLocusController(model, params, genome);
    case GaitMethod::Ellipse:
      return std::make_unique<EllipseController>(expandEllipseGenome(model, pattern, genome),
                                                 makeLegGeometry(model), maxSpeed, period);
  }
  return nullptr;
}

}  // namespace leggen

#include "leggen/robot/robot_design.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "io/json_archive.h"
#include "leggen/common/assert.h"
#include "leggen/robot/robot_model.h"

namespace leggen {
namespace {

// A dimension with the place it lives in a spec.
struct Dimension {
  DesignDimension info;
  std::function<double&(RobotSpec&)> place;
};

std::vector<Dimension> dimensionsOf(const RobotSpec& spec) {
  std::vector<Dimension> dims;
  const char* axes[] = {"x", "y", "z"};
  const char* extents[] = {"length (forward extent)", "height", "width (lateral extent)"};
  const char* legExtents[] = {"thickness (forward)", "length (along the leg)", "width (lateral)"};
  auto box = [&](const std::string& prefix, const std::string& what, BoxSpec LegsSpec::*part) {
    for (int a = 0; a < 3; ++a)
      dims.push_back({{prefix + ".size." + axes[a], "m", what + " " + legExtents[a]},
                      [part, a](RobotSpec& s) -> double& { return (s.legs.*part).size[a]; }});
  };
  for (int a = 0; a < 3; ++a)
    dims.push_back({{std::string("body.size.") + axes[a], "m", std::string("body ") + extents[a]},
                    [a](RobotSpec& s) -> double& { return s.body.size[a]; }});
  for (std::size_t p = 0; p < spec.legs.attachX.size(); ++p)
    dims.push_back({{"legs.attach_x[" + std::to_string(p) + "]", "m",
                     "hip x of pair " + std::to_string(p) + " in the body frame"},
                    [p](RobotSpec& s) -> double& { return s.legs.attachX[p]; }});
  dims.push_back({{"legs.attach_y", "m", "hip height relative to the body centre"},
                  [](RobotSpec& s) -> double& { return s.legs.attachY; }});
  box("legs.thigh", "thigh", &LegsSpec::thigh);
  box("legs.shin", "shin", &LegsSpec::shin);
  if (spec.legs.pawMode == PawMode::Parallel) box("legs.paw", "paw", &LegsSpec::paw);
  dims.push_back({{"motors.max_torque", "N·m", "the motors' maximum torque"},
                  [](RobotSpec& s) -> double& { return s.motors.maxTorque; }});
  dims.push_back({{"motors.max_speed", "rad/s", "the motors' maximum speed"},
                  [](RobotSpec& s) -> double& { return s.motors.maxSpeed; }});
  return dims;
}

const Dimension* findDimension(const std::vector<Dimension>& dims, const std::string& key) {
  for (const Dimension& d : dims)
    if (d.info.key == key) return &d;
  return nullptr;
}

const Dimension& requireDimension(const std::vector<Dimension>& dims, const std::string& key) {
  const Dimension* d = findDimension(dims, key);
  if (!d) throw InputError("design dimension \"" + key + "\": this robot has no such dimension");
  return *d;
}

double volume(const BoxSpec& b) { return b.size[0] * b.size[1] * b.size[2]; }

void scaleMass(BoxSpec& part, const BoxSpec& nominal) {
  part.mass = nominal.mass * volume(part) / volume(nominal);
}

bool isRange(const RobotSpec& spec, const std::string& key) {
  return std::ranges::any_of(spec.design.ranges, [&](const DesignRange& r) { return r.dimension == key; });
}

std::string attachKey(std::size_t pair) { return "legs.attach_x[" + std::to_string(pair) + "]"; }

// The values pair p's hip x can take over the box: [lo, hi].
std::array<double, 2> attachXSpan(const RobotSpec& spec, std::size_t p) {
  for (const DesignRange& r : spec.design.ranges)
    if (r.dimension == attachKey(p)) return r.range;
  double lengthLo = spec.body.size[0], lengthHi = spec.body.size[0];
  for (const DesignRange& r : spec.design.ranges)
    if (r.dimension == "body.size.x") lengthLo = r.range[0], lengthHi = r.range[1];
  const double x = spec.legs.attachX[p], nominal = spec.body.size[0];
  const double a = x * lengthLo / nominal, b = x * lengthHi / nominal;
  return {std::min(a, b), std::max(a, b)};
}

}  // namespace

std::vector<DesignDimension> designDimensions(const RobotSpec& spec) {
  std::vector<DesignDimension> out;
  for (const Dimension& d : dimensionsOf(spec)) out.push_back(d.info);
  return out;
}

double dimensionValue(const RobotSpec& spec, const std::string& key) {
  RobotSpec copy = spec;
  return requireDimension(dimensionsOf(spec), key).place(copy);
}

void setDimensionValue(RobotSpec& spec, const std::string& key, double value) {
  requireDimension(dimensionsOf(spec), key).place(spec) = value;
}

std::vector<DesignRange> orderedDesignRanges(const RobotSpec& spec) {
  std::vector<DesignRange> out;
  for (const Dimension& d : dimensionsOf(spec))
    for (const DesignRange& r : spec.design.ranges)
      if (r.dimension == d.info.key) {
        out.push_back(r);
        break;
      }
  return out;
}

RobotSpec designedRobot(const RobotSpec& spec, std::span<const double> designGenes) {
  const std::vector<DesignRange> ranges = orderedDesignRanges(spec);
  LEG_DEMAND(designGenes.size() == ranges.size(), "one design gene per range");
  const std::vector<Dimension> dims = dimensionsOf(spec);
  RobotSpec out = spec;
  out.design = {};
  for (std::size_t i = 0; i < ranges.size(); ++i)
    requireDimension(dims, ranges[i].dimension).place(out) = designGenes[i];
  // Hips that are not ranges keep their place relative to the body.
  for (std::size_t p = 0; p < out.legs.attachX.size(); ++p)
    if (!isRange(spec, attachKey(p)))
      out.legs.attachX[p] = spec.legs.attachX[p] * out.body.size[0] / spec.body.size[0];
  if (!isRange(spec, "legs.attach_y"))
    out.legs.attachY = spec.legs.attachY * out.body.size[1] / spec.body.size[1];
  if (spec.design.masses == DesignMasses::Density) {
    scaleMass(out.body, spec.body);
    scaleMass(out.legs.thigh, spec.legs.thigh);
    scaleMass(out.legs.shin, spec.legs.shin);
    scaleMass(out.legs.paw, spec.legs.paw);
  }
  return out;
}

std::array<RobotSpec, 2> designExtremes(const RobotSpec& spec) {
  std::vector<double> lo, hi;
  for (const DesignRange& r : orderedDesignRanges(spec)) {
    lo.push_back(r.range[0]);
    hi.push_back(r.range[1]);
  }
  return {designedRobot(spec, lo), designedRobot(spec, hi)};
}

std::vector<InputProblem> designProblems(const RobotSpec& spec, const std::string& source) {
  std::vector<InputProblem> problems;
  const std::vector<Dimension> dims = dimensionsOf(spec);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < spec.design.ranges.size(); ++i) {
    const DesignRange& r = spec.design.ranges[i];
    const std::string field = "design.ranges[" + std::to_string(i) + "]";
    auto report = [&](const std::string& what) { problems.push_back({source, field, what}); };
    const Dimension* d = findDimension(dims, r.dimension);
    if (!d) {
      std::string keys;
      for (const Dimension& k : dims) keys += (keys.empty() ? "" : ", ") + k.info.key;
      report("dimension \"" + r.dimension + "\": this robot has no such dimension; it has " + keys);
      continue;
    }
    if (!seen.insert(r.dimension).second) report("dimension \"" + r.dimension + "\": listed twice");
    const auto [lo, hi] = r.range;
    RobotSpec copy = spec;
    const double nominal = d->place(copy);
    if (!(lo <= hi))
      report("range: min must be <= max, got [" + io::formatNumber(lo) + ", " + io::formatNumber(hi) + "]");
    else if (!(nominal >= lo && nominal <= hi))
      report("range: must hold the robot's own " + r.dimension + " (" + io::formatNumber(nominal) + " " +
             d->info.unit + "), got [" + io::formatNumber(lo) + ", " + io::formatNumber(hi) + "]");
  }
  if (!problems.empty()) return problems;

  // Hips on the body and in order for every design of the box, not only the extremes.
  const auto [smallest, largest] = designExtremes(spec);
  const double halfLengthMin = smallest.body.size[0] / 2.0;
  for (std::size_t p = 0; p < spec.legs.attachX.size(); ++p) {
    // A hip that is not a range keeps its place on every body; two such hips keep their order.
    const auto [lo, hi] = attachXSpan(spec, p);
    if (isRange(spec, attachKey(p)) && std::max(std::abs(lo), std::abs(hi)) > halfLengthMin)
      problems.push_back(
          {source, "design",
           attachKey(p) + " can reach " + io::formatNumber(std::max(std::abs(lo), std::abs(hi))) +
               " m, off the shortest body (half length " + io::formatNumber(halfLengthMin) + " m)"});
    if (p > 0 && (isRange(spec, attachKey(p)) || isRange(spec, attachKey(p - 1))) &&
        !(hi < attachXSpan(spec, p - 1)[0]))
      problems.push_back({source, "design",
                          attachKey(p) + " can reach " + io::formatNumber(hi) + " m, not behind " +
                              attachKey(p - 1) + " (from " + io::formatNumber(attachXSpan(spec, p - 1)[0]) +
                              " m)"});
  }
  for (const DesignRange& r : spec.design.ranges) {
    const double reach = std::max(std::abs(r.range[0]), std::abs(r.range[1]));
    if (r.dimension == "legs.attach_y" && reach > smallest.body.size[1] / 2.0)
      problems.push_back({source, "design",
                          "legs.attach_y can reach " + io::formatNumber(reach) +
                              " m, off the lowest body (half height " +
                              io::formatNumber(smallest.body.size[1] / 2.0) + " m)"});
  }
  for (const auto* extreme : {&smallest, &largest}) {
    try {
      buildRobotModel(*extreme, source);
    } catch (const InputError& e) {
      for (InputProblem problem : e.details()) {
        problem.message =
            std::string(extreme == &smallest ? "in the smallest design: " : "in the largest design: ") +
            problem.message;
        problems.push_back(problem);
      }
    }
  }
  return problems;
}

}  // namespace leggen

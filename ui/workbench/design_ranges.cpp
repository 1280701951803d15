#include "workbench/design_ranges.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "leggen/common/error.h"
#include "leggen/robot/robot_design.h"
#include "leggen/robot/robot_model.h"

namespace leggen::ui {
namespace {

std::size_t problemCount(const RobotSpec& spec) {
  try {
    buildRobotModel(spec, "robot");
    return 0;
  } catch (const InputError& e) {
    return e.details().size();
  }
}

bool isHip(const std::string& key) { return key.rfind("legs.attach_", 0) == 0; }

// How far a range reaches on each side of `value`: 20 % of it, or for a hip on the body's
// centre line 20 % of the half extent it may move in.
double reach(const RobotSpec& spec, const std::string& key, double value) {
  if (value != 0.0 || !isHip(key)) return kStartingRangeFraction * std::abs(value);
  const double extent = key == "legs.attach_y" ? spec.body.size[1] : spec.body.size[0];
  return kStartingRangeFraction * extent / 2.0;
}

// Outwards to the millimetre, so the file reads [0.12, 0.18] and the nominal value stays inside.
constexpr double kGrain = 1000.0;
double roundDown(double v) { return std::floor(v * kGrain + 1e-6) / kGrain; }
double roundUp(double v) { return std::ceil(v * kGrain - 1e-6) / kGrain; }

}  // namespace

std::array<double, 2> dimensionLimits(const std::string& key) {
  if (isHip(key)) return {-10.0, 10.0};
  if (key == "motors.max_torque") return {0.001, 100000.0};
  if (key == "motors.max_speed") return {0.001, 1000.0};
  return {0.001, 10.0};  // a size
}

DesignRange startingRange(const RobotSpec& spec, const std::string& key) {
  const double value = dimensionValue(spec, key);
  const std::array<double, 2> limits = dimensionLimits(key);
  const double lowest = limits[0], highest = limits[1];  // (a lambda may not capture a binding)
  const auto around = [&](double r) {
    return DesignRange{key,
                       {std::max(lowest, std::min(value, roundDown(value - r))),
                        std::min(highest, std::max(value, roundUp(value + r)))}};
  };
  RobotSpec without = spec;
  std::erase_if(without.design.ranges, [&](const DesignRange& d) { return d.dimension == key; });
  const std::size_t before = problemCount(without);
  const double first = reach(spec, key, value);
  for (double r = first; r > first / 256.0; r /= 2.0) {
    RobotSpec with = without;
    with.design.ranges.push_back(around(r));
    if (problemCount(with) <= before) return with.design.ranges.back();
  }
  return around(first);  // no narrowing helps: the panel shows why at the row
}

int rangeIndex(const RobotSpec& spec, const std::string& key) {
  const auto& ranges = spec.design.ranges;
  const auto it = std::ranges::find_if(ranges, [&](const DesignRange& r) { return r.dimension == key; });
  return it == ranges.end() ? -1 : static_cast<int>(it - ranges.begin());
}

void setRange(RobotSpec& spec, const std::string& key, bool on) {
  if (on && rangeIndex(spec, key) < 0)
    spec.design.ranges.push_back(startingRange(spec, key));
  else if (!on)
    std::erase_if(spec.design.ranges, [&](const DesignRange& r) { return r.dimension == key; });
}

void dropRangesOfMissingDimensions(RobotSpec& spec) {
  const std::vector<DesignDimension> dims = designDimensions(spec);
  std::erase_if(spec.design.ranges, [&](const DesignRange& r) {
    return std::ranges::none_of(dims, [&](const DesignDimension& d) { return d.key == r.dimension; });
  });
}

}  // namespace leggen::ui

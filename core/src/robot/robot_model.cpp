#include "leggen/robot/robot_model.h"
#include "leggen/robot/robot_design.h"

#include <cmath>
#include <numbers>

#include "io/json_archive.h"
#include "leggen/common/error.h"
#include "leggen/io/atomic_file.h"
#include "robot/robot_visit.h"

namespace leggen {
namespace {

constexpr const char* kRobotSchema = "leggen.robot/1";

std::string pairName(int pair, int pairs) {
  if (pairs == 1) return "C";
  if (pair == 0) return "F";
  if (pair == pairs - 1) return "B";
  if (pairs == 3) return "M";
  std::string name = "M";  // (not "M" + ...: GCC 12 warns falsely on that, -Wrestrict)
  name += std::to_string(pair);
  return name;
}

JointLimits toRadians(const JointSpec& j) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  return {j.limitsDeg[0] * kDeg, j.limitsDeg[1] * kDeg};
}

// Cross-field rules that a single field's range cannot express.
void checkJoint(const JointSpec& j, const std::string& path, const std::string& source,
                std::vector<InputProblem>& problems) {
  const auto [lo, hi] = j.limitsDeg;
  const std::string field = path + ".limits_deg";
  if (lo > hi)
    problems.push_back(
        {source, field,
         "min must be <= max, got [" + io::formatNumber(lo) + ", " + io::formatNumber(hi) + "]"});
  else if (lo > 0.0 || hi < 0.0)
    problems.push_back({source, field,
                        "must include 0 (the rest pose, leg straight down), got [" + io::formatNumber(lo) +
                            ", " + io::formatNumber(hi) + "]"});
}

std::vector<InputProblem> checkSpec(const RobotSpec& spec, const std::string& source) {
  std::vector<InputProblem> problems;
  auto report = [&](const std::string& field, const std::string& what) {
    problems.push_back({source, field, what});
  };
  const LegsSpec& legs = spec.legs;
  if (spec.name.empty()) report("name", "must not be empty");
  if (legs.count % 2 != 0 || legs.count < 2 || legs.count > 8)
    report("legs.count", "must be an even number from 2 to 8, got " + std::to_string(legs.count));
  else if (static_cast<int>(legs.attachX.size()) != legs.count / 2)
    report("legs.attach_x", "must list one x per pair of legs (" + std::to_string(legs.count / 2) +
                                "), got " + std::to_string(legs.attachX.size()));
  const double halfLength = spec.body.size[0] / 2.0;
  for (std::size_t i = 0; i < legs.attachX.size(); ++i) {
    const std::string path = "legs.attach_x[" + std::to_string(i) + "]";
    if (std::abs(legs.attachX[i]) > halfLength)
      report(path, "must lie on the body, within [-" + io::formatNumber(halfLength) + ", " +
                       io::formatNumber(halfLength) + "] m, got " + io::formatNumber(legs.attachX[i]));
    if (i > 0 && !(legs.attachX[i] < legs.attachX[i - 1]))
      report(path, "pairs must be listed front to back (decreasing x), got " +
                       io::formatNumber(legs.attachX[i]) + " after " + io::formatNumber(legs.attachX[i - 1]));
  }
  if (std::abs(legs.attachY) > spec.body.size[1] / 2.0)
    report("legs.attach_y", "must lie on the body, within +-" + io::formatNumber(spec.body.size[1] / 2.0) +
                                " m, got " + io::formatNumber(legs.attachY));
  checkJoint(legs.hip, "legs.hip", source, problems);
  checkJoint(legs.knee, "legs.knee", source, problems);
  if (legs.pawMode == PawMode::Parallel) checkJoint(legs.ankle, "legs.ankle", source, problems);
  return problems;
}

}  // namespace

double RobotModel::totalMass() const {
  const LegsSpec& l = m_spec.legs;
  const double leg = l.thigh.mass + l.shin.mass + (hasPaw() ? l.paw.mass : 0.0);
  return m_spec.body.mass + l.count * leg;
}

RobotModel buildRobotModel(const RobotSpec& spec, const std::string& source) {
  std::vector<InputProblem> problems = io::fieldProblems(spec, source);
  if (problems.empty()) problems = checkSpec(spec, source);
  if (problems.empty() && hasDesign(spec)) problems = designProblems(spec, source);
  if (!problems.empty()) throw InputError(std::move(problems));
  RobotModel model;
  model.m_spec = spec;
  model.m_hip = toRadians(spec.legs.hip);
  model.m_knee = toRadians(spec.legs.knee);
  model.m_ankle = model.hasPaw() ? toRadians(spec.legs.ankle) : JointLimits{0.0, 0.0};
  // Hips sit on the body's sides, with the leg just outside the body.
  const int pairs = spec.legs.count / 2;
  const double hipZ = spec.body.size[2] / 2.0 + spec.legs.thigh.size[2] / 2.0;
  for (int p = 0; p < pairs; ++p) {
    for (Side side : {Side::Left, Side::Right}) {
      LegModel leg;
      leg.pair = p;
      leg.side = side;
      leg.name = pairName(p, pairs) + (side == Side::Left ? "L" : "R");
      leg.mirror = 2 * p + (side == Side::Left ? 1 : 0);
      leg.p_BHip = {spec.legs.attachX[p], spec.legs.attachY, side == Side::Left ? -hipZ : hipZ};
      model.m_legs.push_back(leg);
    }
  }
  return model;
}

namespace {

RobotSpec specFromJson(const io::Json& json, const std::string& source) {
  std::vector<InputProblem> problems;
  RobotSpec spec;
  io::JsonReader reader(json, source, "", problems);
  std::string schema = kRobotSchema;
  reader.field("schema", schema, io::Need::Optional);
  if (schema != kRobotSchema)
    reader.problem("schema", std::string("must be \"") + kRobotSchema + "\", got \"" + schema + "\"");
  visit(reader, spec);
  reader.finish();
  if (!problems.empty()) throw InputError(std::move(problems));
  return spec;
}

}  // namespace

RobotSpec readRobotSpec(const std::string& path) { return specFromJson(io::readJsonFile(path), path); }

RobotModel loadRobot(const std::string& path) { return buildRobotModel(readRobotSpec(path), path); }

RobotModel parseRobot(const std::string& text, const std::string& source) {
  return buildRobotModel(specFromJson(io::parseJson(text, source), source), source);
}

std::string robotToJsonText(const RobotSpec& spec) { return io::toJsonText(kRobotSchema, spec); }

void saveRobot(const RobotSpec& spec, const std::string& path) {
  writeFileAtomically(path, robotToJsonText(spec));
}

}  // namespace leggen

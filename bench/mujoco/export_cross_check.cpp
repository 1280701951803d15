#include "export_cross_check.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "leggen/export/robot_tree.h"
#include "leggen/sim/walk.h"
#include "mjcf_model.h"

namespace leggen::mujoco_bench {
namespace {

using Point = std::array<double, 3>;

// One recorded sample of our walk, in the export frame.
struct Sample {
  double time;
  Point body;
  std::array<double, 4> quaternion;  // w, x, y, z
  std::vector<double> joints;
  std::vector<Point> feet;  // lower face centres
};

std::vector<Sample> recordWalk(const RobotModel& model, const Params& params, GaitMethod method,
                               GaitPattern pattern, std::span<const double> genes, bool inAir) {
  std::vector<Sample> samples;
  WalkOptions options;
  options.holdBodyInAir = inAir;
  options.onSample = [&](const WalkSample& s) {
    Sample out{s.time, toExportFrame(s.p_WBody), {}, {s.joints.begin(), s.joints.end()}, {}};
    // Turned into the export frame, a rotation keeps its angle and turns its axis.
    const Point axis = toExportFrame({s.q_WBody[1], s.q_WBody[2], s.q_WBody[3]});
    out.quaternion = {s.q_WBody[0], axis[0], axis[1], axis[2]};
    for (const auto& foot : s.p_WEndpoint) out.feet.push_back(toExportFrame(foot));
    samples.push_back(std::move(out));
  };
  runWalk(model, params, method, pattern, genes, options);
  return samples;
}

// The exported model and the indices of its joints, actuators and feet, in the walk's order.
class LoadedExport {
 public:
  LoadedExport(const std::string& xml, const RobotModel& model) : m_model(compileMjcf(xml)) {
    m_data = mj_makeData(m_model);
    const RobotTree tree = robotTree(model);
    for (const ExportJoint& joint : tree.joints) {
      const int j = mj_name2id(m_model, mjOBJ_JOINT, joint.name.c_str());
      const int a = mj_name2id(m_model, mjOBJ_ACTUATOR, joint.name.c_str());
      if (j < 0 || a < 0) throw std::runtime_error("the export has no joint or actuator " + joint.name);
      m_joint.push_back(j);
      m_actuator.push_back(a);
    }
    for (const ExportLink& link : tree.links) {
      if (!link.foot) continue;
      m_foot.push_back(mj_name2id(m_model, mjOBJ_GEOM, link.name.c_str()));
      m_footHalfHeight.push_back(link.size[2] / 2);
    }
    m_body = mj_name2id(m_model, mjOBJ_BODY, "base_link");
  }
  ~LoadedExport() {
    mj_deleteData(m_data);
    mj_deleteModel(m_model);
  }
  LoadedExport(const LoadedExport&) = delete;
  LoadedExport& operator=(const LoadedExport&) = delete;

  mjModel* model() const { return m_model; }
  mjData* data() const { return m_data; }
  int joints() const { return static_cast<int>(m_joint.size()); }
  int joint(int j) const { return m_joint[static_cast<std::size_t>(j)]; }
  int actuator(int j) const { return m_actuator[static_cast<std::size_t>(j)]; }
  const mjtNum* bodyPosition() const { return m_data->xpos + 3 * m_body; }

  Point foot(std::size_t leg) const {
    const mjtNum* p = m_data->geom_xpos + 3 * m_foot[leg];
    const mjtNum* R = m_data->geom_xmat + 9 * m_foot[leg];  // row-major; the box's z is column 2
    const double h = m_footHalfHeight[leg];
    return {p[0] - R[2] * h, p[1] - R[5] * h, p[2] - R[8] * h};
  }
  std::size_t feet() const { return m_foot.size(); }

 private:
  mjModel* m_model;
  mjData* m_data = nullptr;
  std::vector<int> m_joint, m_actuator, m_foot;
  std::vector<double> m_footHalfHeight;
  int m_body = -1;
};

class DifferenceMeter {
 public:
  void add(const Point& a, const Point& b) {
    const double d = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    m_sumSquares += d * d;
    m_out.max = std::max(m_out.max, d);
    ++m_out.samples;
  }
  PathDifference result() const {
    PathDifference out = m_out;
    if (out.samples) out.rms = std::sqrt(m_sumSquares / static_cast<double>(out.samples));
    return out;
  }

 private:
  PathDifference m_out;
  double m_sumSquares = 0.0;
};

Point minus(const Point& a, const mjtNum* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point minus(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

// The recorded joint angle of joint j at time t, linear between samples (0 before the first:
// every walk starts at the rest pose).
double scheduled(const std::vector<Sample>& samples, std::size_t j, double t) {
  if (samples.empty()) return 0.0;
  auto after = std::lower_bound(samples.begin(), samples.end(), t,
                                [](const Sample& s, double time) { return s.time < time; });
  if (after == samples.end()) return samples.back().joints[j];
  const double t1 = after->time, q1 = after->joints[j];
  const double t0 = after == samples.begin() ? 0.0 : std::prev(after)->time;
  const double q0 = after == samples.begin() ? 0.0 : std::prev(after)->joints[j];
  return t1 > t0 ? q0 + (q1 - q0) * (t - t0) / (t1 - t0) : q1;
}

// Steps `robot` through the samples' times with the servos following the schedule, calling
// `compare(sample)` after reaching each sample's time.
template <class Compare>
void replayOpenLoop(LoadedExport& robot, const std::vector<Sample>& samples, Compare compare) {
  mj_resetData(robot.model(), robot.data());
  mj_forward(robot.model(), robot.data());
  const double h = robot.model()->opt.timestep;
  long step = 0;
  for (const Sample& s : samples) {
    while ((static_cast<double>(step) + 0.5) * h < s.time) {
      const double t = static_cast<double>(step + 1) * h;  // the target where this step ends
      for (int j = 0; j < robot.joints(); ++j)
        robot.data()->ctrl[robot.actuator(j)] = scheduled(samples, static_cast<std::size_t>(j), t);
      mj_step(robot.model(), robot.data());
      ++step;
    }
    mj_kinematics(robot.model(), robot.data());
    compare(s);
  }
}

// The export with its base welded to the world `height` above the ground: the legs swing in the air.
std::string heldInAir(std::string xml, double height) {
  const std::string free = "<freejoint name=\"root\"/>";
  const std::size_t at = xml.find(free);
  if (at == std::string::npos) throw std::runtime_error("the export has no free joint");
  xml.erase(at, free.size());
  const std::string base = "<body name=\"base_link\" pos=\"";
  const std::size_t from = xml.find(base);
  if (from == std::string::npos) throw std::runtime_error("the export has no base_link body");
  const std::size_t value = from + base.size();
  char position[64];
  std::snprintf(position, sizeof position, "0 0 %.17g", height);
  return xml.replace(value, xml.find('"', value) - value, position);
}

// Each sample's body pose and joint angles set in MuJoCo: where its feet are against ours.
PathDifference posesInMujoco(LoadedExport& robot, const std::vector<Sample>& samples) {
  DifferenceMeter meter;
  mjtNum* qpos = robot.data()->qpos;
  for (const Sample& s : samples) {
    std::copy(s.body.begin(), s.body.end(), qpos);  // the free joint: position, then quaternion
    std::copy(s.quaternion.begin(), s.quaternion.end(), qpos + 3);
    for (int j = 0; j < robot.joints(); ++j)
      qpos[robot.model()->jnt_qposadr[robot.joint(j)]] = s.joints[static_cast<std::size_t>(j)];
    mj_kinematics(robot.model(), robot.data());
    for (std::size_t l = 0; l < robot.feet(); ++l) meter.add(robot.foot(l), s.feet[l]);
  }
  return meter.result();
}

}  // namespace

ExportCrossCheck crossCheckExport(const RobotModel& model, const Params& params, GaitMethod method,
                                  GaitPattern pattern, std::span<const double> genes,
                                  const RobotExportOptions& options) {
  const std::string xml = robotExportText(model, RobotFormat::Mjcf, options);
  const RobotTree tree = robotTree(model);
  LoadedExport robot(xml, model);
  ExportCrossCheck out;

  // The model.
  out.massOurs = model.totalMass();
  out.massMujoco = mj_getTotalmass(robot.model());
  for (int j = 0; j < robot.joints(); ++j) {
    const ExportJoint& joint = tree.joints[static_cast<std::size_t>(j)];
    const mjtNum* range = robot.model()->jnt_range + 2 * robot.joint(j);
    out.maxRangeDifference = std::max(
        {out.maxRangeDifference, std::abs(range[0] - joint.lower), std::abs(range[1] - joint.upper)});
  }
  out.standingHeightOurs = model.standingHeight();
  mj_resetData(robot.model(), robot.data());
  mj_kinematics(robot.model(), robot.data());
  double lowest = 1e300;
  for (std::size_t l = 0; l < robot.feet(); ++l) lowest = std::min(lowest, robot.foot(l)[2]);
  out.standingHeightMujoco = robot.bodyPosition()[2] - lowest;
  const long settleSteps = std::lround(out.settleSeconds / robot.model()->opt.timestep);
  for (long i = 0; i < settleSteps; ++i) mj_step(robot.model(), robot.data());  // ctrl 0: hold
  out.settledHeightMujoco = robot.bodyPosition()[2];

  // Kinematics: our poses in MuJoCo, walking and in the air.
  const std::vector<Sample> walked = recordWalk(model, params, method, pattern, genes, false);
  const std::vector<Sample> swung = recordWalk(model, params, method, pattern, genes, true);
  out.kinematics = posesInMujoco(robot, walked);
  out.kinematicsInAir = posesInMujoco(robot, swung);

  // Open loop on the ground.
  {
    DifferenceMeter all, first;
    replayOpenLoop(robot, walked, [&](const Sample& s) {
      for (std::size_t l = 0; l < robot.feet(); ++l) {
        all.add(robot.foot(l), s.feet[l]);
        if (s.time <= 1.0 + 1e-9) first.add(robot.foot(l), s.feet[l]);
      }
    });
    out.onGround = all.result();
    out.onGroundFirstSecond = first.result();
    out.distanceMujoco = robot.bodyPosition()[0];
    out.distanceOurs = walked.empty() ? 0.0 : walked.back().body[0];
    out.walkTime = walked.empty() ? 0.0 : walked.back().time;
  }

  // Open loop in the air.
  {
    LoadedExport held(heldInAir(xml, tree.startHeight + WalkOptions::kHoldHeight), model);
    DifferenceMeter meter;
    replayOpenLoop(held, swung, [&](const Sample& s) {
      for (std::size_t l = 0; l < held.feet(); ++l)
        meter.add(minus(held.foot(l), held.bodyPosition()), minus(s.feet[l], s.body));
    });
    out.inAir = meter.result();
    DifferenceMeter excursion;
    if (!swung.empty())
      for (const Sample& s : swung)
        for (std::size_t l = 0; l < s.feet.size(); ++l)
          excursion.add(minus(s.feet[l], s.body), minus(swung.front().feet[l], swung.front().body));
    out.inAirExcursion = excursion.result().rms;
  }
  return out;
}

}  // namespace leggen::mujoco_bench

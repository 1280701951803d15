#include "mujoco_walk.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "leggen/sim/bench.h"
#include "leggen/sim/robot_pose.h"
#include "mjcf_model.h"

namespace leggen::mujoco_bench {
namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::string vec(double a, double b, double c) { return num(a) + " " + num(b) + " " + num(c); }

std::string partName(const RobotPart& part) {
  std::string n = part.name;
  std::replace(n.begin(), n.end(), ' ', '_');
  return n;
}

const char* const kJointNames[] = {"hip", "knee", "ankle"};

}  // namespace

std::string mujocoModelXml(const RobotModel& model, const Params& params, const MujocoSettings& settings) {
  const std::vector<RobotPart> parts = robotParts(model);
  const std::vector<PartPose> pose = restPose(model);
  const RobotSpec& spec = model.spec();
  const double mu = spec.materials.friction;
  const double torque = spec.motors.maxTorque;
  std::ostringstream x;
  x << "<mujoco model=\"" << model.name() << "\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"true\"/>\n"
    << "  <option timestep=\"" << num(settings.timeStep) << "\" gravity=\""
    << vec(0.0, -params.physics.gravity, 0.0) << "\" integrator=\""
    << (settings.implicit ? "implicit" : "Euler") << "\" impratio=\"" << num(settings.impratio)
    << "\" cone=\"" << (settings.ellipticCone ? "elliptic" : "pyramidal")
    << "\"/>\n"
    // Parts touch the ground only: contype 1 / conaffinity 0 on the robot, the reverse on the
    // ground. MuJoCo's default friction triple with the spec's sliding coefficient.
    << "  <default>\n"
    << "    <geom type=\"box\" contype=\"1\" conaffinity=\"0\" friction=\"" << num(mu)
    << " 0.005 0.0001\"/>\n"
    << "    <joint type=\"hinge\" axis=\"0 0 1\" limited=\"true\"/>\n"
    << "  </default>\n"
    << "  <worldbody>\n"
    // The plane's normal is its local z: turned by −90° about x onto +y.
    << "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" quat=\"" << num(std::sqrt(0.5)) << " "
    << num(-std::sqrt(0.5)) << " 0 0\" contype=\"0\" conaffinity=\"1\"/>\n";
  auto box = [&](const RobotPart& part, double mass, const std::string& indent) {
    x << indent << "<geom name=\"" << partName(part) << "\" size=\""
      << vec(part.size[0] / 2, part.size[1] / 2, part.size[2] / 2) << "\" mass=\"" << num(mass) << "\"/>\n";
  };
  // The trunk: a free body at its rest pose.
  const PartPose& trunk = pose[0];
  x << "    <body name=\"body\" pos=\"" << vec(trunk.p_W[0], trunk.p_W[1], trunk.p_W[2]) << "\">\n"
    << "      <freejoint name=\"root\"/>\n";
  box(parts[0], spec.body.mass, "      ");
  // Each leg: a chain of bodies, each placed relative to its parent at the rest pose (every
  // joint 0, parts axis-aligned), its hinge at the top of its box.
  const int perLeg = model.jointsPerLeg();
  std::vector<std::string> jointNames;
  for (int l = 0; l < model.legCount(); ++l) {
    std::string indent = "      ";
    const BoxSpec* boxes[] = {&spec.legs.thigh, &spec.legs.shin, &spec.legs.paw};
    const JointLimits limits[] = {model.hipLimits(), model.kneeLimits(), model.ankleLimits()};
    for (int k = 0; k < perLeg; ++k) {
      const std::size_t i = 1 + static_cast<std::size_t>(l * perLeg + k);
      const std::size_t parent = k == 0 ? 0 : i - 1;
      const auto& p = pose[i].p_W;
      const auto& q = pose[parent].p_W;
      const std::string joint = model.legs()[l].name + "_" + kJointNames[k];
      jointNames.push_back(joint);
      x << indent << "<body name=\"" << partName(parts[i]) << "\" pos=\""
        << vec(p[0] - q[0], p[1] - q[1], p[2] - q[2]) << "\">\n";
      x << indent << "  <joint name=\"" << joint << "\" pos=\"" << vec(0.0, parts[i].size[1] / 2, 0.0)
        << "\" range=\"" << num(limits[k].lo) << " " << num(limits[k].hi) << "\"/>\n";
      box(parts[i], boxes[k]->mass, indent + "  ");
      indent += "  ";
    }
    for (int k = perLeg - 1; k >= 0; --k) {
      indent.resize(indent.size() - 2);
      x << indent << "</body>\n";
    }
  }
  x << "    </body>\n  </worldbody>\n  <actuator>\n";
  for (const std::string& joint : jointNames)
    // A velocity servo, force = kv ctrl − kv qvel, clamped: MuJoCo's <velocity> spelled out; the
    // gains are set once compiled and per step (MujocoRobot::step).
    x << "    <general name=\"" << joint << "\" joint=\"" << joint
      << "\" gainprm=\"1\" biastype=\"affine\" biasprm=\"0 0 -1\" forcelimited=\"true\" forcerange=\""
      << num(-torque) << " " << num(torque) << "\"/>\n";
  x << "  </actuator>\n</mujoco>\n";
  return x.str();
}

MujocoRobot::MujocoRobot(const RobotModel& model, const Params& params, const MujocoSettings& settings)
    : m_robot(model), m_settings(settings) {
  const std::string xml = mujocoModelXml(model, params, settings);
  const double start = processCpuSeconds();
  m_model = compileMjcf(xml);
  m_data = mj_makeData(m_model);
  m_compileSeconds = processCpuSeconds() - start;
  m_trunk = mj_name2id(m_model, mjOBJ_BODY, "body");
  const std::vector<RobotPart> parts = robotParts(model);
  const int perLeg = model.jointsPerLeg();
  for (int l = 0; l < model.legCount(); ++l) {
    for (int k = 0; k < perLeg; ++k) {
      const std::string joint = model.legs()[l].name + "_" + kJointNames[k];
      const int j = mj_name2id(m_model, mjOBJ_JOINT, joint.c_str());
      const int a = mj_name2id(m_model, mjOBJ_ACTUATOR, joint.c_str());
      if (j < 0 || a < 0) throw std::runtime_error("MuJoCo: no joint or actuator " + joint);
      m_qpos.push_back(m_model->jnt_qposadr[j]);
      m_dof.push_back(m_model->jnt_dofadr[j]);
      m_actuator.push_back(a);
    }
    const RobotPart& foot = parts[1 + static_cast<std::size_t>(l * perLeg + perLeg - 1)];
    m_footGeom.push_back(mj_name2id(m_model, mjOBJ_GEOM, partName(foot).c_str()));
    m_footHalfHeight.push_back(foot.size[1] / 2);
  }
  m_target.assign(m_qpos.size(), 0.0);
  m_kv.assign(m_qpos.size(), settings.kv);
  m_saturated.assign(m_qpos.size(), 0);
  for (std::size_t j = 0; j < m_qpos.size(); ++j) {
    // The joint's inertia at the rest pose, the smaller of its own and MuJoCo's estimate
    // (1 / dof_invweight0): the lightest it can be, so a step is counted as unreachable only
    // when it surely is.
    const int dof = m_dof[j];
    m_minInertia.push_back(std::min(m_model->dof_M0[dof] > 0 ? m_model->dof_M0[dof] : 1e300,
                                    1.0 / m_model->dof_invweight0[dof]));
    const int a = m_actuator[j];
    m_model->actuator_gainprm[a * mjNGAIN] = settings.kv;
    m_model->actuator_biasprm[a * mjNBIAS + 2] = -settings.kv;
    // Bounded: the torque bound is applied by step(); Clamped: MuJoCo's forcerange.
    m_model->actuator_forcelimited[a] = settings.motor == MotorModel::Clamped ? 1 : 0;
  }
  reset();
}

MujocoRobot::~MujocoRobot() {
  mj_deleteData(m_data);
  mj_deleteModel(m_model);
}

void MujocoRobot::reset() {
  mj_resetData(m_model, m_data);
  std::fill(m_target.begin(), m_target.end(), 0.0);
  m_servoSteps = m_excessSteps = 0;
  m_maxExcess = 0.0;
  mj_forward(m_model, m_data);
}

const mjtNum* MujocoRobot::bodyPosition() const { return m_data->xpos + 3 * m_trunk; }

double MujocoRobot::jointAngle(int j) const { return m_data->qpos[m_qpos[static_cast<std::size_t>(j)]]; }

void MujocoRobot::setJointVelocity(int j, double velocity) {
  m_target[static_cast<std::size_t>(j)] = velocity;
}

void MujocoRobot::step() {
  const double h = m_model->opt.timestep;
  const double torque = m_robot.spec().motors.maxTorque;
  for (std::size_t j = 0; j < m_target.size(); ++j) {
    const int a = m_actuator[j];
    const double error = m_target[j] - m_data->qvel[m_dof[j]];
    m_saturated[j] =
        m_settings.motor == MotorModel::Bounded && std::abs(error) * m_minInertia[j] >= h * torque;
    if (m_saturated[j]) {
      // Full torque for a whole step cannot reach the target: a constant torque, with no
      // implicit damping term.
      m_model->actuator_gainprm[a * mjNGAIN] = 1.0;
      m_model->actuator_biasprm[a * mjNBIAS + 2] = 0.0;
      m_data->ctrl[a] = error > 0 ? torque : -torque;
    } else {
      m_model->actuator_gainprm[a * mjNGAIN] = m_kv[j];
      m_model->actuator_biasprm[a * mjNBIAS + 2] = -m_kv[j];
      m_data->ctrl[a] = m_target[j];
    }
  }
  mj_step(m_model, m_data);
  if (m_settings.motor == MotorModel::Bounded) {
    for (std::size_t j = 0; j < m_target.size(); ++j) {
      if (m_saturated[j]) continue;
      ++m_servoSteps;
      // The servo's force over the step, implicit: kv (target − speed at the end).
      const double force = m_kv[j] * (m_target[j] - m_data->qvel[m_dof[j]]);
      if (std::abs(force) > torque) {
        ++m_excessSteps;
        m_maxExcess = std::max(m_maxExcess, std::abs(force) - torque);
      }
    }
  }
}

bool MujocoRobot::footTouches(int leg) const {
  const int g = m_footGeom[static_cast<std::size_t>(leg)];
  for (int c = 0; c < m_data->ncon; ++c)
    if (m_data->contact[c].geom1 == g || m_data->contact[c].geom2 == g) return true;
  return false;
}

std::array<double, 3> MujocoRobot::footPoint(int leg) const {
  const std::size_t l = static_cast<std::size_t>(leg);
  const mjtNum* p = m_data->geom_xpos + 3 * m_footGeom[l];
  const mjtNum* R = m_data->geom_xmat + 9 * m_footGeom[l];  // row-major
  const double h = m_footHalfHeight[l];
  return {p[0] - R[1] * h, p[1] - R[4] * h, p[2] - R[7] * h};
}

void SlipMeter::add(int leg, bool touching, const std::array<double, 3>& foot, double period) {
  const std::size_t l = static_cast<std::size_t>(leg);
  if (touching && m_wasTouching[l]) {
    m_slide += std::hypot(foot[0] - m_last[l][0], foot[2] - m_last[l][2]);
    m_stanceSeconds += period;
  }
  m_wasTouching[l] = touching ? 1 : 0;
  m_last[l] = foot;
}

namespace {

// False (and `r` says why) if the state is non-finite or absurdly fast.
bool stateSane(const MujocoRobot& robot, MujocoWalkResult& r, double t) {
  const mjModel* m = robot.model();
  const mjData* d = robot.data();
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(d->qpos[i])) {
      r.blewUp = true;
      r.reason = "non-finite state at t = " + std::to_string(t) + " s";
      return false;
    }
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(d->qvel[i]) || std::abs(d->qvel[i]) > 500.0) {
      r.blewUp = true;
      r.reason = "absurd speed at t = " + std::to_string(t) + " s";
      return false;
    }
  return true;
}

struct Observer {
  explicit Observer(const MujocoRobot& robot)
      : slip(robot.robot().legCount()), startX(robot.bodyPosition()[0]) {}
  void sample(const MujocoRobot& robot, double period) {
    int touching = 0;
    for (int l = 0; l < robot.robot().legCount(); ++l) {
      const bool t = robot.footTouches(l);
      touching += t ? 1 : 0;
      slip.add(l, t, robot.footPoint(l), period);
    }
    contacts += touching;
    iterations += robot.data()->solver_iter;
    ++samples;
  }
  // The walk's figures once it has ended after `simulatedTime` s, costing `cpuSeconds`.
  void finish(const MujocoRobot& robot, MujocoWalkResult& r, double simulatedTime, double cpuSeconds) const {
    r.cpuSeconds = cpuSeconds;
    r.servoExcessShare = robot.servoExcessShare();
    r.maxServoExcess = robot.maxServoExcess();
    r.simulatedTime = simulatedTime;
    r.distance = robot.bodyPosition()[0] - startX;
    r.meanSlipSpeed = slip.meanSlipSpeed();
    r.stanceSeconds = slip.stanceSeconds();
    r.meanContacts = samples ? contacts / samples : 0.0;
    r.meanSolverIterations = samples ? iterations / samples : 0.0;
  }
  SlipMeter slip;
  double startX;  // body x at the start, m
  double contacts = 0.0, iterations = 0.0;
  long samples = 0;
};

}  // namespace

MujocoWalkResult mujocoReplayWalk(MujocoRobot& robot, const std::vector<double>& commands, long steps,
                                  double controlPeriod, bool measureSlip) {
  robot.reset();
  const mjModel* m = robot.model();
  const double dt = m->opt.timestep;
  const long stepsPerControl = std::max(1L, std::lround(controlPeriod / dt));
  const int joints = robot.jointCount();
  Observer observer(robot);
  MujocoWalkResult r;
  std::size_t next = 0;
  const double start = processCpuSeconds();
  long s = 0;
  for (; s < steps; ++s) {
    if (s % stepsPerControl == 0)
      for (int j = 0; j < joints; ++j)
        if (next < commands.size()) robot.setJointVelocity(j, commands[next++]);
    robot.step();
    if ((s + 1) % stepsPerControl == 0) {
      if (!stateSane(robot, r, (s + 1) * dt)) {
        ++s;
        break;
      }
      if (measureSlip) observer.sample(robot, controlPeriod);
    }
  }
  observer.finish(robot, r, static_cast<double>(s) * dt, processCpuSeconds() - start);
  return r;
}

MujocoWalkResult mujocoControlledWalk(MujocoRobot& robot, GaitController& controller, double walkTime,
                                      double controlPeriod) {
  robot.reset();
  const mjModel* m = robot.model();
  const RobotModel& model = robot.robot();
  const double dt = m->opt.timestep;
  const long stepsPerControl = std::max(1L, std::lround(controlPeriod / dt));
  const long steps = std::lround(walkTime / dt);
  const int perLeg = model.jointsPerLeg();
  const double maxSpeed = model.spec().motors.maxSpeed;
  const std::size_t legs = static_cast<std::size_t>(model.legCount());
  std::vector<double> angles(2 * legs), velocities(2 * legs);
  Observer observer(robot);
  MujocoWalkResult r;
  const double start = processCpuSeconds();
  long s = 0;
  for (; s < steps; ++s) {
    if (s % stepsPerControl == 0) {
      for (std::size_t l = 0; l < legs; ++l) {
        angles[2 * l] = robot.jointAngle(perLeg * static_cast<int>(l));
        angles[2 * l + 1] = robot.jointAngle(perLeg * static_cast<int>(l) + 1);
      }
      controller.control(static_cast<double>(s) * dt, angles, velocities);
      for (std::size_t l = 0; l < legs; ++l) {
        const int j = perLeg * static_cast<int>(l);
        auto limit = [&](double v) { return std::isfinite(v) ? std::clamp(v, -maxSpeed, maxSpeed) : 0.0; };
        robot.setJointVelocity(j, limit(velocities[2 * l]));
        robot.setJointVelocity(j + 1, limit(velocities[2 * l + 1]));
        if (perLeg == 3) {
          // The walk's rule (DESIGN.md): the paw kept parallel to the ground, ankle = −(hip +
          // knee) within its limits, approached by half the remaining error per control period.
          const double target = model.ankleLimits().clamp(-(angles[2 * l] + angles[2 * l + 1]));
          const double error = target - robot.jointAngle(j + 2);
          robot.setJointVelocity(j + 2, std::clamp(0.5 * error / controlPeriod, -maxSpeed, maxSpeed));
        }
      }
    }
    robot.step();
    if ((s + 1) % stepsPerControl == 0) {
      if (!stateSane(robot, r, (s + 1) * dt)) {
        ++s;
        break;
      }
      observer.sample(robot, controlPeriod);
    }
  }
  observer.finish(robot, r, static_cast<double>(s) * dt, processCpuSeconds() - start);
  return r;
}

}  // namespace leggen::mujoco_bench

// The MuJoCo yardstick (docs/benchmark.md, "MuJoCo yardstick"): the same robot as our ODE walk,
// built as an MJCF model from the public RobotModel, walked by MuJoCo 2.2 so our walk's cost and
// accuracy can be set against another engine. Outside core/: it uses only the public API.
//
// The model keeps the project's axes (x forward, y up, z lateral): gravity along −y, the ground
// plane y = 0 (MuJoCo's plane normal, its local z, turned onto +y). Every part is a box with the
// spec's mass (inertia from the box, as ODE's dMassSetBoxTotal), placed at restPose(); hinges
// about z at the hip, knee and ankle with the spec's limits; the parts touch the ground only
// (no self-collision, as in the ODE walk), with friction mu from the spec.
//
// ODE's angular motor is a velocity constraint with a force bound, solved exactly in the LCP: the
// joint moves at the target speed unless that needs more than the maximum torque. MuJoCo 2.2 has
// no such element; its nearest is a velocity actuator, torque = kv (target − speed) clamped to
// ± the maximum torque (MotorModel::Clamped, the default, kv 100, implicit integrator), which is
// either soft or, stiff, wrong while saturated; nothing cheap in MuJoCo 2.2 is ODE's motor.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "leggen/control/gait.h"
#include "leggen/robot/params.h"
#include "leggen/robot/robot_model.h"

namespace leggen::mujoco_bench {

/// How ODE's bounded angular motor is rendered in MuJoCo (see the file comment).
enum class MotorModel {
  /// MuJoCo's velocity actuator, force = kv (target − speed) clamped to ± the maximum torque by
  /// forcerange. The default. With a stiff kv MuJoCo 2.2's implicit integrator still treats the
  /// −kv·speed term implicitly while the force is clamped, which adds a damping of kv to a
  /// saturated joint (measured, kv 1000: a joint commanded to 1.2 rad/s reached 0.16 rad/s in
  /// 0.1 s at 12 N·m; ODE's motor reached it in one step); with the Euler integrator a stiff kv
  /// is unstable on the light paws (kv dt / I = 370 at kv 10 on a 2.7e-4 kg·m² paw).
  Clamped,
  /// Tried, kept for the record: the same servo unclamped and implicit, switched to exactly
  /// ± the maximum torque for a step when even that cannot reach the target speed at the
  /// joint's lightest inertia (MujocoRobot::step). It tracks the commands closely in the air,
  /// but a loaded joint (a foot on the ground) then gets more than the maximum torque (counted:
  /// servoExcessShare; up to hundreds of N·m), so it is not ODE's motor either.
  Bounded,
};

struct MujocoSettings {
  double timeStep = 0.01;  ///< s
  double kv = 100.0;       ///< velocity servo gain, N·m·s/rad
  bool implicit = true;    ///< integrator "implicit" (else MuJoCo's default, Euler: unstable here)
  MotorModel motor = MotorModel::Clamped;
  /// For diagnosis only (the yardstick keeps MuJoCo's defaults, 1 and pyramidal): MuJoCo's
  /// friction-to-normal impedance ratio and an elliptic friction cone.
  double impratio = 1.0;
  bool ellipticCone = false;
};

/// The MJCF text of `model` under `params` (gravity, friction from the spec) and `settings`.
/// Solver, contact softness (solref/solimp) and everything else are MuJoCo's defaults.
std::string mujocoModelXml(const RobotModel& model, const Params& params, const MujocoSettings& settings);

/// A compiled model and its data, with the indices a walk needs. Not copyable.
class MujocoRobot {
 public:
  /// @throws std::runtime_error with MuJoCo's message if the model does not compile.
  MujocoRobot(const RobotModel& model, const Params& params, const MujocoSettings& settings);
  ~MujocoRobot();
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  const mjModel* model() const { return m_model; }
  mjData* data() const { return m_data; }
  const RobotModel& robot() const { return m_robot; }
  const MujocoSettings& settings() const { return m_settings; }
  double compileSeconds() const { return m_compileSeconds; }

  /// Back to the start pose (every joint 0, feet 1 mm above the ground), at rest.
  void reset();
  /// The trunk's centre, m.
  const mjtNum* bodyPosition() const;
  /// Joint angle and actuator of joint `j` (leg-major: hip, knee[, ankle] of each leg).
  double jointAngle(int j) const;
  /// Sets the target speed of joint j's servo (held until changed).
  void setJointVelocity(int j, double velocity);
  /// One mj_step with the servos set for their targets (see MujocoSettings::saturationAware).
  void step();
  int jointCount() const { return static_cast<int>(m_qpos.size()); }
  /// The servo gain of joint j, N·m·s/rad.
  double servoGain(int j) const { return m_kv[static_cast<std::size_t>(j)]; }
  /// Since reset(), with MotorModel::Bounded: the share of servo joint-steps whose force
  /// exceeded the maximum torque, and the largest excess, N·m.
  double servoExcessShare() const {
    return m_servoSteps ? static_cast<double>(m_excessSteps) / static_cast<double>(m_servoSteps) : 0.0;
  }
  double maxServoExcess() const { return m_maxExcess; }
  /// Per leg: whether its endpoint (paw, or shin without a paw) touches the ground, and the
  /// centre of the endpoint's lower face in the world.
  bool footTouches(int leg) const;
  std::array<double, 3> footPoint(int leg) const;

 private:
  const RobotModel& m_robot;
  MujocoSettings m_settings;
  mjModel* m_model = nullptr;
  mjData* m_data = nullptr;
  int m_trunk = -1;
  std::vector<int> m_qpos, m_dof, m_actuator, m_footGeom;
  std::vector<double> m_target, m_kv, m_minInertia;
  std::vector<char> m_saturated;
  long m_servoSteps = 0, m_excessSteps = 0;
  double m_maxExcess = 0.0;
  std::vector<double> m_footHalfHeight;
  double m_compileSeconds = 0.0;
};

/// Sliding of the feet while they stand: for every leg and control period in which its endpoint
/// touched the ground at both ends, the horizontal (x, z) distance the endpoint moved.
class SlipMeter {
 public:
  explicit SlipMeter(int legs) : m_last(legs), m_wasTouching(legs, 0) {}
  void add(int leg, bool touching, const std::array<double, 3>& foot, double period);
  double stanceSeconds() const { return m_stanceSeconds; }  ///< leg-seconds in stance
  double slideMeters() const { return m_slide; }            ///< summed over legs
  /// Mean sliding speed of a standing foot, m/s.
  double meanSlipSpeed() const { return m_stanceSeconds > 0 ? m_slide / m_stanceSeconds : 0.0; }

 private:
  std::vector<std::array<double, 3>> m_last;
  std::vector<char> m_wasTouching;
  double m_stanceSeconds = 0.0, m_slide = 0.0;
};

struct MujocoWalkResult {
  bool blewUp = false;
  std::string reason;
  double distance = 0.0;       ///< trunk x at the end minus at the start, m
  double simulatedTime = 0.0;  ///< s
  double cpuSeconds = 0.0;     ///< the stepping loop only (the model is compiled once)
  double meanSlipSpeed = 0.0;  ///< SlipMeter::meanSlipSpeed, m/s
  double stanceSeconds = 0.0;  ///< leg-seconds in stance
  double meanContacts = 0.0;   ///< endpoints on the ground, averaged over control periods
  double meanSolverIterations = 0.0;
  double servoExcessShare = 0.0;  ///< MujocoRobot::servoExcessShare at the end
  double maxServoExcess = 0.0;    ///< N·m
};

/// Replays joint velocity `commands` recorded by an ODE walk (WalkOptions::recordCommands: each
/// control period, hip, knee[, ankle] of every leg) for `steps` steps of the model's time step,
/// from the start pose, setting them once per control period. `measureSlip` adds the foot
/// sampling (outside the timed share only when false: time with it off).
MujocoWalkResult mujocoReplayWalk(MujocoRobot& robot, const std::vector<double>& commands, long steps,
                                  double controlPeriod, bool measureSlip);

/// Walks `controller` closed-loop: it reads MuJoCo's joint angles once per control period, as in
/// our walk; the walk's rules are applied to its output (speeds clamped to the motor's maximum;
/// the ankle servoed to keep the paw parallel). For `walkTime` s.
MujocoWalkResult mujocoControlledWalk(MujocoRobot& robot, GaitController& controller, double walkTime,
                                      double controlPeriod);

}  // namespace leggen::mujoco_bench

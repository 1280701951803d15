#include "leggen/sim/walk.h"

#include "leggen/control/expressed_genome.h"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "control/servo.h"
#include "io/json_archive.h"
#include "leggen/common/assert.h"
#include "leggen/common/rng.h"
#include "leggen/sim/fitness.h"
#include "leggen/sim/noise_envelope.h"
#include "leggen/sim/start_height.h"
#include "leggen/sim/terrain.h"
#include "sim/ode_runtime.h"
#include "sim/ode_world.h"
#include "sim/robot_body.h"

namespace leggen {

std::string toString(WalkOutcome outcome) {
  switch (outcome) {
    case WalkOutcome::Completed: return "completed";
    case WalkOutcome::Fell: return "fell";
    case WalkOutcome::BlewUp: return "blew_up";
    case WalkOutcome::Crashed: return "crashed";
  }
  return "?";
}

std::optional<WalkOutcome> walkOutcomeNamed(std::string_view name) {
  for (WalkOutcome o : {WalkOutcome::Completed, WalkOutcome::Fell, WalkOutcome::BlewUp, WalkOutcome::Crashed})
    if (toString(o) == name) return o;
  return std::nullopt;
}

namespace {

using sim::RobotBodies;

void blowUp(WalkResult& result, double t, const std::string& reason) {
  result.outcome = WalkOutcome::BlewUp;
  result.reason = "physics blew up at t = " + io::formatNumber(std::round(t * 1e6) / 1e6) + " s: " + reason;
}

// Body poses and speeds that are finite and below the limits; otherwise a reason.
bool physicsSane(const RobotBodies& robot, const WalkParams& walk, std::string& reason) {
  for (dBodyID b : robot.all) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(p[i]) || !std::isfinite(v[i]) || !std::isfinite(w[i])) {
        reason = "non-finite body state";
        return false;
      }
    }
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double spin = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (speed > walk.maxLinearSpeed) {
      reason = "a body moved at " + std::to_string(speed) + " m/s";
      return false;
    }
    if (spin > walk.maxAngularSpeed) {
      reason = "a body spun at " + std::to_string(spin) + " rad/s";
      return false;
    }
  }
  return true;
}

std::array<double, 3> readGyro(dBodyID body, GyroFrame frame) {
  const dReal* w = dBodyGetAngularVel(body);
  if (frame == GyroFrame::World) return {w[0], w[1], w[2]};
  dVector3 b;
  dBodyVectorFromWorld(body, w[0], w[1], w[2], b);
  return {b[0], b[1], b[2]};
}

// The terrain of a world that is not flat; none for the flat world (the plane alone).
std::optional<Terrain> terrainOf(const WalkOptions& options) {
  if (!options.world || isFlat(*options.world)) return std::nullopt;
  return Terrain(*options.world);
}

// The diagonal of the robot's largest box: its parts' widest extent in any pose.
double largestPartDiameter(const RobotModel& model) {
  const RobotSpec& s = model.spec();
  double widest = 0.0;
  for (const BoxSpec* b : {&s.body, &s.legs.thigh, &s.legs.shin, &s.legs.paw})
    widest = std::max(widest,
                      std::sqrt(b->size[0] * b->size[0] + b->size[1] * b->size[1] + b->size[2] * b->size[2]));
  return widest;
}

// The walk's mutable state: the world, the robot in it, and buffers sized once.
class Walk {
 public:
  Walk(const RobotModel& model, const Params& params, const WalkOptions& options)
      : m_model(model),
        m_params(params),
        m_options(options),
        m_terrain(terrainOf(options)),
        m_world(params.physics.gravity, params.physics.jointStiffness, params.physics.jointDamping,
                params.physics.timeStep,
                m_terrain ? m_terrain->groundNormal() : std::array<double, 3>{0.0, 1.0, 0.0}),
        m_surface(sim::groundSurface(model.spec().materials.friction * options.frictionScale,
                                     params.physics.contactStiffness, params.physics.contactDamping,
                                     params.physics.timeStep)) {
    double height = options.upsideDown
                        ? model.spec().body.size[1] / 2.0 + sim::kStartClearance
                        : sim::startHeight(model) + (options.holdBodyInAir ? WalkOptions::kHoldHeight : 0.0);
    if (m_terrain) {
      m_world.addTerrain(*m_terrain, options.frictionScale);
      height += terrainUnderRobot(*m_terrain, model);
    }
    const std::array<double, 9> identity{1, 0, 0, 0, 1, 0, 0, 0, 1};
    const std::array<double, 9> flippedAboutX{1, 0, 0, 0, -1, 0, 0, 0, -1};
    m_robot = sim::buildRobotBodies(m_world, model, {0.0, height, 0.0},
                                    options.upsideDown ? flippedAboutX : identity, params.physics.jointMotor);
    if (m_terrain) m_world.prepareHeightfield(largestPartDiameter(model));
    if (options.holdBodyInAir) {
      dJointID hold = dJointCreateFixed(m_world.id(), nullptr);
      dJointAttach(hold, m_robot.body, nullptr);
      dJointSetFixed(hold);
    }
    const std::size_t legs = m_robot.legs.size();
    m_driven.assign(legs * RobotModel::kDrivenJointsPerLeg, 0.0);
    m_velocities.assign(m_driven.size(), 0.0);
    m_joints.assign(legs * model.jointsPerLeg(), 0.0);
    m_touching.assign(legs, 0);
    m_feet.assign(legs, {});
    m_parts.assign(m_robot.all.size(), {});
    m_command.assign(m_joints.size(), 0.0);
    if (options.disturbance) {
      if (options.disturbance->encoderNoise > 0.0) m_encoderNoise.emplace(options.disturbance->encoderSeed);
      m_delayLine.assign(static_cast<std::size_t>(options.disturbance->controlDelay),
                         std::vector<double>(m_joints.size(), 0.0));
    }
  }

  WalkResult run(GaitController& controller);

 private:
  void readJoints();
  void addEncoderNoise();
  void control(GaitController& controller, double t);
  void setMotors(const std::vector<double>& speeds);
  void push(double t, double dt);
  int collide();  // returns the number of endpoints touching the ground
  void emitSample(double t, const std::array<double, 3>& gyro);

  const RobotModel& m_model;
  const Params& m_params;
  const WalkOptions& m_options;
  std::optional<Terrain> m_terrain;  // before the world, which holds geoms made from it
  sim::OdeWorld m_world;
  dSurfaceParameters m_surface;
  RobotBodies m_robot;
  std::vector<double> m_driven, m_velocities, m_joints;
  std::vector<int> m_touching;
  std::vector<std::array<double, 3>> m_feet;
  std::vector<PartPose> m_parts;
  // A drawn world's disturbances (none without one).
  std::optional<Rng> m_encoderNoise;
  // The commands still on their way: a ring of d periods, m_delayNext the oldest (sized once,
  // so a delayed walk does not allocate either).
  std::vector<std::vector<double>> m_delayLine;
  std::size_t m_delayNext = 0;
  std::vector<double> m_command;  // this period's commands, leg-major
  std::size_t m_nextPush = 0;
};

void Walk::readJoints() {
  const int perLeg = m_model.jointsPerLeg();
  for (std::size_t l = 0; l < m_robot.legs.size(); ++l) {
    const sim::LegBodies& leg = m_robot.legs[l];
    const double hip = dJointGetHingeAngle(leg.hip);
    const double knee = dJointGetHingeAngle(leg.knee);
    m_driven[2 * l] = hip;
    m_driven[2 * l + 1] = knee;
    m_joints[perLeg * l] = hip;
    m_joints[perLeg * l + 1] = knee;
    if (leg.ankle) m_joints[perLeg * l + 2] = dJointGetHingeAngle(leg.ankle);
  }
}

// The encoders as the controller reads them: each joint reading plus N(0, σ²).
void Walk::addEncoderNoise() {
  const double sigma = m_options.disturbance->encoderNoise;
  const int perLeg = m_model.jointsPerLeg();
  for (std::size_t l = 0; l < m_robot.legs.size(); ++l) {
    for (int j = 0; j < perLeg; ++j) m_joints[perLeg * l + j] += sigma * m_encoderNoise->gaussian();
    m_driven[2 * l] = m_joints[perLeg * l];
    m_driven[2 * l + 1] = m_joints[perLeg * l + 1];
  }
}

void Walk::control(GaitController& controller, double t) {
  readJoints();
  if (m_encoderNoise) addEncoderNoise();
  controller.control(t, m_driven, m_velocities);
  const double maxSpeed = m_model.spec().motors.maxSpeed;
  const double period = m_params.physics.controlPeriod;
  const int perLeg = m_model.jointsPerLeg();
  std::fill(m_command.begin(), m_command.end(), 0.0);
  for (std::size_t l = 0; l < m_robot.legs.size(); ++l) {
    auto limit = [&](double v) { return std::isfinite(v) ? std::clamp(v, -maxSpeed, maxSpeed) : 0.0; };
    m_command[perLeg * l] = limit(m_velocities[2 * l]);
    m_command[perLeg * l + 1] = limit(m_velocities[2 * l + 1]);
    if (m_robot.legs[l].ankle) {
      // Direct kinematics keeps the paw parallel to the ground: ankle = −(hip + knee).
      const double target = m_model.ankleLimits().clamp(-(m_driven[2 * l] + m_driven[2 * l + 1]));
      const double error = target - m_joints[perLeg * l + 2];
      m_command[perLeg * l + 2] = servoVelocity(error, maxSpeed, period);
    }
  }
  if (!m_delayLine.empty()) {
    // A delay of d periods: the motors get the commands of d periods ago (at first, stand still).
    std::swap(m_command, m_delayLine[m_delayNext]);
    m_delayNext = (m_delayNext + 1) % m_delayLine.size();
  }
  setMotors(m_command);
}

void Walk::setMotors(const std::vector<double>& speeds) {
  const int perLeg = m_model.jointsPerLeg();
  for (std::size_t l = 0; l < m_robot.legs.size(); ++l) {
    const sim::LegBodies& leg = m_robot.legs[l];
    sim::setMotorSpeed(leg.hipMotor, speeds[perLeg * l]);
    sim::setMotorSpeed(leg.kneeMotor, speeds[perLeg * l + 1]);
    if (leg.ankle) sim::setMotorSpeed(leg.ankleMotor, speeds[perLeg * l + 2]);
    if (m_options.recordCommands) {
      m_options.recordCommands->insert(m_options.recordCommands->end(), speeds.begin() + perLeg * l,
                                       speeds.begin() + perLeg * (l + 1));
    }
  }
}

// The pushes due in the step [t, t + dt): each as a force of impulse / dt for that one step.
void Walk::push(double t, double dt) {
  const std::vector<Push>& pushes = m_options.disturbance->pushes;
  while (m_nextPush < pushes.size() && pushes[m_nextPush].time < t + dt) {
    const Push& p = pushes[m_nextPush++];
    if (p.time < t) continue;  // before the walk's first step
    dBodyAddForce(m_robot.body, p.impulse[0] / dt, p.impulse[1] / dt, p.impulse[2] / dt);
  }
}

int Walk::collide() {
  const int maxContacts = m_params.physics.maxContacts;
  const bool alongSlip = m_params.physics.frictionDirections == FrictionDirections::Slip;
  std::fill(m_touching.begin(), m_touching.end(), 0);
  for (std::size_t g = 0; g < m_robot.geoms.size(); ++g) {
    const int n = m_terrain ? m_world.collideWithTerrain(m_robot.geoms[g], m_surface, maxContacts, alongSlip)
                            : m_world.collideWithGround(m_robot.geoms[g], m_surface, maxContacts, alongSlip);
    const int leg = m_robot.geomLeg[g];
    if (leg >= 0 && n > 0) m_touching[leg] = 1;
  }
  int touching = 0;
  for (int t : m_touching) touching += t;
  return touching;
}

void Walk::emitSample(double t, const std::array<double, 3>& gyro) {
  readJoints();
  for (std::size_t l = 0; l < m_robot.legs.size(); ++l) {
    const sim::LegBodies& leg = m_robot.legs[l];
    dVector3 p;
    dBodyGetRelPointPos(dGeomGetBody(leg.foot), 0.0, -leg.footHalfHeight, 0.0, p);
    m_feet[l] = {p[0], p[1], p[2]};
  }
  sim::readPartPoses(m_robot, m_parts);
  const PartPose& body = m_parts.front();  // the trunk is the first body
  m_options.onSample(WalkSample{t, body.p_W, body.q_W, gyro, m_joints, m_touching, m_feet, m_parts});
}

WalkResult Walk::run(GaitController& controller) {
  const PhysicsParams& physics = m_params.physics;
  const WalkParams& walk = m_params.walk;
  const double dt = physics.timeStep;
  const long stepsPerControl = std::lround(physics.controlPeriod / dt);
  const long steps = std::lround(walk.time / dt);
  const int iterations = physics.stepper == Stepper::QuickStep ? physics.quickStepIterations : 0;
  // QuickStep reorders constraints with ODE's process-wide generator: reseed it so a walk repeats.
  dRandSetSeed(0);

  WalkResult result;
  SensorLog sensors;
  const double startX = dBodyGetPosition(m_robot.body)[0];
  double airborne = 0.0;  // s with every endpoint off the ground
  long step = 0;
  try {
    while (step < steps) {
      // Control: the controller reads the encoders and sets the motors, once per control period.
      if (step % stepsPerControl == 0) control(controller, step * dt);
      // Collide every part with the ground, step, drop this step's contacts.
      const int touching = collide();
      if (m_options.disturbance) push(step * dt, dt);
      m_world.step(dt, iterations);
      ++step;
      const double t = step * dt;
      // Monitor: a blown-up state ends the walk at once.
      std::string reason;
      if (!physicsSane(m_robot, walk, reason)) {
        blowUp(result, t, reason);
        break;
      }
      // Sensors, once per control period.
      if (step % stepsPerControl == 0) {
        const std::array<double, 3> gyro = readGyro(m_robot.body, m_params.sensors.gyroscope);
        sensors.add(gyro, touching);
        if (m_options.onSample) emitSample(t, gyro);
      }
      // Fall rule: every endpoint off the ground for more than the fall time.
      airborne = touching == 0 ? airborne + dt : 0.0;
      if (airborne > walk.fallTime + 1e-9 && !m_options.holdBodyInAir) {
        result.outcome = WalkOutcome::Fell;
        result.reason =
            "every endpoint was off the ground for more than " + io::formatNumber(walk.fallTime) + " s";
        break;
      }
    }
  } catch (const sim::OdeError& e) {
    blowUp(result, step * dt, e.what());
  }
  result.simulatedTime = step * dt;
  result.samples = sensors.count();
  if (result.outcome == WalkOutcome::BlewUp) {
    result.fitness = walk.failureFitness;
    return result;
  }
  result.distance = dBodyGetPosition(m_robot.body)[0] - startX;
  result.instability = sensors.instability();
  result.contacts = sensors.meanContacts();
  result.fitness = gaitFitness(result.distance, result.instability, result.contacts, m_model.legCount());
  return result;
}

}  // namespace

WalkResult runWalk(const RobotModel& model, const Params& params, GaitController& controller,
                   const WalkOptions& options) {
  std::optional<Walk> walk;
  try {
    walk.emplace(model, params, options);
  } catch (const sim::OdeError& e) {
    WalkResult result;
    result.outcome = WalkOutcome::BlewUp;
    result.reason = std::string("the robot could not be built in the physics: ") + e.what();
    result.fitness = params.walk.failureFitness;
    return result;
  }
  return walk->run(controller);
}

WalkResult runWalk(const RobotModel& model, const Params& params, GaitController& controller,
                   std::span<const double> genome, const WalkOptions& options) {
  if (!noiseEnabled(params.noise)) return runWalk(model, params, controller, options);
  const NoiseDraw noise = drawNoise(params, genome);
  WalkOptions varied = options;
  varied.frictionScale *= noise.frictionScale;
  return runWalk(model, noisyParams(params, noise), controller, varied);
}

WalkResult runWalk(const RobotModel& model, const Params& params, GaitMethod method, GaitPattern pattern,
                   std::span<const double> genome, const WalkOptions& options) {
  const ExpressedGenome expressed = expressGenome(method, pattern, model, params, genome);
  const RobotModel& robot = expressed.robot(model);
  std::unique_ptr<GaitController> controller =
      makeGaitController(method, pattern, robot, params, expressed.gaitGenes);
  return runWalk(robot, params, *controller, genome, options);
}

}  // namespace leggen

#include "leggen/replay/replay_recording.h"

#include "leggen/control/expressed_genome.h"

#include <algorithm>
#include <mutex>

#include "leggen/sim/fitness.h"

namespace leggen {

std::size_t ReplayRecording::frameAt(double t) const {
  if (frames.empty()) return 0;
  // First frame later than t, minus one.
  const auto it = std::upper_bound(frames.begin(), frames.end(), t,
                                   [](double time, const SceneFrame& f) { return time < f.time; });
  return it == frames.begin() ? 0 : static_cast<std::size_t>(it - frames.begin()) - 1;
}

std::vector<std::vector<std::array<double, 3>>> ReplayRecording::trailsBefore(std::size_t frame,
                                                                              double seconds) const {
  std::vector<std::vector<std::array<double, 3>>> trails;
  if (frame >= frames.size()) return trails;
  const std::size_t first = frameAt(frames[frame].time - seconds);
  trails.resize(frames[frame].p_WEndpoint.size());
  for (std::size_t leg = 0; leg < trails.size(); ++leg) {
    trails[leg].reserve(frame - first + 1);
    for (std::size_t i = first; i <= frame; ++i)
      if (leg < frames[i].p_WEndpoint.size()) trails[leg].push_back(frames[i].p_WEndpoint[leg]);
  }
  return trails;
}

bool sameFigures(const WalkResult& a, const WalkResult& b) {
  return a.outcome == b.outcome && a.distance == b.distance && a.instability == b.instability &&
         a.contacts == b.contacts && a.fitness == b.fitness;
}

ReplayRecording recordReplay(const ReplayRequest& request,
                             const std::function<void(const WalkSample&)>& onSample) {
  static std::mutex oneWalkAtATime;
  const RobotModel model = buildRobotModel(request.setup.robot, request.setup.robotSource);
  checkParams(request.setup.params, request.setup.robotSource);
  // The robot on screen is the one the genome designs (the run's robot when it has no ranges).
  const ExpressedGenome expressed =
      expressGenome(request.setup.method, request.setup.pattern, model, request.setup.params, request.genes);
  const RobotModel& robot = expressed.robot(model);

  ReplayRecording rec;
  rec.parts = robotParts(robot);
  rec.frames.push_back(restFrame(robot, request.setup.world));  // where the walk starts
  const double startX = rec.frames.front().parts.front().p_W[0];
  const double steps = request.setup.params.walk.time / request.setup.params.physics.controlPeriod;
  rec.frames.reserve(static_cast<std::size_t>(std::max(0.0, steps)) + 2);

  // Every sample becomes a frame, with the sensors' running figures (the walk's own SensorLog
  // sees the same readings, so the last frame's G and B are the walk's).
  SensorLog sensors;
  WalkOptions options = worldOptions(request.setup);
  options.onSample = [&](const WalkSample& s) {
    SceneFrame f;
    f.time = s.time;
    f.parts.assign(s.parts.begin(), s.parts.end());
    f.p_WEndpoint.assign(s.p_WEndpoint.begin(), s.p_WEndpoint.end());
    f.touching.assign(s.touching.begin(), s.touching.end());
    int touching = 0;
    for (int t : s.touching) touching += t;
    sensors.add(s.gyro, touching);
    f.figures.distance = s.p_WBody[0] - startX;
    f.figures.instability = sensors.instability();
    f.figures.contacts = sensors.meanContacts();
    f.figures.fitness =
        gaitFitness(f.figures.distance, f.figures.instability, f.figures.contacts, robot.legCount());
    rec.frames.push_back(std::move(f));
    if (onSample) onSample(s);
  };
  {
    const std::lock_guard<std::mutex> lock(oneWalkAtATime);
    rec.result = runWalk(model, request.setup.params, request.setup.method, request.setup.pattern,
                         request.genes, options);
  }
  // A walk that ended early (fell, blew up) may have stopped between samples, and a blown-up
  // walk's F is the failure fitness: its last frame shows the walk's own figures. A completed
  // walk's last sample is its end, and the running figures are already the walk's (tested).
  if (rec.result.outcome != WalkOutcome::Completed) {
    RunningFigures& last = rec.frames.back().figures;
    last = {rec.result.distance, rec.result.instability, rec.result.contacts, rec.result.fitness};
  }
  if (!request.setup.trial && scoresOverDrawnWorlds(request.setup.params, &request.setup.world))
    rec.score = scoreWalk(model, request.setup, request.genes);
  rec.hasRecorded = request.recorded.has_value();
  rec.matchesRecorded =
      rec.hasRecorded && sameFigures(rec.score ? *rec.score : rec.result, *request.recorded);
  return rec;
}

}  // namespace leggen

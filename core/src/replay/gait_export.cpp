#include "leggen/replay/gait_export.h"

#include "leggen/control/expressed_genome.h"
#include "leggen/control/genome_file.h"
#include "leggen/export/joint_trajectory.h"
#include "leggen/io/atomic_file.h"
#include "leggen/io/trajectory.h"
#include "leggen/robot/robot_model.h"

namespace leggen {

GaitExport exportGait(const ReplayRequest& request, const GaitExportPaths& paths) {
  const WalkSetup& setup = request.setup;
  const RobotModel nominal = buildRobotModel(setup.robot, setup.robotSource);
  // A co-design genome is written out as the gait of the robot it designs (champion_robot.json):
  // an ordinary robot and genome that walk alike.
  const ExpressedGenome expressed =
      expressGenome(setup.method, setup.pattern, nominal, setup.params, request.genes);
  const RobotModel& model = expressed.robot(nominal);
  TrajectoryRecorder trajectory(model, paths.rateHz);
  std::function<void(const WalkSample&)> onSample;
  if (!paths.trajectory.empty() || !paths.jointTrajectory.empty())
    onSample = [&](const WalkSample& s) { trajectory.record(s); };
  GaitExport out{recordReplay(request, onSample), 0};
  if (!paths.genome.empty())
    writeFileAtomically(paths.genome,
                        genomeToJsonText(model.name(), setup.method, setup.pattern,
                                         genomeLayout(setup.method, setup.pattern, model, setup.params),
                                         expressed.gaitGenes));
  if (!paths.trajectory.empty()) trajectory.save(paths.trajectory);
  if (!paths.jointTrajectory.empty())
    writeFileAtomically(paths.jointTrajectory, jointTrajectoryJsonText(model, trajectory, paths.rateHz));
  out.trajectoryRows = trajectory.rows();
  return out;
}

}  // namespace leggen

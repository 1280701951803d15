#include "leggen/replay/gait_export.h"

#include "leggen/control/genome_file.h"
#include "leggen/export/joint_trajectory.h"
#include "leggen/io/atomic_file.h"
#include "leggen/io/trajectory.h"
#include "leggen/robot/robot_model.h"

namespace leggen {

GaitExport exportGait(const ReplayRequest& request, const GaitExportPaths& paths) {
  const WalkSetup& setup = request.setup;
  const RobotModel model = buildRobotModel(setup.robot, setup.robotSource);
  TrajectoryRecorder trajectory(model, paths.rateHz);
  std::function<void(const WalkSample&)> onSample;
  if (!paths.trajectory.empty() || !paths.jointTrajectory.empty())
    onSample = [&](const WalkSample& s) { trajectory.record(s); };
  GaitExport out{recordReplay(request, onSample), 0};
  if (!paths.genome.empty())
    writeFileAtomically(
        paths.genome,
        genomeToJsonText(model.name(), setup.method, setup.pattern,
                         genomeLayout(setup.method, setup.pattern, model, setup.params), request.genes));
  if (!paths.trajectory.empty()) trajectory.save(paths.trajectory);
  if (!paths.jointTrajectory.empty())
    writeFileAtomically(paths.jointTrajectory, jointTrajectoryJsonText(model, trajectory, paths.rateHz));
  out.trajectoryRows = trajectory.rows();
  return out;
}

}  // namespace leggen

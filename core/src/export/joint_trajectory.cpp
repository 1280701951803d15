#include "leggen/export/joint_trajectory.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "leggen/common/version.h"
#include "leggen/export/robot_tree.h"

namespace leggen {

std::string jointTrajectoryJsonText(const RobotModel& model, const TrajectoryRecorder& recorded,
                                    double rateHz) {
  nlohmann::ordered_json out;
  out["schema"] = "leggen.joint_trajectory/1";
  out["robot"] = model.name();
  out["written_by"] = std::string("LegGen Workbench ") + versionString();
  out["rate_hz"] = rateHz > 0.0 ? nlohmann::ordered_json(rateHz) : nlohmann::ordered_json(nullptr);
  out["joint_names"] = exportJointNames(model);
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  const std::size_t rows = recorded.rows();
  for (std::size_t r = 0; r < rows; ++r) {
    const double t = recorded.time(r);
    const std::size_t before = r > 0 ? r - 1 : r, after = r + 1 < rows ? r + 1 : r;
    const double span = recorded.time(after) - recorded.time(before);
    std::vector<double> positions, velocities;
    for (std::size_t j = 0; j < recorded.joints(r).size(); ++j) {
      positions.push_back(recorded.joints(r)[j]);
      velocities.push_back(span > 0.0 ? (recorded.joints(after)[j] - recorded.joints(before)[j]) / span
                                      : 0.0);
    }
    // ROS's Duration: whole seconds and nanoseconds, the time rounded to the nearest nanosecond.
    const long long nanoseconds = std::llround(t * 1e9);
    points.push_back(
        {{"time_s", t},
         {"time_from_start", {{"sec", nanoseconds / 1000000000}, {"nanosec", nanoseconds % 1000000000}}},
         {"positions", positions},
         {"velocities", velocities}});
  }
  // One point a line: the file stays readable at thousands of points.
  out["points"] = nlohmann::ordered_json::array();
  std::string text = out.dump(2);
  const std::string empty = "\"points\": []";
  std::string lines = "\"points\": [";
  for (std::size_t i = 0; i < points.size(); ++i) lines += (i ? ",\n    " : "\n    ") + points[i].dump();
  lines += points.empty() ? "]" : "\n  ]";
  text.replace(text.rfind(empty), empty.size(), lines);
  return text + "\n";
}

}  // namespace leggen

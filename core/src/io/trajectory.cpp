#include "leggen/io/trajectory.h"

#include <charconv>

#include "leggen/io/atomic_file.h"

namespace leggen {

TrajectoryRecorder::TrajectoryRecorder(const RobotModel& model, double rateHz)
    : m_interval(rateHz > 0.0 ? 1.0 / rateHz : 0.0) {
  m_columns = {"time_s",  "body_x_m", "body_y_m",     "body_z_m",     "body_qw",     "body_qx",
               "body_qy", "body_qz",  "gyro_x_rad_s", "gyro_y_rad_s", "gyro_z_rad_s"};
  const char* joints[] = {"hip", "knee", "ankle"};
  for (const LegModel& leg : model.legs())
    for (int j = 0; j < model.jointsPerLeg(); ++j) m_columns.push_back(leg.name + "." + joints[j] + "_rad");
  m_jointCount = m_columns.size() - kJointColumn;
  for (const LegModel& leg : model.legs())
    for (const char* c : {".foot_x_m", ".foot_y_m", ".foot_z_m", ".contact"})
      m_columns.push_back(leg.name + c);
}

void TrajectoryRecorder::record(const WalkSample& s) {
  if (m_interval > 0.0) {
    if (s.time + 1e-9 < m_nextTime) return;
    while (m_nextTime <= s.time + 1e-9) m_nextTime += m_interval;
  }
  std::vector<double> row{s.time,       s.p_WBody[0], s.p_WBody[1], s.p_WBody[2], s.q_WBody[0], s.q_WBody[1],
                          s.q_WBody[2], s.q_WBody[3], s.gyro[0],    s.gyro[1],    s.gyro[2]};
  row.insert(row.end(), s.joints.begin(), s.joints.end());
  for (std::size_t l = 0; l < s.touching.size(); ++l) {
    row.insert(row.end(), s.p_WEndpoint[l].begin(), s.p_WEndpoint[l].end());
    row.push_back(s.touching[l]);
  }
  m_rows.push_back(std::move(row));
}

std::string TrajectoryRecorder::header() const {
  std::string text;
  for (const std::string& c : m_columns) text += (text.empty() ? "" : ",") + c;
  return text;
}

std::string TrajectoryRecorder::toCsv() const {
  std::string text = header() + "\n";
  char buffer[32];
  for (const std::vector<double>& row : m_rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) text += ',';
      // Shortest text that reads back to the same double.
      const auto r = std::to_chars(buffer, buffer + sizeof buffer, row[i]);
      text.append(buffer, r.ptr);
    }
    text += '\n';
  }
  return text;
}

void TrajectoryRecorder::save(const std::string& path) const { writeFileAtomically(path, toCsv()); }

}  // namespace leggen

// A walk's trajectory as a table: one row per sensor sample, written as CSV (pandas- and
// spreadsheet-friendly: a header row, comma-separated, '.' decimals, SI units in column names).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "leggen/robot/robot_model.h"
#include "leggen/sim/walk.h"

namespace leggen {

/// Collects WalkSamples at a chosen rate and writes them as CSV. Columns: time_s; body_x_m,
/// body_y_m, body_z_m; body_qw, body_qx, body_qy, body_qz; gyro_x_rad_s ...; then per leg
/// <leg>.hip_rad, <leg>.knee_rad[, <leg>.ankle_rad]; then per leg <leg>.foot_x_m, <leg>.foot_y_m,
/// <leg>.foot_z_m and <leg>.contact (1 when the endpoint touches the ground).
class TrajectoryRecorder {
 public:
  /// `rateHz` <= 0 keeps every sample; otherwise a sample is kept when its time reaches the next
  /// multiple of 1 / rateHz.
  TrajectoryRecorder(const RobotModel& model, double rateHz);

  /// A callback for WalkOptions::onSample that records into this recorder.
  void record(const WalkSample& sample);
  std::size_t rows() const { return m_rows.size(); }
  /// Row `row`'s time, s, and its joint angles, rad, leg-major (hip, knee[, ankle]).
  double time(std::size_t row) const { return m_rows[row][0]; }
  std::span<const double> joints(std::size_t row) const {
    return std::span<const double>(m_rows[row]).subspan(kJointColumn, m_jointCount);
  }

  std::string header() const;
  std::string toCsv() const;
  /// Writes the CSV atomically. @throws InputError when the file cannot be written.
  void save(const std::string& path) const;

 private:
  static constexpr std::size_t kJointColumn = 11;  // after time, body pose and gyroscope
  std::size_t m_jointCount = 0;
  std::vector<std::string> m_columns;
  std::vector<std::vector<double>> m_rows;
  double m_interval;
  double m_nextTime = 0.0;
};

}  // namespace leggen

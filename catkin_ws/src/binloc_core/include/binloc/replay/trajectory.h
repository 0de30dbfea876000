#pragma once
// The head's trajectory in the world: timed poses, interpolated between samples.
// File form (design.md section 6): TRAJ.csv with header `t,x,y,yaw`, t in seconds from the first
// audio sample, the head pose in the world frame (m, m, rad), any rate >= 20 Hz.
#include <cstddef>
#include <string>
#include <vector>

#include "binloc/common/pose2.h"

namespace binloc {

class Trajectory {
 public:
  /// Appends a pose; throws std::invalid_argument unless t is later than the last sample's
  /// time and every value is finite.
  void append(double t, const Pose2& head_in_world);

  bool empty() const { return times_.empty(); }
  size_t size() const { return times_.size(); }
  double startTime() const { return times_.front(); }
  double endTime() const { return times_.back(); }
  bool covers(double t) const { return !empty() && t >= startTime() && t <= endTime(); }
  /// Sample i as appended (its yaw unwrapped along the samples).
  double time(size_t i) const { return times_[i]; }
  const Pose2& pose(size_t i) const { return poses_[i]; }
  /// Longest interval between consecutive samples, s (0 for fewer than two samples), and the
  /// time it starts at.
  double maxGap(double* gap_start = nullptr) const;

  /// Pose at time t (throws std::out_of_range outside [startTime, endTime]): x, y and the yaw
  /// interpolated linearly, the yaw unwrapped (a turn through +-pi interpolates the short way,
  /// assuming less than half a turn between samples).
  Pose2 at(double t) const;

 private:
  std::vector<double> times_;
  std::vector<Pose2> poses_;  // yaw unwrapped along the samples
};

/// Reads TRAJ.csv. Throws std::runtime_error "PATH: ..." (with the line number) when the file
/// is missing, the header is not exactly `t,x,y,yaw`, a row does not hold four numbers, or the
/// times are not strictly increasing.
Trajectory readTrajectoryCsv(const std::string& path);
/// Writes TRAJ.csv losslessly (17 significant digits: readTrajectoryCsv gives back the same
/// samples). Throws std::runtime_error "PATH: ..." when it cannot be written.
void writeTrajectoryCsv(const std::string& path, const Trajectory& trajectory);

/// Checks that the trajectory can drive the filter steps at `first_step` .. `last_step` seconds:
/// samples at least every 1 / min_rate_hz seconds (5% allowance for time-stamp jitter) and a
/// time span covering those steps. Empty when fine, else a one-line reason.
std::string checkTrajectory(const Trajectory& trajectory, double first_step, double last_step,
                            double min_rate_hz = 20.0);

}  // namespace binloc

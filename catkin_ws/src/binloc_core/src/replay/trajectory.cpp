#include "binloc/replay/trajectory.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "binloc/rt/angles.h"

namespace binloc {

void Trajectory::append(double t, const Pose2& pose) {
  if (!std::isfinite(t) || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw))
    throw std::invalid_argument("trajectory sample is not finite");
  if (!times_.empty() && !(t > times_.back())) {
    std::ostringstream e;
    e << "trajectory times must increase: t = " << t << " s after t = " << times_.back() << " s";
    throw std::invalid_argument(e.str());
  }
  Pose2 p = pose;
  if (!poses_.empty()) p.yaw = poses_.back().yaw + angleDiff(pose.yaw, poses_.back().yaw);
  times_.push_back(t);
  poses_.push_back(p);
}

double Trajectory::maxGap(double* gap_start) const {
  double gap = 0.0;
  for (size_t i = 1; i < times_.size(); ++i)
    if (times_[i] - times_[i - 1] > gap) {
      gap = times_[i] - times_[i - 1];
      if (gap_start) *gap_start = times_[i - 1];
    }
  return gap;
}

Pose2 Trajectory::at(double t) const {
  if (!covers(t)) {
    std::ostringstream e;
    e << "trajectory has no pose at t = " << t << " s";
    throw std::out_of_range(e.str());
  }
  const size_t hi = std::max<size_t>(1, std::lower_bound(times_.begin(), times_.end(), t) - times_.begin());
  if (times_.size() == 1) return poses_[0];
  const size_t lo = hi - 1;
  return interpolatePose(poses_[lo], poses_[hi], (t - times_[lo]) / (times_[hi] - times_[lo]));
}

Trajectory readTrajectoryCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open trajectory file");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty trajectory file");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "t,x,y,yaw")
    throw std::runtime_error(path + ": header must be exactly 't,x,y,yaw', found '" + line + "'");
  Trajectory trajectory;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream row(line);
    double v[4];
    char comma[3];
    const bool ok = (row >> v[0] >> comma[0] >> v[1] >> comma[1] >> v[2] >> comma[2] >> v[3]) && comma[0] == ',' &&
                    comma[1] == ',' && comma[2] == ',' && (row >> std::ws).eof();
    if (!ok)
      throw std::runtime_error(path + " line " + std::to_string(number) + ": expected four numbers t,x,y,yaw, found '" +
                               line + "'");
    try {
      trajectory.append(v[0], Pose2{v[1], v[2], v[3]});
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + " line " + std::to_string(number) + ": " + e.what() +
                               " (the file must be sorted by t)");
    }
  }
  if (trajectory.empty()) throw std::runtime_error(path + ": no trajectory samples");
  return trajectory;
}

void writeTrajectoryCsv(const std::string& path, const Trajectory& trajectory) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot create trajectory file");
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "t,x,y,yaw\n";
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const Pose2& p = trajectory.pose(i);
    out << trajectory.time(i) << ',' << p.x << ',' << p.y << ',' << p.yaw << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

std::string checkTrajectory(const Trajectory& trajectory, double first_step, double last_step, double min_rate_hz) {
  std::ostringstream e;
  if (trajectory.empty()) return "the trajectory is empty";
  double gap_start = 0.0;
  const double gap = trajectory.maxGap(&gap_start);
  if (gap > 1.05 / min_rate_hz) {
    e << "trajectory too sparse: " << gap << " s without a pose after t = " << gap_start
      << " s; need a rate of at least " << min_rate_hz << " Hz";
    return e.str();
  }
  if (trajectory.startTime() > first_step) {
    e << "trajectory starts at t = " << trajectory.startTime() << " s, after the first filter step at " << first_step
      << " s; it must start at the first audio sample (t = 0)";
    return e.str();
  }
  if (trajectory.endTime() < last_step) {
    e << "trajectory shorter than the audio: it ends at t = " << trajectory.endTime()
      << " s, the last filter step is at " << last_step << " s";
    return e.str();
  }
  return "";
}

}  // namespace binloc

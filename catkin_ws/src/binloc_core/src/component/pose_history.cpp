#include "binloc/component/pose_history.h"

namespace binloc {
namespace component {

PoseHistory::PoseHistory(std::size_t capacity) : samples_(capacity) {}

void PoseHistory::push(const StampedPose& sample) {
  if (count_ > 0 && sample.stamp <= get(count_ - 1).stamp) return;
  samples_[head_] = sample;
  head_ = (head_ + 1) % samples_.size();
  if (count_ < samples_.size()) ++count_;
}

bool PoseHistory::at(double t, double tolerance, Pose2* pose) const {
  if (count_ == 0) return false;
  const StampedPose& first = get(0);
  const StampedPose& last = get(count_ - 1);
  if (t <= first.stamp) {
    if (first.stamp - t > tolerance) return false;
    *pose = first.pose;
    return true;
  }
  if (t >= last.stamp) {
    if (t - last.stamp > tolerance) return false;
    *pose = last.pose;
    return true;
  }
  // Binary search for the pair around t (history is in time order).
  std::size_t lo = 0, hi = count_ - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (get(mid).stamp <= t ? lo : hi) = mid;
  }
  const StampedPose& a = get(lo);
  const StampedPose& b = get(hi);
  *pose = interpolatePose(a.pose, b.pose, (t - a.stamp) / (b.stamp - a.stamp));
  return true;
}

}  // namespace component
}  // namespace binloc

#pragma once
// The head-pose in port: stamped odom -> head poses (looked up from tf on the non-real-time
// side at the audio timestamps) and their interpolation at a window's time.
#include <cstddef>
#include <vector>

#include "binloc/common/pose2.h"

namespace binloc {
namespace component {

struct StampedPose {
  double stamp = 0.0;  // s
  Pose2 pose;          // head in odom
};

class PoseHistory {
 public:
  explicit PoseHistory(std::size_t capacity);

  /// Appends a pose; poses older than the newest are ignored (tf answers in time order).
  void push(const StampedPose& sample);
  void clear() { count_ = 0; }

  /// The pose at time t: interpolated between the two poses around t, or the nearest end pose
  /// when t lies outside the history by at most `tolerance` seconds. False when unknown.
  bool at(double t, double tolerance, Pose2* pose) const;
  std::size_t size() const { return count_; }

 private:
  const StampedPose& get(std::size_t i) const {
    return samples_[(head_ + samples_.size() - count_ + i) % samples_.size()];
  }
  std::vector<StampedPose> samples_;
  std::size_t head_ = 0, count_ = 0;  // next write position, number kept
};

}  // namespace component
}  // namespace binloc

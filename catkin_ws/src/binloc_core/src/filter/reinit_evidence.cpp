#include "binloc/filter/reinit_evidence.h"

#include <cmath>

#include "binloc/rt/angles.h"

namespace binloc {

ReinitEvidence::ReinitEvidence(int required, double window_s, double tolerance, double nominal_range)
    : required_(required), window_s_(window_s), tolerance_(tolerance), nominal_range_(nominal_range) {}

void ReinitEvidence::forgetOld() {
  int first = 0;
  while (first < count_ && !(detections_[first].age <= window_s_)) ++first;  // NaN ages go too
  if (first == 0) return;
  for (int i = first; i < count_; ++i) detections_[i - first] = detections_[i];
  count_ -= first;
}

void ReinitEvidence::predict(const Pose2& head_motion, double dt) {
  for (int i = 0; i < count_; ++i) {
    detections_[i].point = applyHeadMotion(head_motion, detections_[i].point);
    detections_[i].age += dt;
  }
  forgetOld();
}

bool ReinitEvidence::add(const LikelihoodMixture& outlier) {
  if (outlier.empty()) return false;
  const double bearing = outlier.components[0].mean;
  if (count_ == kCapacity) {  // the oldest goes
    for (int i = 1; i < count_; ++i) detections_[i - 1] = detections_[i];
    --count_;
  }
  detections_[count_++] = {nominal_range_ * Eigen::Vector2d(std::cos(bearing), std::sin(bearing)), 0.0};
  int agreeing = 0;
  for (int i = 0; i < count_; ++i) {
    const double b = std::atan2(detections_[i].point.y(), detections_[i].point.x());
    const double off = std::min(std::abs(angleDiff(b, bearing)), std::abs(angleDiff(frontBackMirror(b), bearing)));
    agreeing += off <= tolerance_;
  }
  if (agreeing < required_) return false;
  clear();
  return true;
}

}  // namespace binloc

#pragma once
// The evidence that a re-initialisation of the GMsrUKF needs (issue 18): a source that is really
// there, somewhere no hypothesis explains, is heard again and again from one direction; noise
// false alarms, reflections and a silent source's leftovers are scattered. So the filter starts
// over only when `required` outlier windows within `window_s` seconds agree on a bearing (within
// `tolerance`, front/back mirrors counted as agreeing: the interaural cues do not tell them apart),
// not after any run of outliers.
// Each outlier window's strongest peak is kept as a point at a nominal range along its bearing, in
// the head frame of the window, and moved by every head motion the filter predicts, so that
// detections heard while the head turns or travels are compared in one frame (exactly for a
// rotation; for a translation the nominal range costs a little bearing error, which the
// tolerance absorbs). Fixed capacity: no allocation.
#include <array>

#include "binloc/common/pose2.h"
#include "binloc/filter/likelihood_mixture.h"

namespace binloc {

class ReinitEvidence {
 public:
  static constexpr int kCapacity = 32;  ///< detections kept; FilterParams::reinit_after_outliers <= this

  ReinitEvidence(int required, double window_s, double tolerance, double nominal_range);

  /// Forgets every detection (an assimilated window: the current hypotheses explain the source).
  void clear() { count_ = 0; }
  /// Moves the detections by the head displacement (in the previous head frame) and ages them.
  void predict(const Pose2& head_motion, double dt);
  /// Adds an outlier window's strongest peak (the first component: the mixture is sorted by
  /// mass); returns true when it completes the evidence: `required` detections within the window
  /// that agree with it, itself included. The evidence is then cleared.
  bool add(const LikelihoodMixture& outlier);
  /// Detections kept (within the window), for tests.
  int size() const { return count_; }

 private:
  struct Detection {
    Eigen::Vector2d point;  // nominal-range point along the peak's bearing, current head frame
    double age = 0.0;       // s since it was heard
  };
  void forgetOld();

  int required_;
  double window_s_, tolerance_, nominal_range_;
  std::array<Detection, kCapacity> detections_{};  // oldest first
  int count_ = 0;
};

}  // namespace binloc

#pragma once
// A pipeline whose maths is scripted, so that the component's logic (codels, exceptions, the
// head poses it passes on) is tested exactly and fast. Its calls are recorded in a Script.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "binloc/component/pipeline.h"

namespace binloc {
namespace component {

struct Script {
  double entropy_start = 3.0, entropy_step = 0.1;  // entropy of filter step k: start - step k
  std::vector<Pose2> heads;                        // head poses the filter was given
  std::vector<double> times;                       // and their window times
  std::vector<int> nan_posterior_at;               // filter steps (1-based) whose entropy is NaN
  // A second track (id 2) when > 0: initialised from this filter step on (1-based), its entropy
  // that of the first plus second_track_lag.
  int second_track_from = 0;
  double second_track_lag = 0.0;
  int estimates = 0, filter_resets = 0, control_resets = 0, controls = 0;
  std::string strategy;
  JointArray last_joints;        // the joint state the last control step was given
  double last_neck_angle = 0.0;  // its neck_joint's position
};

/// A joint state of the default head: `neck_joint` at q.
inline JointArray neckJoint(double q) {
  JointArray a;
  a.add("neck_joint", q);
  return a;
}

class ScriptedPipeline : public Pipeline {
 public:
  static constexpr double kRate = 1000.0;
  static constexpr std::size_t kWindow = 50;  // 50 ms
  explicit ScriptedPipeline(Script& script) : s_(script) {}

  double sampleRate() const override { return kRate; }
  std::size_t windowFrames() const override { return kWindow; }
  std::vector<std::string> strategies() const override { return {"static", "rotation", "info_gradient"}; }

  void estimate(const float* interleaved, LikelihoodPort* out) override {
    ++s_.estimates;
    out->count = 3;
    out->azimuth[0] = -1.0, out->azimuth[1] = 0.0, out->azimuth[2] = 1.0;
    out->log_likelihood[0] = -1.0, out->log_likelihood[1] = 0.0, out->log_likelihood[2] = -1.0;
    out->best_azimuth = interleaved[0];  // lets a test see which samples were analysed
    // As stage 1: a window holding a non-finite sample, or only zeros, is not analysed.
    bool finite = true, silent = true;
    for (std::size_t i = 0; i < 2 * kWindow; ++i) {
      finite = finite && std::isfinite(interleaved[i]);
      silent = silent && interleaved[i] == 0.0f;
    }
    out->valid = finite && !silent;
    out->refusal = !finite ? WindowRefusal::kNonFinite : silent ? WindowRefusal::kSilent : WindowRefusal::kNone;
    out->active = out->valid;
  }
  void filter(double t, const Pose2& head_in_odom, PosteriorPort* out) override {
    s_.heads.push_back(head_in_odom);
    s_.times.push_back(t);
    out->track_count = 1;
    TrackValue& track = out->tracks[0];
    track.id = kSingleTrackId;
    track.initialised = true;
    track.entropy = s_.entropy_start - s_.entropy_step * static_cast<double>(s_.heads.size());
    track.count = 1;
    track.hypotheses[0].weight = 1.0;
    track.mean[0] = 1.0;
    track.mean[1] = 0.0;
    // A scripted numerical blow-up at the filter steps listed.
    for (int k : s_.nan_posterior_at)
      if (k == static_cast<int>(s_.heads.size())) track.entropy = std::numeric_limits<double>::quiet_NaN();
    if (s_.second_track_from > 0) {
      out->track_count = 2;
      TrackValue& second = out->tracks[1];
      second = track;
      second.id = kSingleTrackId + 1;
      second.initialised = static_cast<int>(s_.heads.size()) >= s_.second_track_from;
      second.entropy = second.initialised ? track.entropy + s_.second_track_lag : 0.0;
    }
  }
  void resetFilter() override { ++s_.filter_resets; }
  void selectStrategy(const char* name) override { s_.strategy = name; }
  void control(const JointArray& joints, CommandPort* out) override {
    ++s_.controls;
    s_.last_joints = joints;
    const int neck = joints.find("neck_joint");
    s_.last_neck_angle = neck >= 0 ? joints.position[neck] : 0.0;
    out->base_vx = 0.1;
    out->base_vy = 0.0;
    out->base_wz = 0.0;
    out->joints = JointArray{};
    out->joints.add("neck_joint", 0.0, 0.2);
  }
  void resetControl() override { ++s_.control_resets; }

 private:
  Script& s_;
};

}  // namespace component
}  // namespace binloc

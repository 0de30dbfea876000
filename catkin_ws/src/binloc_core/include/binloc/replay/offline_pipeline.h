#pragma once
// Stage 1 and stage 2 offline: a stream of binaural audio and of head poses in the world in,
// one moment-matched posterior per analysis window out. binloc_replay feeds it a WAV file and
// a trajectory CSV; a bag reader can feed it audio messages and tf samples the same way.
//
// Timing: audio sample 0 is t = 0. Window k holds frames [k W, (k + 1) W) (W = window_s at the
// HRTF rate, consecutive windows), and its filter step is at the window's centre, where the
// head pose is interpolated and handed to the robot's chain of stages (binloc/pipeline/
// stage_chain.h says when it predicts and updates).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "binloc/common/gaussian_mixture.h"
#include "binloc/control/controller_params.h"
#include "binloc/filter/filter_params.h"
#include "binloc/filter/gm_sr_ukf.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/io/pipeline_params.h"
#include "binloc/likelihood/params.h"
#include "binloc/pipeline/stage_chain.h"
#include "binloc/replay/trajectory.h"

namespace binloc {

/// One filter step.
struct EstimateRow {
  double t = 0.0;            ///< the window's centre, s from the first audio sample
  bool active = false;       ///< stage 1 heard the source in this window
  bool initialised = false;  ///< false: no estimate yet (the fields below are meaningless)
  Gaussian2 head;            ///< moment-matched posterior of the source in the head frame
  double entropy = 0.0;      ///< of `head`, nats
  int hypotheses = 0;
  Eigen::Vector2d world = Eigen::Vector2d::Zero();  ///< head.mean in the world frame
};

class OfflinePipeline {
 public:
  /// The audio must be at hrtf.sampleRate(). Throws std::invalid_argument on bad parameters.
  OfflinePipeline(const HrtfSet& hrtf, const PipelineParams& params);

  /// Head pose in the world at time t (s); times must increase.
  void addPose(double t, const Pose2& head_in_world);
  /// Appends interleaved stereo frames (left first) to the audio stream.
  void addAudio(const float* interleaved_stereo, size_t frames);
  /// Runs every filter step whose window is complete and whose pose the poses so far cover,
  /// appending one row each to `rows`; returns how many.
  size_t process(std::vector<EstimateRow>* rows);

  double stepPeriod() const { return chain_.windowPeriod(); }
  size_t windowFrames() const { return chain_.windowFrames(); }
  /// Time of the filter step of window k.
  double stepTime(size_t k) const { return (static_cast<double>(k) + 0.5) * stepPeriod(); }
  /// Complete windows waiting for a pose.
  size_t pendingWindows() const;
  const GmSrUkf& filter() const { return chain_.filter(); }
  /// Windows processed so far, and those of them stage 1 refused.
  size_t windows() const { return chain_.windows(); }
  const RefusedWindows& refusedWindows() const { return chain_.refusedWindows(); }

 private:
  StageChain chain_;
  Trajectory trajectory_;
  std::vector<float> audio_;  // not yet processed, interleaved stereo
  size_t audio_offset_ = 0;   // first unprocessed sample in audio_
};

/// EST.csv (design.md section 6): the exact header line (without newline), and one row with
/// empty fields before initialisation (t with 10 significant digits, the rest at the stream's
/// precision).
extern const char* const kEstimateCsvHeader;
void writeEstimateRow(std::ostream& out, const EstimateRow& row);

}  // namespace binloc

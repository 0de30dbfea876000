#include "binloc/replay/offline_pipeline.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>

namespace binloc {

const char* const kEstimateCsvHeader = "t,x_head,y_head,cov_xx,cov_xy,cov_yy,entropy,hypotheses,x_world,y_world";

OfflinePipeline::OfflinePipeline(const HrtfSet& hrtf, const PipelineParams& params)
    : estimator_(hrtf, hrtf.sampleRate(), params.likelihood),
      filter_(params.filter),
      step_period_(static_cast<double>(estimator_.windowFrames()) / hrtf.sampleRate()) {}

void OfflinePipeline::addPose(double t, const Pose2& head_in_world) { trajectory_.append(t, head_in_world); }

void OfflinePipeline::addAudio(const float* interleaved_stereo, size_t frames) {
  // Drop what is processed before growing, so that a long stream keeps a short buffer.
  if (audio_offset_ > 0 && audio_offset_ >= audio_.size() / 2) {
    audio_.erase(audio_.begin(), audio_.begin() + static_cast<std::ptrdiff_t>(audio_offset_));
    audio_offset_ = 0;
  }
  audio_.insert(audio_.end(), interleaved_stereo, interleaved_stereo + 2 * frames);
}

size_t OfflinePipeline::pendingWindows() const { return (audio_.size() - audio_offset_) / (2 * windowFrames()); }

size_t OfflinePipeline::process(std::vector<EstimateRow>& rows) {
  size_t done = 0;
  const size_t w = windowFrames();
  while (audio_.size() - audio_offset_ >= 2 * w) {
    const double t = stepTime(next_window_);
    if (!trajectory_.covers(t)) break;  // wait for the pose
    const Pose2 pose = trajectory_.at(t);
    const float* window = audio_.data() + audio_offset_;
    const WindowResult& result = estimator_.process(window, w);
    if (!result.valid) {  // rare: telling why costs one pass over the refused window only
      const bool finite = std::all_of(window, window + 2 * w, [](float x) { return std::isfinite(x); });
      ++(finite ? refused_.silent : refused_.nonfinite);
    }
    audio_offset_ += 2 * w;

    if (next_window_ > 0) filter_.predict(Pose2::between(previous_pose_, pose), step_period_);
    if (result.active) filter_.update(approximateLikelihood(result.azimuth, result.log_likelihood, filter_.params().likelihood));
    previous_pose_ = pose;
    ++next_window_;

    EstimateRow row;
    row.t = t;
    row.active = result.active;
    row.initialised = filter_.initialised();
    if (row.initialised) {
      row.head = filter_.momentMatched();
      row.entropy = filter_.entropy();
      row.hypotheses = static_cast<int>(filter_.hypotheses().size());
      row.world = pose.transform(row.head.mean);
    }
    rows.push_back(row);
    ++done;
  }
  return done;
}

void writeEstimateRow(std::ostream& out, const EstimateRow& row) {
  // The time to 0.1 us (step times are multiples of 25 ms: no binary-fraction tails), the
  // values at the stream's precision.
  const std::streamsize precision = out.precision(10);
  out << row.t;
  out.precision(precision);
  if (row.initialised)
    out << ',' << row.head.mean.x() << ',' << row.head.mean.y() << ',' << row.head.cov(0, 0) << ',' << row.head.cov(0, 1)
        << ',' << row.head.cov(1, 1) << ',' << row.entropy << ',' << row.hypotheses << ',' << row.world.x() << ','
        << row.world.y();
  else
    out << ",,,,,,,,,";
  out << '\n';
}

}  // namespace binloc

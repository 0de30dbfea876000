#include "binloc/replay/offline_pipeline.h"

#include <ostream>
#include <stdexcept>

namespace binloc {

const char* const kEstimateCsvHeader = "t,x_head,y_head,cov_xx,cov_xy,cov_yy,entropy,hypotheses,x_world,y_world";

OfflinePipeline::OfflinePipeline(const HrtfSet& hrtf, const PipelineParams& params)
    : chain_(hrtf, params.likelihood, params.filter) {}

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

size_t OfflinePipeline::process(std::vector<EstimateRow>* rows) {
  size_t done = 0;
  const size_t w = windowFrames();
  while (audio_.size() - audio_offset_ >= 2 * w) {
    const double t = stepTime(chain_.windows());
    if (!trajectory_.covers(t)) break;  // wait for the pose
    const Pose2 pose = trajectory_.at(t);
    const WindowResult& result = chain_.step(audio_.data() + audio_offset_, t, pose);
    audio_offset_ += 2 * w;

    EstimateRow row;
    row.t = t;
    row.active = result.active;
    row.initialised = chain_.initialised();
    if (row.initialised) {
      row.head = chain_.estimate();
      row.entropy = chain_.entropy();
      row.hypotheses = static_cast<int>(chain_.hypotheses().size());
      row.world = pose.transform(row.head.mean);
    }
    rows->push_back(row);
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
    out << ',' << row.head.mean.x() << ',' << row.head.mean.y() << ',' << row.head.cov(0, 0) << ','
        << row.head.cov(0, 1) << ',' << row.head.cov(1, 1) << ',' << row.entropy << ',' << row.hypotheses << ','
        << row.world.x() << ',' << row.world.y();
  else
    out << ",,,,,,,,,";
  out << '\n';
}

}  // namespace binloc

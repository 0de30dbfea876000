#include "binloc/component/audio_input.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>

#include "binloc/likelihood/clipping.h"

namespace binloc {
namespace component {

AudioAccumulator::AudioAccumulator(double sample_rate, std::size_t window_frames)
    : sample_rate_(sample_rate),
      window_frames_(window_frames),
      history_(2 * (window_frames + AudioChunk::kMaxFrames)),
      capacity_frames_(window_frames + AudioChunk::kMaxFrames) {}

void AudioAccumulator::clear() {
  streaming_ = false;
  start_index_ = end_index_ = taken_end_index_ = 0;
}

bool AudioAccumulator::ingest(const AudioChunk& chunk, Exception& gap) {
  last_arrival_ns_ = chunk.arrival_ns;
  bool contiguous = true;
  if (streaming_) {
    if (chunk.first_sample_index != end_index_) {
      contiguous = false;
      if (chunk.first_sample_index > end_index_) {
        gap.raise(ExceptionCode::kAudioGap, "%" PRIu64 " samples lost before sample index %" PRIu64,
                  chunk.first_sample_index - end_index_, chunk.first_sample_index);
      } else {
        gap.raise(ExceptionCode::kAudioGap,
                  "first_sample_index went back from %" PRIu64 " to %" PRIu64 " (capture restarted?)", end_index_,
                  chunk.first_sample_index);
      }
    } else if (chunk.xrun_count > xruns_) {
      contiguous = false;
      gap.raise(ExceptionCode::kAudioGap, "device xrun count rose from %u to %u at sample index %" PRIu64, xruns_,
                chunk.xrun_count, chunk.first_sample_index);
    }
  }
  if (!contiguous) {
    ++gaps_;
    streaming_ = false;
  }
  if (!streaming_) {
    streaming_ = true;
    start_index_ = taken_end_index_ = end_index_ = chunk.first_sample_index;
  }
  xruns_ = chunk.xrun_count;
  ref_stamp_ = chunk.stamp;
  ref_index_ = chunk.first_sample_index;

  const std::size_t frames = std::min<std::size_t>(chunk.frames, AudioChunk::kMaxFrames);
  std::uint64_t nonfinite = 0, clipped = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    const std::size_t slot = static_cast<std::size_t>((end_index_ + f) % capacity_frames_);
    const float left = chunk.samples[2 * f], right = chunk.samples[2 * f + 1];
    history_[2 * slot] = left;
    history_[2 * slot + 1] = right;
    clipped += (isClipped(left) ? 1u : 0u) + (isClipped(right) ? 1u : 0u);
    const int bad = (std::isfinite(left) ? 0 : 1) + (std::isfinite(right) ? 0 : 1);
    nonfinite += static_cast<std::uint64_t>(bad);
  }
  if (nonfinite > 0) {
    ++nonfinite_chunks_;
    nonfinite_samples_ += nonfinite;
  }
  if (clipped > 0) {
    ++clipped_chunks_;
    clipped_samples_ += clipped;
  }
  end_index_ += frames;
  start_index_ = std::max(start_index_, end_index_ > capacity_frames_ ? end_index_ - capacity_frames_ : 0);
  return contiguous;
}

bool AudioAccumulator::windowReady() const {
  return streaming_ && end_index_ > taken_end_index_ && end_index_ - start_index_ >= window_frames_;
}

double AudioAccumulator::takeWindow(float* out) {
  const std::uint64_t first = end_index_ - window_frames_;
  for (std::size_t f = 0; f < window_frames_; ++f) {
    const std::size_t slot = static_cast<std::size_t>((first + f) % capacity_frames_);
    out[2 * f] = history_[2 * slot];
    out[2 * f + 1] = history_[2 * slot + 1];
  }
  taken_end_index_ = end_index_;
  const double centre = static_cast<double>(first) + 0.5 * static_cast<double>(window_frames_);
  return ref_stamp_ + (centre - static_cast<double>(ref_index_)) / sample_rate_;
}

}  // namespace component
}  // namespace binloc

#pragma once
// The audio in port of the component: fixed-size chunk slots handed from the ROS callback to
// the periodic path, and the accumulator that turns the chunk stream into analysis windows
// while checking its continuity (a jump of first_sample_index or a rise of the xrun count is
// a lost-samples event, e_audio_gap) and its numbers (NaN or Inf samples are counted, kept
// as they are, and mark the windows holding them, which stage 1 then refuses to analyse;
// clipped samples are counted too, and stage 1 refuses a window with too many of them).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "binloc/component/exception.h"

namespace binloc {
namespace component {

/// One chunk as the component keeps it: the stereo samples copied once, from the message that
/// the driver nodelet shared without a copy, into a slot allocated up front.
struct AudioChunk {
  static constexpr std::size_t kMaxFrames = 8192;
  double stamp = 0.0;           // s, capture time of the first sample (the message header)
  std::int64_t arrival_ns = 0;  // CLOCK_MONOTONIC when the callback received it
  std::uint64_t first_sample_index = 0;
  std::uint32_t xrun_count = 0;
  std::uint32_t frames = 0;
  float samples[2 * kMaxFrames];  // interleaved left, right
};

class AudioAccumulator {
 public:
  /// Keeps at least `window_frames` of history of a stereo stream at `sample_rate`.
  AudioAccumulator(double sample_rate, std::size_t window_frames);

  /// Appends a chunk. Returns false and fills `gap` when samples were lost before it; the
  /// history is then restarted from this chunk, since a window must be contiguous.
  bool ingest(const AudioChunk& chunk, Exception& gap);
  /// Forgets everything (the next chunk starts a new stream).
  void clear();

  /// True when a complete window of new samples is available that the last takeWindow() has
  /// not returned, i.e. when at least one new sample arrived since and the history is long
  /// enough.
  bool windowReady() const;
  /// Copies the newest window (interleaved, window_frames frames) into `out` and returns the
  /// time of its centre sample (s, on the stamps' clock).
  double takeWindow(float* out);

  std::size_t windowFrames() const { return window_frames_; }
  double sampleRate() const { return sample_rate_; }
  /// CLOCK_MONOTONIC arrival of the newest chunk (0 before the first).
  std::int64_t lastArrivalNs() const { return last_arrival_ns_; }
  std::uint64_t gaps() const { return gaps_; }
  /// Chunks that held at least one NaN or Inf sample, and those samples.
  std::uint64_t nonFiniteChunks() const { return nonfinite_chunks_; }
  std::uint64_t nonFiniteSamples() const { return nonfinite_samples_; }
  /// Chunks that held at least one clipped sample (clipping.h), and those samples.
  std::uint64_t clippedChunks() const { return clipped_chunks_; }
  std::uint64_t clippedSamples() const { return clipped_samples_; }

 private:
  const double sample_rate_;
  const std::size_t window_frames_;
  std::vector<float> history_;  // ring of interleaved frames, capacity_frames_ * 2
  std::size_t capacity_frames_;
  std::uint64_t end_index_ = 0;        // sample index just after the newest frame
  std::uint64_t start_index_ = 0;      // oldest frame kept (since the stream (re)started)
  std::uint64_t taken_end_index_ = 0;  // end_index_ at the last takeWindow()
  bool streaming_ = false;
  std::uint32_t xruns_ = 0;
  double ref_stamp_ = 0.0;  // stamp of sample index ref_index_
  std::uint64_t ref_index_ = 0;
  std::int64_t last_arrival_ns_ = 0;
  std::uint64_t gaps_ = 0;
  std::uint64_t nonfinite_chunks_ = 0, nonfinite_samples_ = 0;
  std::uint64_t clipped_chunks_ = 0, clipped_samples_ = 0;
};

}  // namespace component
}  // namespace binloc

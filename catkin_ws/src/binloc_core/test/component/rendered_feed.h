#pragma once
// Feeds a Component with the library's real stages, as the ROS callbacks would: a source fixed
// in odom rendered for a moving KEMAR head (44.1 kHz, 10 ms chunks of 441 frames), five chunks
// and their head poses per 50 ms cycle, then one executive cycle, then the ROS side's port
// reads. A hook may rewrite each chunk's samples before it is handed in (fault injection).
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <memory>
#include <vector>

#include "binloc/component/component.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/render/binaural_renderer.h"
#include "binloc/render/signal_source.h"

namespace binloc {
namespace component {

class RenderedFeed {
 public:
  static constexpr double kRate = 44100.0;
  static constexpr int kChunk = 441;
  using HeadPath = std::function<Pose2(double t)>;  // head in odom at time t
  using Shape = std::function<void(std::uint64_t chunk, float* interleaved, int frames)>;

  RenderedFeed(const HrtfSet& hrtf, const Eigen::Vector2d& source, HeadPath head, std::uint64_t seed = 3)
      : source_(source),
        head_(std::move(head)),
        renderer_(hrtf, kRate, std::make_unique<BandNoiseSource>(kRate, 1000.0, 1000.0, seed)),
        samples_(2 * kChunk) {}

  /// One 50 ms cycle of `component` (released at the returned grid), with `shape` applied to
  /// each chunk if given.
  void cycle(Component& component, const Shape& shape = nullptr) {
    for (int c = 0; c < 5; ++c) {
      const double t0 = static_cast<double>(index_) / kRate, t1 = t0 + kChunk / kRate;
      renderer_.render(head_(t0).inverseTransform(source_), head_(t1).inverseTransform(source_), samples_.data(),
                       kChunk);
      if (shape) shape(index_ / kChunk, samples_.data(), kChunk);
      AudioChunk* slot = component.beginAudio();
      ASSERT_NE(slot, nullptr);
      slot->stamp = t0;
      slot->arrival_ns = rt::monotonicNowNs();
      slot->first_sample_index = index_;
      slot->xrun_count = 0;
      slot->frames = kChunk;
      std::memcpy(slot->samples, samples_.data(), samples_.size() * sizeof(float));
      component.commitAudio();
      component.pushPose({t0, head_(t0)});
      index_ += kChunk;
    }
    release_ = component.executive().runCycle(release_);
    component.likelihoodPort().fetch();
    component.posteriorPort().fetch();
    component.commandPort().fetch();
    component.statePort().fetch();
    ActivityEvent event;
    while (component.nextEvent(&event)) {
    }
  }

  double time() const { return static_cast<double>(index_) / kRate; }
  const Eigen::Vector2d& source() const { return source_; }

 private:
  Eigen::Vector2d source_;
  HeadPath head_;
  BinauralRenderer renderer_;
  std::vector<float> samples_;
  std::uint64_t index_ = 0;
  std::int64_t release_ = 0;
};

}  // namespace component
}  // namespace binloc

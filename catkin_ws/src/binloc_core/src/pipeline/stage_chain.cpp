#include "binloc/pipeline/stage_chain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace binloc {

StageChain::StageChain(const HrtfSet& hrtf, const LikelihoodParams& likelihood, const FilterParams& filter)
    : estimator_(hrtf, hrtf.sampleRate(), likelihood),
      filter_(filter),
      window_period_(static_cast<double>(estimator_.windowFrames()) / hrtf.sampleRate()) {}

const WindowResult& StageChain::analyse(const float* interleaved_stereo) {
  const size_t frames = estimator_.windowFrames();
  window_ = &estimator_.process(interleaved_stereo, frames);
  ++windows_;
  last_refusal_ = WindowRefusal::kNone;
  if (!window_->valid) {  // rare: telling why costs one pass over the refused window only
    const bool finite =
        std::all_of(interleaved_stereo, interleaved_stereo + 2 * frames, [](float x) { return std::isfinite(x); });
    last_refusal_ = !finite            ? WindowRefusal::kNonFinite
                    : window_->clipped ? WindowRefusal::kClipped
                                       : WindowRefusal::kSilent;
    refused_.count(last_refusal_);
  }
  return *window_;
}

void StageChain::assimilate(double t, const Pose2& head) {
  if (!window_) throw std::logic_error("StageChain::assimilate: no window analysed yet; call analyse() first");
  if (have_previous_ && t > previous_t_) filter_.predict(Pose2::between(previous_head_, head), t - previous_t_);
  have_previous_ = true;
  previous_t_ = t;
  previous_head_ = head;
  if (window_->active) {
    approximateLikelihood(window_->azimuth, window_->log_likelihood, filter_.params().likelihood, &mixture_);
    filter_.update(mixture_);
  } else {
    mixture_.clear();
  }
}

const WindowResult& StageChain::step(const float* interleaved_stereo, double t, const Pose2& head) {
  analyse(interleaved_stereo);
  assimilate(t, head);
  return *window_;
}

void StageChain::reset() {
  filter_.reset();
  have_previous_ = false;
}

}  // namespace binloc

#include "binloc/component/track_port.h"

#include <algorithm>
#include <cmath>

namespace binloc {
namespace component {

void writeTrack(const GmSrUkf& filter, double front_back_resolved_weight, std::array<int, kMaxHypotheses>& order,
                TrackValue* out) {
  const Mixture& h = filter.hypotheses();
  out->initialised = filter.initialised();
  out->count = std::min(h.size(), kMaxHypotheses);
  for (std::size_t i = 0; i < out->count; ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.begin() + out->count, [&h](int a, int b) { return h[a].weight > h[b].weight; });
  for (std::size_t i = 0; i < out->count; ++i) {
    const Hypothesis& src = h[order[i]];
    HypothesisValue& dst = out->hypotheses[i];
    dst.weight = src.weight;
    dst.mean[0] = src.gaussian.mean.x();
    dst.mean[1] = src.gaussian.mean.y();
    dst.cov[0] = src.gaussian.cov(0, 0);
    dst.cov[1] = src.gaussian.cov(0, 1);
    dst.cov[2] = src.gaussian.cov(1, 0);
    dst.cov[3] = src.gaussian.cov(1, 1);
  }
  out->most_probable = 0;  // heaviest first
  if (!out->initialised) {
    std::fill_n(out->mean, 2, 0.0);
    std::fill_n(out->cov, 4, 0.0);
    out->entropy = out->azimuth = out->range = 0.0;
    out->front_back_resolved = false;
    return;
  }
  const Gaussian2 mm = filter.momentMatched();
  out->mean[0] = mm.mean.x();
  out->mean[1] = mm.mean.y();
  out->cov[0] = mm.cov(0, 0);
  out->cov[1] = mm.cov(0, 1);
  out->cov[2] = mm.cov(1, 0);
  out->cov[3] = mm.cov(1, 1);
  out->entropy = filter.entropy();
  out->azimuth = std::atan2(mm.mean.y(), mm.mean.x());
  out->range = mm.mean.norm();
  const bool front = h[order[0]].gaussian.mean.x() >= 0.0;
  double other_side = 0.0;
  for (const Hypothesis& hyp : h) {
    if ((hyp.gaussian.mean.x() >= 0.0) != front) other_side += hyp.weight;
  }
  out->front_back_resolved = other_side < front_back_resolved_weight;
}

}  // namespace component
}  // namespace binloc

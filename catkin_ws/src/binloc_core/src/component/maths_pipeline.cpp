#include "binloc/component/maths_pipeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "binloc/component/track_port.h"
#include "binloc/control/itd_fit.h"

namespace binloc {
namespace component {

MathsPipeline::MathsPipeline(const MathsConfig& config)
    : config_(config),
      hrtf_(
          HrtfSet::load(config.hrtf_path, config.grid_step_deg, config.sample_rate, config.likelihood.elevationsDeg())),
      chain_(hrtf_, config.likelihood, config.filter),
      filter_(chain_.filter()),
      controller_(config.control,
                  ItdModel(fitItdModel(hrtf_, config.likelihood.band_low_hz, config.likelihood.band_high_hz).params)) {
  if (hrtf_.size() > kMaxAzimuths) {
    throw std::invalid_argument("azimuth grid of " + std::to_string(hrtf_.size()) + " points exceeds the port's " +
                                std::to_string(kMaxAzimuths) + "; use a coarser grid_step_deg");
  }
  if (static_cast<std::size_t>(config.filter.max_hypotheses) > kMaxHypotheses) {
    throw std::invalid_argument("filter max_hypotheses " + std::to_string(config.filter.max_hypotheses) +
                                " exceeds the port's " + std::to_string(kMaxHypotheses));
  }
}

std::vector<std::string> MathsPipeline::strategies() const {
  std::vector<std::string> names;
  for (Strategy s :
       {Strategy::kStatic, Strategy::kRotation, Strategy::kCircular, Strategy::kInfoGradient, Strategy::kInfoHorizon}) {
    names.push_back(strategyName(s));
  }
  return names;
}

void MathsPipeline::estimate(const float* interleaved, LikelihoodPort* out) {
  const WindowResult& r = chain_.analyse(interleaved);
  out->count = r.azimuth.size();
  std::copy(r.azimuth.begin(), r.azimuth.end(), out->azimuth.begin());
  std::copy(r.log_likelihood.begin(), r.log_likelihood.end(), out->log_likelihood.begin());
  out->best_azimuth = r.best_azimuth;
  out->peak_count = std::min(r.peak_azimuth.size(), kMaxPeaks);
  std::copy_n(r.peak_azimuth.begin(), out->peak_count, out->peak_azimuth.begin());
  std::copy_n(r.peak_log_likelihood.begin(), out->peak_count, out->peak_log_likelihood.begin());
  out->valid = r.valid;
  out->refusal = chain_.lastRefusal();
  out->active = r.valid && r.active;
  out->statistic = r.statistic;
  out->threshold = r.threshold;
  out->noise_variance = r.noise_variance;
}

void MathsPipeline::filter(double t, const Pose2& head_in_odom, PosteriorPort* out) {
  chain_.assimilate(t, head_in_odom);

  out->filter_health = filter_.health();
  out->track_count = 1;  // the filter's one source, until several are tracked (issue 16)
  out->tracks[0].id = kSingleTrackId;
  writeTrack(filter_, config_.front_back_resolved_weight, order_, &out->tracks[0]);
}

void MathsPipeline::control(const JointArray& joints, CommandPort* out) {
  const MotionCommand cmd = controller_.step(filter_.hypotheses(), joints);
  out->base_vx = cmd.base_vx;
  out->base_vy = cmd.base_vy;
  out->base_wz = cmd.base_wz;
  out->joints = cmd.joints;
}

}  // namespace component
}  // namespace binloc

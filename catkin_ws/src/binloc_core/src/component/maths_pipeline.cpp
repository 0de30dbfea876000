#include "binloc/component/maths_pipeline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "binloc/control/itd_fit.h"


namespace binloc {
namespace component {

MathsPipeline::MathsPipeline(const MathsConfig& config)
    : config_(config),
      hrtf_(HrtfSet::load(config.hrtf_path, config.grid_step_deg, config.sample_rate)),
      estimator_(std::make_unique<AzimuthEstimator>(hrtf_, config.sample_rate, config.likelihood)),
      filter_(config.filter),
      controller_(config.control, ItdModel(fitItdModel(hrtf_, config.likelihood.band_low_hz,
                                                        config.likelihood.band_high_hz).params)),
      azimuth_(hrtf_.size()),
      log_likelihood_(hrtf_.size()) {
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
  for (Strategy s : {Strategy::Static, Strategy::Rotation, Strategy::Circular, Strategy::InfoGradient,
                     Strategy::InfoHorizon}) {
    names.push_back(strategyName(s));
  }
  return names;
}

void MathsPipeline::estimate(const float* interleaved, LikelihoodPort& out) {
  const WindowResult& r = estimator_->process(interleaved, estimator_->windowFrames());
  out.count = r.azimuth.size();
  std::copy(r.azimuth.begin(), r.azimuth.end(), out.azimuth.begin());
  std::copy(r.log_likelihood.begin(), r.log_likelihood.end(), out.log_likelihood.begin());
  out.best_azimuth = r.best_azimuth;
  out.peak_count = std::min(r.peak_azimuth.size(), kMaxPeaks);
  std::copy_n(r.peak_azimuth.begin(), out.peak_count, out.peak_azimuth.begin());
  std::copy_n(r.peak_log_likelihood.begin(), out.peak_count, out.peak_log_likelihood.begin());
  out.valid = r.valid;
  out.active = r.valid && r.active;
  out.statistic = r.statistic;
  out.threshold = r.threshold;
  out.noise_variance = r.noise_variance;
}

void MathsPipeline::filter(const Pose2& head_motion, double dt, const LikelihoodPort& likelihood, PosteriorPort& out) {
  if (dt > 0.0) filter_.predict(head_motion, dt);
  if (likelihood.active) {
    std::copy_n(likelihood.azimuth.begin(), likelihood.count, azimuth_.begin());
    std::copy_n(likelihood.log_likelihood.begin(), likelihood.count, log_likelihood_.begin());
    approximateLikelihood(azimuth_, log_likelihood_, config_.filter.likelihood, mixture_);
    filter_.update(mixture_);
  }

  const Mixture& h = filter_.hypotheses();
  out.filter_health = filter_.health();
  out.initialised = filter_.initialised();
  out.count = std::min(h.size(), kMaxHypotheses);
  for (std::size_t i = 0; i < out.count; ++i) order_[i] = static_cast<int>(i);
  std::sort(order_.begin(), order_.begin() + out.count,
            [&h](int a, int b) { return h[a].weight > h[b].weight; });
  for (std::size_t i = 0; i < out.count; ++i) {
    const Hypothesis& src = h[order_[i]];
    HypothesisValue& dst = out.hypotheses[i];
    dst.weight = src.weight;
    dst.mean[0] = src.gaussian.mean.x();
    dst.mean[1] = src.gaussian.mean.y();
    dst.cov[0] = src.gaussian.cov(0, 0);
    dst.cov[1] = src.gaussian.cov(0, 1);
    dst.cov[2] = src.gaussian.cov(1, 0);
    dst.cov[3] = src.gaussian.cov(1, 1);
  }
  out.most_probable = 0;  // heaviest first
  if (!out.initialised) {
    std::fill_n(out.mean, 2, 0.0);  // the port's buffer still holds an older step's numbers
    std::fill_n(out.cov, 4, 0.0);
    out.entropy = out.azimuth = out.range = 0.0;
    out.front_back_resolved = false;
    return;
  }
  const Gaussian2 mm = filter_.momentMatched();
  out.mean[0] = mm.mean.x();
  out.mean[1] = mm.mean.y();
  out.cov[0] = mm.cov(0, 0);
  out.cov[1] = mm.cov(0, 1);
  out.cov[2] = mm.cov(1, 0);
  out.cov[3] = mm.cov(1, 1);
  out.entropy = filter_.entropy();
  out.azimuth = std::atan2(mm.mean.y(), mm.mean.x());
  out.range = mm.mean.norm();
  // Front/back: the weight of the hypotheses on the other side of the interaural axis (x = 0)
  // from the heaviest one.
  const bool front = h[order_[0]].gaussian.mean.x() >= 0.0;
  double other_side = 0.0;
  for (const Hypothesis& hyp : h) {
    if ((hyp.gaussian.mean.x() >= 0.0) != front) other_side += hyp.weight;
  }
  out.front_back_resolved = other_side < config_.front_back_resolved_weight;
}

void MathsPipeline::control(const JointArray& joints, CommandPort& out) {
  const MotionCommand cmd = controller_.step(filter_.hypotheses(), joints);
  out.base_vx = cmd.base_vx;
  out.base_vy = cmd.base_vy;
  out.base_wz = cmd.base_wz;
  out.joints = cmd.joints;
}

}  // namespace component
}  // namespace binloc

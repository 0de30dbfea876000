#include "binloc/filter/gm_sr_ukf.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "binloc/rt/angles.h"

namespace binloc {

namespace {

double logNormal(double innovation, double variance) {
  return -0.5 * (innovation * innovation / variance + std::log(2.0 * kPi * variance));
}

}  // namespace

GmSrUkf::GmSrUkf(const FilterParams& params, MeasurementFunction measurement)
    : params_(params),
      measurement_(measurement),
      reinit_evidence_(params.reinit_after_outliers, params.reinit_window, params.reinit_tolerance,
                       std::sqrt(params.range_min * params.range_max)),
      consistency_(params.innovation_memory, params.max_inflation) {
  const std::string error = params.validate();
  if (!error.empty()) throw std::invalid_argument("filter parameters: " + error);
  weights_ = UnscentedWeights::make(params.ukf_alpha, params.ukf_beta, params.ukf_kappa);
  // The self-initialisation spawns range_count hypotheses per component; each update pairs
  // every hypothesis with every component.
  const std::size_t components = static_cast<std::size_t>(params.likelihood.max_components);
  const std::size_t hypotheses = std::max(static_cast<std::size_t>(params.max_hypotheses),
                                          static_cast<std::size_t>(params.range_count) * components);
  tracks_.reserve(hypotheses);
  mixture_.reserve(hypotheses);
  candidates_.reserve(hypotheses * components);
  pair_stats_.reserve(hypotheses * components);
}

void GmSrUkf::reset() {
  tracks_.clear();
  mixture_.clear();
  reinit_evidence_.clear();
  consistency_.clear();
  last_log_evidence_ = 0.0;
}

void GmSrUkf::initialise(const Mixture& prior) {
  if (prior.empty() || prior.size() > tracks_.capacity())
    throw std::invalid_argument("GmSrUkf::initialise: prior must have 1 to capacity hypotheses");
  tracks_.clear();
  for (const Hypothesis& h : prior) {
    Eigen::LLT<Eigen::Matrix2d> llt(h.gaussian.cov);
    Track t;
    t.log_weight = std::log(h.weight);
    t.g.mean = h.gaussian.mean;
    t.g.sqrt_cov = llt.matrixL();
    if (llt.info() != Eigen::Success || !(h.weight > 0.0) || !usable(t))
      throw std::invalid_argument(
          "GmSrUkf::initialise: weights must be finite and > 0, means finite, covariances positive definite "
          "and within double range");
    tracks_.push_back(t);
  }
  normaliseLogWeights(tracks_);
  publish();
}

void GmSrUkf::predict(const Pose2& head_motion, double dt) {
  if (!keepUsable()) return;
  if (!std::isfinite(head_motion.x) || !std::isfinite(head_motion.y) || !std::isfinite(head_motion.yaw) ||
      !std::isfinite(dt)) {
    ++health_.rejected_motions;  // the motion is unknown: the mixture stays where it was
    return;
  }
  reinit_evidence_.predict(head_motion, dt);
  const Eigen::Matrix2d rot = head_motion.rotation().transpose();  // R(-dphi)
  const double travelled = std::hypot(head_motion.x, head_motion.y);
  const double sigma_t =
      std::sqrt(params_.odometry_translation_variance * travelled + params_.source_motion_density * std::max(dt, 0.0));
  const double sigma_r = std::sqrt(params_.odometry_rotation_variance * std::abs(head_motion.yaw));
  for (Track& t : tracks_) {
    t.g.mean = applyHeadMotion(head_motion, t.g.mean);
    t.g.sqrt_cov = triangularise(rot * t.g.sqrt_cov);
    // Process noise as rank-one updates: isotropic translation error, and a yaw error that
    // moves the point along its tangent, d s' / d dphi = (y', -x') (linearised at the mean).
    bool ok = true;
    if (sigma_t > 0.0) {
      ok = cholUpdate(t.g.sqrt_cov, Eigen::Vector2d(sigma_t, 0.0), 1.0) &&
           cholUpdate(t.g.sqrt_cov, Eigen::Vector2d(0.0, sigma_t), 1.0);
    }
    if (ok && sigma_r > 0.0) ok = cholUpdate(t.g.sqrt_cov, sigma_r * Eigen::Vector2d(t.g.mean.y(), -t.g.mean.x()), 1.0);
    // An update of a usable factor fails only on overflow; L is then unspecified.
    if (!ok) t.log_weight = std::numeric_limits<double>::quiet_NaN();
  }
  keepUsable();
  publish();
}

void GmSrUkf::update(const LikelihoodMixture& likelihood) {
  health_.invalid_likelihood_points += static_cast<std::uint64_t>(likelihood.invalid_points);
  if (likelihood.empty()) return;
  // A component with a non-finite mean or weight, or without a positive finite width, means
  // the window's likelihood was not approximated: the whole window is skipped, since the rest
  // of a mixture that lost a component would move its mass to the components left.
  std::uint64_t rejected = 0;
  for (const LikelihoodComponent& c : likelihood) {
    const double r_var = c.sigma * c.sigma;
    const bool usable_component =
        std::isfinite(c.mean) && r_var > 0.0 && std::isfinite(r_var) && c.weight > 0.0 && std::isfinite(c.weight);
    rejected += usable_component ? 0 : 1;
  }
  if (rejected > 0) {
    health_.rejected_components += rejected;
    ++health_.skipped_updates;
    return;
  }
  if (!keepUsable()) {
    selfInitialise(likelihood);
    return;
  }
  if (!adaptToMismatch()) {
    selfInitialise(likelihood);
    return;
  }
  candidates_.clear();
  pair_stats_.clear();
  double closest = std::numeric_limits<double>::infinity();  // smallest squared normalised innovation
  for (const Track& prior : tracks_) {
    for (const LikelihoodComponent& c : likelihood) {
      if (candidates_.size() == candidates_.capacity()) break;
      Track t = prior;
      const ScalarUpdate u = sqrtUkfUpdate(t.g, weights_, measurement_, c.mean, c.sigma * c.sigma);
      if (!u.innovation_ok) {
        ++health_.failed_innovations;  // no predictive density: the pair says nothing
        continue;
      }
      closest = std::min(closest, u.innovation * u.innovation / u.innovation_var);
      if (!u.ok) ++health_.failed_downdates;  // t.g is still the prior: its weight is still right
      t.log_weight = prior.log_weight + std::log(c.weight) + logNormal(u.innovation, u.innovation_var);
      candidates_.push_back(t);
      pair_stats_.push_back({u.innovation, u.innovation_var, c.sigma * c.sigma, prior.g.mean.x() > 0.0});
    }
  }
  if (!candidates_.empty() && closest > params_.outlier_gate_sigma * params_.outlier_gate_sigma) {
    ++health_.outlier_windows;  // keep the prediction
    if (reinit_evidence_.add(likelihood)) {
      ++health_.reinitialisations;
      selfInitialise(likelihood);
    }
    return;
  }
  reinit_evidence_.clear();  // the hypotheses explain this window: no source elsewhere
  // tracks_ weights are normalised, so the candidates' total is the predicted likelihood.
  double log_evidence = 0.0;
  if (candidates_.empty() || !normaliseLogWeights(candidates_, &log_evidence)) {
    ++health_.skipped_updates;  // keep the prediction
    return;
  }
  last_log_evidence_ = log_evidence;
  consistency_.beginWindow();
  for (std::size_t k = 0; k < candidates_.size(); ++k)
    consistency_.addPair(std::exp(candidates_[k].log_weight), pair_stats_[k].innovation, pair_stats_[k].innovation_var,
                         pair_stats_[k].measurement_var, pair_stats_[k].front);
  consistency_.endWindow();
  pruneMergeAndCap();
  enforceRangeFloor();
  keepUsable();
  publish();
}

bool GmSrUkf::adaptToMismatch() {
  // The covariances grow by what the last windows' innovations showed they lack (a model
  // mismatch; nothing when the filter is consistent). Only the measured direction grows, the
  // tangent of each hypothesis: the innovations say nothing about the range, which would
  // otherwise grow without bound.
  const double inflate = consistency_.inflation() - 1.0, walk = consistency_.bearingWalkVariance();
  if (!(inflate > 0.0 || walk > 0.0)) return true;
  for (Track& t : tracks_) {
    const double range = t.g.mean.norm();
    if (!(range > 0.0)) continue;
    const Eigen::Vector2d tangent(-t.g.mean.y() / range, t.g.mean.x() / range);
    const double tangential_var = (t.g.sqrt_cov.transpose() * tangent).squaredNorm();
    const double added = inflate * tangential_var + walk * range * range;
    if (!cholUpdate(t.g.sqrt_cov, std::sqrt(added) * tangent, 1.0))
      t.log_weight = std::numeric_limits<double>::quiet_NaN();  // overflow: dropped below
  }
  if (consistency_.drifting()) reopenFrontBack();
  return keepUsable();
}

void GmSrUkf::reopenFrontBack() {
  // A lateral angle that drifts against the head's motion is what a source that crossed the
  // interaural axis looks like to hypotheses left on the side it left (a talker above the ears,
  // whose lateral angle turns back before 90 deg, is followed along the mirror branch, which
  // moves against the rotation). Their mirrors get a share again and the next windows decide.
  double front = 0.0;
  for (const Track& t : tracks_) front += t.g.mean.x() > 0.0 ? std::exp(t.log_weight) : 0.0;
  if (front > 0.01 && front < 0.99) return;  // both sides are still held
  const std::size_t n = tracks_.size();
  const double log_share = std::log(params_.front_back_reopen_weight);
  for (std::size_t i = 0; i < n && tracks_.size() < tracks_.capacity(); ++i) {
    Track mirror = tracks_[i];
    mirror.g.mean.x() = -mirror.g.mean.x();
    Eigen::Matrix2d flipped = mirror.g.sqrt_cov;
    flipped.row(0) = -flipped.row(0);  // diag(-1, 1) L: the mirrored covariance's factor
    mirror.g.sqrt_cov = triangularise(flipped);
    mirror.log_weight += log_share;
    tracks_.push_back(mirror);
  }
  normaliseLogWeights(tracks_);
}

void GmSrUkf::enforceRangeFloor() {
  // The source is outside the head: no hypothesis may sit nearer than range_floor. Bearing-only
  // updates would otherwise let a hypothesis slide towards the head centre, where every bearing
  // is cheap to explain, whenever the measurements disagree with the head's rotation (a
  // talker above the ears, whose lateral angle never reaches 90 deg); there its covariance
  // shrinks with its range and the filter ends confidently wrong (0 m, -25 nats). That slide is
  // a scaling about the head centre (bearings kept, the covariance shrinking with the range), so
  // the hypothesis is scaled back onto the floor, mean and square-root covariance alike.
  for (Track& t : tracks_) {
    const double range = t.g.mean.norm();
    if (!(range < params_.range_floor && range > 0.0)) continue;
    const double scale = params_.range_floor / range;
    t.g.mean *= scale;
    t.g.sqrt_cov *= scale;
  }
}

void GmSrUkf::selfInitialise(const LikelihoodMixture& likelihood) {
  tracks_.clear();
  reinit_evidence_.clear();
  consistency_.clear();
  const int n = params_.range_count;
  const double ratio = std::pow(params_.range_max / params_.range_min, 1.0 / (n - 1));
  // Gap between neighbours around range r on a log grid: r (ratio - 1/ratio) / 2 on average.
  const double gap_per_range = 0.5 * (ratio - 1.0 / ratio);
  for (const LikelihoodComponent& c : likelihood) {
    const Eigen::Vector2d dir(std::cos(c.mean), std::sin(c.mean));
    const Eigen::Vector2d tangent(-dir.y(), dir.x());
    for (int k = 0; k < n && tracks_.size() < tracks_.capacity(); ++k) {
      const double r = params_.range_min * std::pow(ratio, k);
      Track t;
      t.log_weight = std::log(c.weight / n);  // uniform in log-range: scale-free
      t.g.mean = r * dir;
      Eigen::Matrix2d a;  // columns: radial and tangential standard deviations
      a.col(0) = params_.initial_radial_sigma_per_spacing * gap_per_range * r * dir;
      a.col(1) = r * c.sigma * tangent;
      t.g.sqrt_cov = triangularise(a);
      tracks_.push_back(t);
    }
  }
  normaliseLogWeights(tracks_);  // on failure keepUsable() drops the weights that made it fail
  keepUsable();
  last_log_evidence_ = 0.0;
  publish();
}

bool GmSrUkf::usable(const Track& t) { return std::isfinite(t.log_weight) && isUsable(t.g); }

bool GmSrUkf::keepUsable() {
  if (tracks_.empty()) return false;
  const auto bad = std::remove_if(tracks_.begin(), tracks_.end(), [](const Track& t) { return !usable(t); });
  const std::size_t dropped = static_cast<std::size_t>(tracks_.end() - bad);
  if (dropped == 0) return true;
  health_.dropped_hypotheses += dropped;
  tracks_.erase(bad, tracks_.end());
  if (tracks_.empty() || !normaliseLogWeights(tracks_)) {
    ++health_.resets;  // nothing usable left: start again from the next active window
    reset();
    return false;
  }
  publish();
  return true;
}

bool GmSrUkf::normaliseLogWeights(std::vector<Track>& tracks, double* log_total_out) {
  double max_log = -std::numeric_limits<double>::infinity();
  for (const Track& t : tracks) max_log = std::max(max_log, t.log_weight);
  if (!std::isfinite(max_log)) return false;  // every weight underflowed to zero, or one is +inf
  double sum = 0.0;
  for (const Track& t : tracks) sum += std::exp(t.log_weight - max_log);
  const double log_total = max_log + std::log(sum);
  if (!std::isfinite(log_total)) return false;  // a NaN weight
  for (Track& t : tracks) t.log_weight -= log_total;
  if (log_total_out) *log_total_out = log_total;
  return true;
}

void GmSrUkf::pruneMergeAndCap() {
  // Sort and prune, then visit the rest heaviest first; each unvisited one absorbs the lighter ones
  // within merge_distance of it (in its own metric), until max_hypotheses are kept.
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Track& a, const Track& b) { return a.log_weight > b.log_weight; });
  const double log_prune = std::log(params_.prune_weight);
  std::size_t kept = 1;  // the heaviest always survives
  while (kept < candidates_.size() && candidates_[kept].log_weight >= log_prune) ++kept;
  candidates_.resize(kept);
  for (Track& t : candidates_) t.group = -1;

  const double gate2 = params_.merge_distance * params_.merge_distance;
  const int n = static_cast<int>(candidates_.size());
  tracks_.clear();
  for (int i = 0; i < n && static_cast<int>(tracks_.size()) < params_.max_hypotheses; ++i) {
    Track& lead = candidates_[i];
    if (lead.group >= 0) continue;
    lead.group = i;
    const auto lower = lead.g.sqrt_cov.triangularView<Eigen::Lower>();
    double total = std::exp(lead.log_weight);
    Eigen::Vector2d mean = total * lead.g.mean;
    int members = 1;
    for (int j = i + 1; j < n; ++j) {
      Track& other = candidates_[j];
      if (other.group >= 0) continue;
      const Eigen::Vector2d v = lower.solve(Eigen::Vector2d(other.g.mean - lead.g.mean));
      if (v.squaredNorm() >= gate2) continue;
      other.group = i;
      const double w = std::exp(other.log_weight);
      total += w;
      mean += w * other.g.mean;
      ++members;
    }
    if (members == 1) {
      tracks_.push_back(lead);
      continue;
    }
    mean /= total;
    // Moment matching in square-root form: P = sum_k (w_k / W) (L_k L_k^T + e_k e_k^T), built
    // from the lead's scaled factor by rank-one updates with every other column.
    Track merged;
    merged.log_weight = std::log(total);
    merged.g.mean = mean;
    merged.g.sqrt_cov = std::sqrt(std::exp(lead.log_weight) / total) * lead.g.sqrt_cov;
    bool ok = true;
    for (int j = i; j < n && ok; ++j) {
      const Track& m = candidates_[j];
      if (m.group != i) continue;
      const double s = std::sqrt(std::exp(m.log_weight) / total);
      if (j != i) {
        ok = cholUpdate(merged.g.sqrt_cov, s * m.g.sqrt_cov.col(0), 1.0) &&
             cholUpdate(merged.g.sqrt_cov, s * m.g.sqrt_cov.col(1), 1.0);
      }
      ok = ok && cholUpdate(merged.g.sqrt_cov, s * (m.g.mean - mean), 1.0);
    }
    if (!ok || !usable(merged)) {
      // The moment match left double range (a rank-one update overflowed): the lead carries
      // the group's weight alone, the others are lost.
      health_.dropped_hypotheses += static_cast<std::uint64_t>(members - 1);
      merged.g = lead.g;
    }
    tracks_.push_back(merged);
  }
  normaliseLogWeights(tracks_);
}

void GmSrUkf::publish() {
  mixture_.resize(tracks_.size());
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    mixture_[i].weight = std::exp(tracks_[i].log_weight);
    mixture_[i].gaussian.mean = tracks_[i].g.mean;
    mixture_[i].gaussian.cov = tracks_[i].g.covariance();
  }
}

Gaussian2 GmSrUkf::momentMatched() const {
  if (mixture_.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Gaussian2 g;
    g.mean.setConstant(nan);
    g.cov.setConstant(nan);
    return g;
  }
  return momentMatch(mixture_);
}

int GmSrUkf::mostProbable() const { return binloc::mostProbable(mixture_); }

double GmSrUkf::entropy() const {
  if (mixture_.empty()) return std::numeric_limits<double>::quiet_NaN();
  return binloc::entropy(momentMatched().cov);
}

}  // namespace binloc

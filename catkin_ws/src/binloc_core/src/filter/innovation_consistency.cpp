#include "binloc/filter/innovation_consistency.h"

#include <algorithm>
#include <cmath>

namespace binloc {

InnovationConsistency::InnovationConsistency(double memory, double max_inflation)
    : rate_(1.0 / memory), max_inflation_(max_inflation) {}

void InnovationConsistency::clear() {
  started_ = false;
  inflation_ = 1.0;
  bearing_walk_var_ = 0.0;
  drift_windows_ = 0;
  beginWindow();
}

void InnovationConsistency::beginWindow() { w_ = nu2_ = pzz_ = r_ = u_ = s_ = 0.0; }

void InnovationConsistency::addPair(double weight, double innovation, double innovation_var, double measurement_var,
                                    bool front) {
  if (!(weight > 0.0) || !std::isfinite(innovation) || !(innovation_var > 0.0) || !std::isfinite(innovation_var))
    return;
  w_ += weight;
  u_ += weight * (front ? 1.0 : -1.0) * innovation / std::sqrt(innovation_var);
  s_ += weight * innovation_var;
  nu2_ += weight * innovation * innovation;
  pzz_ += weight * std::max(innovation_var - measurement_var, 0.0);
  r_ += weight * measurement_var;
}

void InnovationConsistency::endWindow() {
  if (!(w_ > 0.0)) return;
  const double nu2 = nu2_ / w_, pzz = pzz_ / w_, r = r_ / w_, u = u_ / w_, s = s_ / w_;
  avg_nu2_ = started_ ? avg_nu2_ + rate_ * (nu2 - avg_nu2_) : nu2;
  avg_u_ = started_ ? avg_u_ + rate_ * (u - avg_u_) : u;
  started_ = true;
  // A drift: consistent innovations average to 0 within sqrt(rate / (2 - rate)); a mean beyond
  // three of those says the measured azimuth moves as the motion model does not predict (a
  // talker above the ears turns by less than the head). Its size per window, in rad, is the
  // bearing random walk that lets the hypotheses follow it along their tangent.
  const double mean_sd = std::sqrt(rate_ / (2.0 - rate_));
  const bool adapt = max_inflation_ > 1.0;  // 1: the filter's models are trusted as they are
  bearing_walk_var_ = adapt && std::abs(avg_u_) > 3.0 * mean_sd ? avg_u_ * avg_u_ * s : 0.0;
  drift_windows_ = bearing_walk_var_ > 0.0 ? drift_windows_ + 1 : 0;
  // Only a significant excess inflates: the average of consistent innovations scatters about
  // S = P_zz + R by about sqrt(2 rate / (2 - rate)) of it (a chi-square of the average's
  // effective sample count), and inflating on that scatter would make the covariance grow
  // for ever. The excess is measured against the window's own P_zz: it already holds the
  // previous windows' inflation, so lambda settles at one once the covariance explains the
  // innovations (an average of P_zz would lag and overshoot).
  const double significant = 1.0 + 3.0 * std::sqrt(2.0 * rate_ / (2.0 - rate_));
  const double lambda = avg_nu2_ > significant * (pzz + r) ? (avg_nu2_ - r) / pzz : 1.0;
  inflation_ = std::isfinite(lambda) ? std::clamp(lambda, 1.0, max_inflation_) : 1.0;
}

}  // namespace binloc

#include "binloc/likelihood/noise_model.h"

#include <algorithm>
#include <cmath>

namespace binloc {
namespace {

using cd = std::complex<double>;

// A fresh learning starts from the current shape as if it had been averaged over this many
// windows: one window's estimate (2 frames, 3 smoothed bins) would put a spurious interaural
// coherence of ~0.4 into Q; eight windows bring that bias under 0.05.
constexpr double kPriorWindows = 8.0;
// Q is renewed (and the caller's direction weights rebuilt, ~40 us on a 1-degree grid) once the
// new windows have moved the shape by this fraction of its weight: every 5 noise-only windows
// at the default forgetting factor, rather than every window.
constexpr double kRenewDrift = 0.05;
// Bins whose noise power is below this fraction of the band average are floored to it (Q finite).
constexpr double kPowerFloor = 1e-6;

}  // namespace

NoiseModel::NoiseModel(size_t bins, double adaptation, double max_coherence)
    : bins_(bins), adaptation_(adaptation), max_coherence_(max_coherence) {
  shape_.setZero(static_cast<Eigen::Index>(4 * bins));
  precision_.setZero(static_cast<Eigen::Index>(4 * bins));
  reset();
}

void NoiseModel::reset() {
  const auto k = static_cast<Eigen::Index>(bins_);
  shape_.setZero();
  shape_.head(2 * k).setOnes();
  precision_ = shape_;
  learnt_ = 0;
  drift_ = 0.0;
}

bool NoiseModel::learn(const Eigen::VectorXd& s) {
  if (!(adaptation_ > 0.0)) return false;
  const auto k = static_cast<Eigen::Index>(bins_);
  const double level = s.head(2 * k).sum() / static_cast<double>(2 * k);
  if (!(level > 0.0)) return false;
  const double w = std::max(adaptation_, 1.0 / (static_cast<double>(learnt_) + kPriorWindows));
  ++learnt_;
  // Each bin's estimate averages it with its neighbours (the diffuse coherence sinc(2 pi f d/c)
  // changes over ~1.9 kHz, three bins span 90 Hz at the defaults): three times the frames.
  for (Eigen::Index f = 0; f < k; ++f) {
    const Eigen::Index lo = std::max<Eigen::Index>(f - 1, 0), hi = std::min<Eigen::Index>(f + 1, k - 1);
    const double scale = 1.0 / (level * static_cast<double>(hi - lo + 1));
    for (Eigen::Index c = 0; c < 4; ++c)
      shape_[c * k + f] = (1.0 - w) * shape_[c * k + f] + w * scale * s.segment(c * k + lo, hi - lo + 1).sum();
  }
  drift_ += w;
  if (drift_ < kRenewDrift) return false;
  renewPrecision();
  return true;
}

void NoiseModel::renewPrecision() {
  const auto k = static_cast<Eigen::Index>(bins_);
  for (Eigen::Index f = 0; f < k; ++f) {
    const double a = std::max(shape_[f], kPowerFloor), d = std::max(shape_[k + f], kPowerFloor);
    cd s(shape_[2 * k + f], shape_[3 * k + f]);
    const double bound = max_coherence_ * std::sqrt(a * d);
    if (std::abs(s) > bound) s *= bound / std::abs(s);
    const double det = a * d - std::norm(s);
    precision_[f] = d / det;
    precision_[k + f] = a / det;
    precision_[2 * k + f] = -s.real() / det;
    precision_[3 * k + f] = -s.imag() / det;
  }
  drift_ = 0.0;
}

double NoiseModel::whitenedEnergy(const Eigen::VectorXd& s) const {
  const auto k = static_cast<Eigen::Index>(bins_);
  const Eigen::VectorXd& q = precision_;
  // tr(Q S) = Q_LL S_LL + Q_RR S_RR + 2 Re(Q_LR conj(S_LR)).
  return q.head(2 * k).dot(s.head(2 * k)) + 2.0 * q.tail(2 * k).dot(s.tail(2 * k));
}

void NoiseModel::whitenedProducts(const Eigen::VectorXd& s, Eigen::VectorXd* m) const {
  const auto k = static_cast<Eigen::Index>(bins_);
  for (Eigen::Index f = 0; f < k; ++f) {
    Eigen::Matrix2cd q, x;
    const cd ql(precision_[2 * k + f], precision_[3 * k + f]), sl(s[2 * k + f], s[3 * k + f]);
    q << precision_[f], ql, std::conj(ql), precision_[k + f];
    x << s[f], sl, std::conj(sl), s[k + f];
    const Eigen::Matrix2cd p = q * x * q;
    (*m)[f] = p(0, 0).real();
    (*m)[k + f] = p(1, 1).real();
    (*m)[2 * k + f] = p(0, 1).real();
    (*m)[3 * k + f] = p(0, 1).imag();
  }
}

}  // namespace binloc

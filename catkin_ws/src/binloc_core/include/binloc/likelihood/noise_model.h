#pragma once
// Stage 1's noise model: the interaural cross-spectrum of the noise per band bin, learnt while no
// source is active, and the whitening it implies for the concentrated likelihood.
//
// Per bin f the noise N = (N_L, N_R) has covariance s2 Sigma_f: a level s2 (the band-average
// noise power per ear and bin, learnt by the estimator) times a shape Sigma_f normalised to a
// band-average trace of 2 (diffuse babble: coherence ~ sinc(k d) between the ears; fan noise: a
// coloured spectrum; an interferer: a rank-one part). With the shape precision Q_f = Sigma_f^-1,
// the concentrated log-likelihood of Y = H S + N with S fitted in each bin is
//   L(theta) = -(1/s2) sum_{t,f} [Y^H Q Y - |H^H Q Y|^2 / (H^H Q H)],
// i.e. today's white residual of the whitened data Q^{1/2} Y against the whitened model
// Q^{1/2} H; for Q = I it is exactly the per-ear white model. Both terms are linear in the
// frame sums: with S_f = sum_t Y Y^H and M_f = Q S_f Q,
//   sum_t Y^H Q Y = tr(Q S_f),   sum_t |H^H Q Y|^2 = H^H M_f H,
// so the energy captured by direction theta is a fixed row of weights (|H_L|^2, |H_R|^2,
// 2 Re c, -2 Im c) / (H^H Q H), c = conj(H_L) H_R, times (M_LL, M_RR, Re M_LR, Im M_LR): one
// matrix-vector product per window as before; the weights change only when Q does.
// Under noise only, whitened bins are white, so the detector's statistic keeps the null law
// calibrated for white noise (exactly when Sigma_f is the same for the bins a window and the
// frame overlap couple, which the learnt shape's smoothing over neighbouring bins assumes).
//
// Cross-spectral layout everywhere: [S_LL (bins); S_RR (bins); Re S_LR (bins); Im S_LR (bins)],
// S_LR = sum_t Y_L conj(Y_R).
#include <complex>
#include <cstddef>

#include <Eigen/Dense>

namespace binloc {

class NoiseModel {
 public:
  /// `adaptation` (0 <= a <= 1): forgetting factor of the shape per noise-only window; 0 keeps
  /// the per-ear white model (Q = I). `max_coherence` (< 1) bounds the learnt interaural
  /// coherence, so that Q stays finite for a fully coherent noise.
  NoiseModel(size_t bins, double adaptation, double max_coherence);
  NoiseModel() = default;

  size_t bins() const { return bins_; }
  /// Back to the white shape (Q = I) and a fresh learning (the next windows weigh 1/n).
  void reset();
  /// Restarts the averaging without forgetting the current shape: the next windows weigh 1/n
  /// (n since the restart) until 1/n falls to the forgetting factor (noise statistics changed).
  void relearn() { learnt_ = 0; }
  /// Learns from a noise-only window's cross-spectral sums (any level: each window is
  /// normalised to its band-average power). Returns true when the precision Q used by the
  /// likelihood was renewed (the caller rebuilds its direction weights then).
  bool learn(const Eigen::VectorXd& spectra);
  /// Q per bin in the cross-spectral layout (Q_LL, Q_RR, Re Q_LR, Im Q_LR).
  const Eigen::VectorXd& precision() const { return precision_; }
  /// sum_f tr(Q S_f): the whitened energy of a window.
  double whitenedEnergy(const Eigen::VectorXd& spectra) const;
  /// M_f = Q S_f Q per bin, in the cross-spectral layout.
  void whitenedProducts(const Eigen::VectorXd& spectra, Eigen::VectorXd* products) const;
  /// a^H Q_f b for two vectors (left, right) of bin f.
  std::complex<double> inner(size_t f, std::complex<double> a_left, std::complex<double> a_right,
                             std::complex<double> b_left, std::complex<double> b_right) const {
    const auto i = static_cast<Eigen::Index>(f), k = static_cast<Eigen::Index>(bins_);
    const std::complex<double> q(precision_[2 * k + i], precision_[3 * k + i]);
    return std::conj(a_left) * (precision_[i] * b_left + q * b_right) +
           std::conj(a_right) * (std::conj(q) * b_left + precision_[k + i] * b_right);
  }
  /// The capture weights of a direction whose band responses at bin f are `left`, `right` under
  /// the current Q: (|H_L|^2, |H_R|^2, 2 Re c, -2 Im c) / (H^H Q H), the coefficients of
  /// (M_LL, M_RR, Re M_LR, Im M_LR) at bin f in the captured energy.
  Eigen::Vector4d captureWeights(size_t f, std::complex<double> left, std::complex<double> right) const {
    const std::complex<double> c = std::conj(left) * right;
    const double norm = inner(f, left, right, left, right).real();  // H^H Q H
    return Eigen::Vector4d(std::norm(left), std::norm(right), 2.0 * c.real(), -2.0 * c.imag()) / norm;
  }

 private:
  void renewPrecision();

  size_t bins_ = 0;
  double adaptation_ = 0.0, max_coherence_ = 0.0;
  Eigen::VectorXd shape_;      ///< Sigma per bin being learnt (cross-spectral layout)
  Eigen::VectorXd precision_;  ///< Q in use (renewed from shape_ by renewPrecision)
  size_t learnt_ = 0;          ///< windows averaged since the last (re)start
  double drift_ = 0.0;         ///< total weight given to new windows since Q was renewed
};

}  // namespace binloc

#pragma once
// Second-order law of the band STFT coefficients of white noise, for the activity detector's
// null law (AzimuthEstimator).
//
// Frame t (t = 0..frames-1) starts at t * hop; X(t, k) = sum_i w(i) x(t hop + i) e^{-j 2 pi k i / N}
// for the band bins k = bin_lo..bin_hi, with x white noise of unit variance. Coefficient index
// b = t * bins + (k - bin_lo). For frames t <= t' (lag s = (t' - t) hop) and the DFT P_s of the
// window product p_s(i) = w(i) w(i - s), i in [s, N):
//   covariance E[X_b conj(X_b')] = e^{-j 2 pi k' s / N} P_s(k - k'),
//   pseudo-covariance E[X_b X_b'] = e^{+j 2 pi k' s / N} P_s(k + k')
// (Hermitian and symmetric completions for t > t'). A real signal has a non-zero pseudo-
// covariance in general (for the periodic Hann frame it vanishes within a frame away from DC).
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

namespace binloc {

struct StftNoiseLaw {
  Eigen::MatrixXcd covariance;  ///< E[X X^H], (frames * bins) square
  Eigen::MatrixXcd pseudo;      ///< E[X X^T]
};

/// Law of the band coefficients of `frames` frames of `window` (length N) at `hop`, bins
/// [bin_lo, bin_hi] of the N-point DFT (bin_lo <= bin_hi <= N/2).
StftNoiseLaw stftNoiseLaw(const std::vector<double>& window, size_t hop, size_t frames, size_t bin_lo, size_t bin_hi);

/// Covariance of (Re X, Im X) stacked, 2 * (frames * bins) square: the real Gaussian vector
/// that draws these coefficients exactly (positive semi-definite; singular when the band holds
/// the DC or Nyquist bin, whose imaginary part is 0).
Eigen::MatrixXd realCovariance(const StftNoiseLaw& law);

}  // namespace binloc

#include "binloc/likelihood/stft_noise_law.h"

#include <complex>
#include <stdexcept>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/real_dft.h"

namespace binloc {

StftNoiseLaw stftNoiseLaw(const std::vector<double>& window, size_t hop, size_t frames, size_t bin_lo, size_t bin_hi) {
  const size_t n = window.size();
  if (!(bin_lo <= bin_hi && 2 * bin_hi <= n) || hop == 0)
    throw std::invalid_argument("stftNoiseLaw: need bin_lo <= bin_hi <= N/2 and hop > 0");
  const size_t bins = bin_hi - bin_lo + 1;
  const auto dim = static_cast<Eigen::Index>(frames * bins);
  StftNoiseLaw law;
  law.covariance.setZero(dim, dim);
  law.pseudo.setZero(dim, dim);
  std::vector<double> product(n);
  for (size_t dt = 0; dt < frames && dt * hop < n; ++dt) {
    const size_t s = dt * hop;
    for (size_t i = 0; i < n; ++i) product[i] = i >= s ? window[i] * window[i - s] : 0.0;
    const std::vector<std::complex<double>> half = realDft(product.data(), n, n);  // bins 0..N/2
    // P_s at any integer frequency m: a real sequence's DFT is conjugate-symmetric.
    const auto at = [&half, n](long m) {
      const size_t r = static_cast<size_t>(((m % static_cast<long>(n)) + static_cast<long>(n)) % static_cast<long>(n));
      return r <= n / 2 ? half[r] : std::conj(half[n - r]);
    };
    for (size_t t = 0; t + dt < frames; ++t)
      for (size_t a = 0; a < bins; ++a)
        for (size_t b = 0; b < bins; ++b) {
          const long k = static_cast<long>(bin_lo + a), k2 = static_cast<long>(bin_lo + b);
          const std::complex<double> phase =
              std::polar(1.0, 2.0 * kPi * static_cast<double>(k2 * static_cast<long>(s) % static_cast<long>(n)) / n);
          const auto i = static_cast<Eigen::Index>(t * bins + a), j = static_cast<Eigen::Index>((t + dt) * bins + b);
          law.covariance(i, j) = std::conj(phase) * at(k - k2);
          law.pseudo(i, j) = phase * at(k + k2);
          law.covariance(j, i) = std::conj(law.covariance(i, j));
          law.pseudo(j, i) = law.pseudo(i, j);
        }
  }
  return law;
}

// X = a + j b: covariance G = E[aa'] + E[bb'] + j (E[ba'] - E[ab']), pseudo-covariance
// P = E[aa'] - E[bb'] + j (E[ab'] + E[ba']); hence E[aa'] = Re(G + P)/2, E[bb'] = Re(G - P)/2,
// E[ab'] = Im(P - G)/2.
Eigen::MatrixXd realCovariance(const StftNoiseLaw& law) {
  const Eigen::Index d = law.covariance.rows();
  Eigen::MatrixXd sigma(2 * d, 2 * d);
  sigma.topLeftCorner(d, d) = 0.5 * (law.covariance + law.pseudo).real();
  sigma.bottomRightCorner(d, d) = 0.5 * (law.covariance - law.pseudo).real();
  sigma.topRightCorner(d, d) = 0.5 * (law.pseudo - law.covariance).imag();
  sigma.bottomLeftCorner(d, d) = sigma.topRightCorner(d, d).transpose();
  return sigma;
}

}  // namespace binloc

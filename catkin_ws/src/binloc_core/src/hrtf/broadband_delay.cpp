#include "binloc/hrtf/broadband_delay.h"

#include <algorithm>
#include <cmath>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/real_dft.h"

namespace binloc {

namespace {

size_t nextPow2(size_t n) {
  size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

}  // namespace

double broadbandDelay(const float* h, size_t n, double sample_rate, double max_frequency_hz) {
  // 4x zero padding keeps the cepstrum's time aliasing negligible.
  const size_t m = 4 * nextPow2(n);
  const std::vector<std::complex<double>> H = realDft(h, n, m);
  double peak = 0.0;
  for (const auto& v : H) peak = std::max(peak, std::abs(v));
  if (peak == 0.0) return 0.0;

  // Minimum-phase spectrum: fold the real cepstrum of log|H| onto positive quefrencies.
  std::vector<std::complex<double>> log_mag(H.size());
  for (size_t k = 0; k < H.size(); ++k) log_mag[k] = std::log(std::max(std::abs(H[k]), 1e-9 * peak));
  std::vector<double> cep = inverseRealDftFull(log_mag, m);
  for (size_t q = 1; q < m / 2; ++q) {
    cep[q] *= 2.0;
    cep[m - q] = 0.0;
  }
  const std::vector<std::complex<double>> Hmin = realDft(cep.data(), m, m);

  // Cross-correlation of h with h_min, upsampled 8x by zero-padding its spectrum.
  const size_t up = 8;
  std::vector<std::complex<double>> R(H.size());
  const double max_bin = max_frequency_hz / sample_rate * static_cast<double>(m);
  for (size_t k = 0; k < H.size() && k <= max_bin; ++k) R[k] = H[k] * std::conj(std::exp(Hmin[k]));
  R.back() *= 0.5;  // a full-band cross-spectrum's Nyquist bin is shared by both halves
  const std::vector<double> r = inverseRealDftFull(R, m * up);
  // Causal lags only: the delay of a measured HRIR lies within its length.
  const size_t max_lag = n * up;
  size_t best = 0;
  for (size_t i = 1; i < max_lag; ++i)
    if (r[i] > r[best]) best = i;
  double frac = 0.0;
  if (best > 0 && best + 1 < r.size()) {
    const double a = r[best - 1], b = r[best], c = r[best + 1];
    const double denom = a - 2.0 * b + c;
    if (denom < 0.0) frac = 0.5 * (a - c) / denom;
  }
  return (static_cast<double>(best) + frac) / static_cast<double>(up);
}

}  // namespace binloc

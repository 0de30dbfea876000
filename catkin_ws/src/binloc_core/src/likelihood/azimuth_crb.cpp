#include "binloc/likelihood/azimuth_crb.h"

#include <cmath>
#include <complex>

#include <Eigen/Dense>

namespace binloc {

double azimuthCrb(const HrtfSet& hrtf, double azimuth_rad, const std::function<double(double)>& source_psd,
                  double noise_psd, double duration_s, double band_low_hz, double band_high_hz) {
  const size_t fft = 4096, grid = hrtf.size();
  const double fs = hrtf.sampleRate(), df = fs / static_cast<double>(fft);
  const size_t lo = static_cast<size_t>(std::ceil(band_low_hz / df)),
               hi = static_cast<size_t>(std::floor(band_high_hz / df));
  const size_t g = hrtf.nearestIndex(azimuth_rad);
  const HrtfBins h = hrtf.frequencyResponse(g, fft, lo, hi);
  const HrtfBins before = hrtf.frequencyResponse((g + grid - 1) % grid, fft, lo, hi);
  const HrtfBins after = hrtf.frequencyResponse((g + 1) % grid, fft, lo, hi);
  const double step = 2.0 * hrtf.gridStep();
  double information = 0.0;
  for (size_t k = lo; k <= hi; ++k) {
    const size_t i = k - lo;
    const double s = source_psd(static_cast<double>(k) * df);
    const Eigen::Vector2cd v(h.left[i], h.right[i]);
    const Eigen::Vector2cd dv((after.left[i] - before.left[i]) / step, (after.right[i] - before.right[i]) / step);
    const Eigen::Matrix2cd sigma = s * v * v.adjoint() + noise_psd * Eigen::Matrix2cd::Identity();
    const Eigen::Matrix2cd a = sigma.inverse() * (s * (dv * v.adjoint() + v * dv.adjoint()));
    information += (a * a).trace().real() * df;
  }
  return 1.0 / std::sqrt(duration_s * information);
}

}  // namespace binloc

#include "binloc/control/itd_fit.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "binloc/rt/angles.h"

namespace binloc {
namespace {

Eigen::Vector2d at(double azimuth, double range) {
  return range * Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth));
}

double rms(const ItdModelParams& p, const std::vector<double>& az, const std::vector<double>& itd, double range,
           double* max_abs = nullptr) {
  const ItdModel model(p);
  double sum = 0.0, worst = 0.0;
  for (size_t i = 0; i < az.size(); ++i) {
    const double d = model.itd(at(az[i], range)) - itd[i];
    sum += d * d;
    worst = std::max(worst, std::abs(d));
  }
  if (max_abs) *max_abs = worst;
  return std::sqrt(sum / static_cast<double>(az.size()));
}

}  // namespace

double bandPhaseDelay(const std::vector<float>& left, const std::vector<float>& right, double sample_rate, double lo_hz,
                      double hi_hz) {
  double sum = 0.0, weight = 0.0, previous = 0.0, unwrap = 0.0;
  bool first = true;
  for (double f = lo_hz; f <= hi_hz + 1e-9; f += 10.0) {
    // DFT at f by a phasor recurrence (no sincos per tap); 512 products lose < 1e-12.
    const std::complex<double> step = std::polar(1.0, -2.0 * kPi * f / sample_rate);
    std::complex<double> e = 1.0, hl = 0.0, hr = 0.0;
    for (size_t n = 0; n < left.size(); ++n, e *= step) {
      hl += double(left[n]) * e;
      hr += double(right[n]) * e;
    }
    const std::complex<double> cross = std::conj(hl) * hr;  // phase -2 pi f (t_R - t_L)
    double phase = std::arg(cross);
    if (!first) {
      while (phase + unwrap - previous > kPi) unwrap -= 2 * kPi;
      while (phase + unwrap - previous < -kPi) unwrap += 2 * kPi;
    }
    phase += unwrap;
    previous = phase;
    first = false;
    sum += std::abs(cross) * (-phase / (2 * kPi * f));
    weight += std::abs(cross);
  }
  return weight > 0.0 ? sum / weight : 0.0;
}

ItdFit fitItdModel(const HrtfSet& hrtf, double band_lo_hz, double band_hi_hz, const ItdModelParams& base) {
  const double range = hrtf.measuredRange();
  const std::vector<double>& az = hrtf.measuredAzimuths();
  std::vector<double> broadband, band;
  for (size_t m = 0; m < az.size(); ++m) {
    broadband.push_back(hrtf.measuredItd(m));
    band.push_back(
        bandPhaseDelay(hrtf.measuredLeft(m), hrtf.measuredRight(m), hrtf.sampleRate(), band_lo_hz, band_hi_hz));
  }

  ItdFit fit;
  ItdModelParams plain = base;
  plain.frequency_factor = 1.0;
  plain.two_path_length = 0.0;
  // 1. Radius: golden section on [2, 30] cm (validate()'s range); the rms is unimodal in it
  //    (the model grows monotonically with the radius at every azimuth).
  auto broadbandRms = [&](double a) {
    plain.head_radius = a;
    return rms(plain, az, broadband, range);
  };
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0.0201, hi = 0.2999, x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = broadbandRms(x1), f2 = broadbandRms(x2);
  while (hi - lo > 1e-7) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = broadbandRms(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = broadbandRms(x2);
    }
  }
  plain.head_radius = 0.5 * (lo + hi);
  fit.broadband_rms = broadbandRms(plain.head_radius);

  // 2. Band corrections: itd = k * g_l(s), so k = <g, band> / <g, g> for each l.
  fit.band_rms = 1e9;
  for (int mm = 0; mm <= 100; ++mm) {
    ItdModelParams p = plain;
    p.two_path_length = 1e-3 * mm;
    const ItdModel unit(p);
    double gy = 0.0, gg = 0.0;
    for (size_t i = 0; i < az.size(); ++i) {
      const double gi = unit.itd(at(az[i], range));
      gy += gi * band[i];
      gg += gi * gi;
    }
    p.frequency_factor = std::clamp(gg > 0.0 ? gy / gg : 1.0, 1.0, 1.5);
    double worst = 0.0;
    const double e = rms(p, az, band, range, &worst);
    if (e < fit.band_rms) fit.params = p, fit.band_rms = e, fit.band_max = worst;
  }
  const std::string err = fit.params.validate();
  if (!err.empty()) throw std::invalid_argument("ITD model fitted to the HRTF set: " + err);
  return fit;
}

}  // namespace binloc

#include "binloc/hrtf/hrtf_set.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/broadband_delay.h"
#include "binloc/hrtf/real_dft.h"

namespace binloc {
namespace {

std::runtime_error sofaError(const std::string& path, const std::string& problem) {
  return std::runtime_error(path + ": " + problem);
}

// e^{-j 2 pi k d / n} for k = 0, 1, ...: the spectrum of a delay of d samples on an n-point DFT,
// by recurrence (one complex product per bin instead of a sincos; HRTF processing evaluates
// ~10^6 of them). Re-anchored on the exact value every 64 bins so that rounding cannot build up.
class Phasor {
 public:
  Phasor(double delay_samples, size_t fft_size)
      : omega_(-2.0 * kPi * delay_samples / static_cast<double>(fft_size)), step_(std::polar(1.0, omega_)) {}
  std::complex<double> value() const { return value_; }
  void next() {
    ++k_;
    value_ = (k_ % 64 == 0) ? std::polar(1.0, omega_ * static_cast<double>(k_)) : value_ * step_;
  }

 private:
  double omega_;
  std::complex<double> step_, value_{1.0, 0.0};
  size_t k_ = 0;
};

// Delays a spectrum (bins 0..n/2 of an n-point DFT) by d samples, in place.
void applyDelay(std::vector<std::complex<double>>& spectrum, double delay_samples, size_t fft_size) {
  Phasor delay(delay_samples, fft_size);
  for (auto& bin : spectrum) {
    bin *= delay.value();
    delay.next();
  }
}

}  // namespace

HrtfSet HrtfSet::load(const std::string& path, double grid_step_deg, double sample_rate,
                      const std::vector<double>& elevations_deg) {
  std::vector<double> elevations{0.0};
  for (const double e : elevations_deg)
    if (std::abs(e) > kRingElevationToleranceDeg) elevations.push_back(e);
  std::sort(elevations.begin() + 1, elevations.end());
  const std::vector<HrirRing> rings = readSofaRings(path, sample_rate, elevations);
  // Without a horizontal ring, readSofaRing throws the error that says so.
  if (rings.empty() || std::abs(rings.front().elevation) > deg2rad(kRingElevationToleranceDeg))
    readSofaRing(path, sample_rate, 0.0);
  HrtfSet set = fromRing(rings.front(), grid_step_deg, path);
  for (size_t r = 1; r < rings.size(); ++r)
    set.elevated_.push_back(fromRing(rings[r], elevatedGridStepDeg(grid_step_deg), path));
  return set;
}

HrtfSet HrtfSet::fromRing(const HrirRing& ring, double grid_step_deg, const std::string& origin) {
  if (!(grid_step_deg > 0.0) || std::abs(360.0 / grid_step_deg - std::round(360.0 / grid_step_deg)) > 1e-9)
    throw std::invalid_argument("HrtfSet: grid_step_deg must be positive and divide 360");
  if (ring.azimuths.size() < 8 || ring.left.size() != ring.azimuths.size() ||
      ring.right.size() != ring.azimuths.size() || !std::is_sorted(ring.azimuths.begin(), ring.azimuths.end()) ||
      !(ring.sample_rate > 0.0) || ring.taps == 0 || !(ring.range > 0.0))
    throw sofaError(origin,
                    "need at least 8 measurements in ascending azimuth, a left and a right HRIR each, a "
                    "positive sample rate and source distance");
  for (size_t m = 0; m < ring.azimuths.size(); ++m)
    if (ring.left[m].size() != ring.taps || ring.right[m].size() != ring.taps)
      throw sofaError(origin, "HRIR " + std::to_string(m) + " is not " + std::to_string(ring.taps) + " taps long");
  HrtfSet set;
  set.sample_rate_ = ring.sample_rate;
  set.elevation_ = ring.elevation;
  set.taps_ = ring.taps;
  set.measured_range_ = ring.range;
  set.measured_left_ = ring.left;
  set.measured_right_ = ring.right;

  // Delay-aligned spectra on a 2x zero-padded DFT: shifting by up to taps samples never wraps
  // the response onto itself.
  set.aligned_fft_ = 2 * set.taps_;
  const size_t bins = set.aligned_fft_ / 2 + 1;
  for (size_t m = 0; m < ring.azimuths.size(); ++m) {
    set.measured_az_.push_back(ring.azimuths[m]);
    std::array<double, 2> delay{};
    std::array<std::vector<std::complex<double>>, 2> aligned;
    for (int ear = 0; ear < 2; ++ear) {
      const float* h = (ear == 0 ? ring.left[m] : ring.right[m]).data();
      delay[ear] = broadbandDelay(h, set.taps_, set.sample_rate_);
      aligned[ear] = realDft(h, set.taps_, set.aligned_fft_);
      applyDelay(aligned[ear], -delay[ear], set.aligned_fft_);
    }
    set.measured_delay_.push_back(delay);
    set.measured_aligned_.push_back(std::move(aligned));
  }

  // Where a measurement's delay does not align it with its neighbour (the shadowed ear near
  // 75-125 deg, whose response is several diffracted paths with no single delay), blending the
  // "aligned" remainders cancels worse than blending the responses themselves: per pair of
  // neighbours and ear, keep the blend whose two terms are more alike (larger in-phase
  // correlation). Leave-one-out on a 10-deg ring: without this choice the error above 1.5 kHz
  // reaches -3 dB there; with it, never worse than averaging, 10-50x better elsewhere.
  const size_t m_count = set.measured_az_.size();
  set.align_pair_.assign(m_count, {true, true});
  for (size_t m = 0; m < m_count; ++m) {
    const size_t next = (m + 1) % m_count;
    for (int ear = 0; ear < 2; ++ear) {
      const auto& a = set.measured_aligned_[m][ear];
      const auto& b = set.measured_aligned_[next][ear];
      const double shift = set.measured_delay_[next][ear] - set.measured_delay_[m][ear];
      std::complex<double> aligned_dot = 0.0, raw_dot = 0.0;
      Phasor rotation(-shift, set.aligned_fft_);
      for (size_t k = 0; k < bins; ++k, rotation.next()) {
        aligned_dot += a[k] * std::conj(b[k]);
        // Raw responses: H = A e^{-j w d}, so H_a conj(H_b) = A_a conj(A_b) e^{j w (d_b - d_a)}.
        raw_dot += a[k] * std::conj(b[k]) * rotation.value();
      }
      set.align_pair_[m][ear] = aligned_dot.real() >= raw_dot.real();
    }
  }

  // Convention check from the data: a source on the left (+90 deg) reaches the left ear first.
  size_t left_src = 0;
  for (size_t m = 1; m < set.measured_az_.size(); ++m)
    if (std::abs(angleDiff(set.measured_az_[m], kPi / 2)) < std::abs(angleDiff(set.measured_az_[left_src], kPi / 2)))
      left_src = m;
  if (!(set.measured_delay_[left_src][0] < set.measured_delay_[left_src][1]))
    throw sofaError(origin,
                    "for the source nearest +90 deg the left ear (receiver 0) does not lead: "
                    "azimuth or ear convention differs from SOFA's counter-clockwise azimuth");

  // Uniform grid in (-pi, pi], ascending.
  const size_t n = static_cast<size_t>(std::lround(360.0 / grid_step_deg));
  set.grid_step_ = deg2rad(grid_step_deg);
  HrirPair pair;
  for (size_t i = 0; i < n; ++i) {
    const double az = wrapAngle(-kPi + (i + 1) * set.grid_step_);
    set.azimuths_.push_back(az);
    set.interpolate(az, &pair);
    set.left_.push_back(pair.left);
    set.right_.push_back(pair.right);
    set.delay_left_.push_back(pair.delay_left);
    set.delay_right_.push_back(pair.delay_right);
  }
  return set;
}

size_t HrtfSet::nearestIndex(double azimuth_rad) const {
  const double k = std::round((wrapAngle(azimuth_rad) - azimuths_.front()) / grid_step_);
  const long n = static_cast<long>(azimuths_.size());
  return static_cast<size_t>(((static_cast<long>(k) % n) + n) % n);
}

void HrtfSet::interpolate(double azimuth_rad, HrirPair* out) const {
  // Bracketing measurements on the (wrapped) ring and the linear weight between them.
  const double az = wrapAngle(azimuth_rad);
  const size_t m = measured_az_.size();
  size_t hi =
      static_cast<size_t>(std::upper_bound(measured_az_.begin(), measured_az_.end(), az) - measured_az_.begin());
  const size_t i0 = (hi + m - 1) % m, i1 = hi % m;
  double span = wrapAngle(measured_az_[i1] - measured_az_[i0]);
  if (span <= 0.0) span += 2.0 * kPi;
  double w = (i0 == i1) ? 0.0 : wrapAngle(az - measured_az_[i0]) / span;
  if (w < 0.0) w += 2.0 * kPi / span;
  w = std::clamp(w, 0.0, 1.0);

  const size_t bins = aligned_fft_ / 2 + 1;
  std::vector<std::complex<double>> spectrum(bins);
  for (int ear = 0; ear < 2; ++ear) {
    const double d0 = measured_delay_[i0][ear], d1 = measured_delay_[i1][ear];
    const double delay = (1.0 - w) * d0 + w * d1;
    const auto& a0 = measured_aligned_[i0][ear];
    const auto& a1 = measured_aligned_[i1][ear];
    if (align_pair_[i0][ear]) {  // delay and aligned remainder interpolated separately
      for (size_t k = 0; k < bins; ++k) spectrum[k] = (1.0 - w) * a0[k] + w * a1[k];
      applyDelay(spectrum, delay, aligned_fft_);
    } else {  // the responses themselves (see load)
      Phasor delay0(d0, aligned_fft_), delay1(d1, aligned_fft_);
      for (size_t k = 0; k < bins; ++k, delay0.next(), delay1.next())
        spectrum[k] = (1.0 - w) * a0[k] * delay0.value() + w * a1[k] * delay1.value();
    }
    (ear == 0 ? out->left : out->right) = inverseRealDft(spectrum, aligned_fft_, taps_);
    (ear == 0 ? out->delay_left : out->delay_right) = delay;
  }
}

HrirPair HrtfSet::at(double azimuth_rad) const {
  HrirPair pair;
  interpolate(azimuth_rad, &pair);
  return pair;
}

HrtfBins HrtfSet::frequencyResponse(size_t i, size_t fft_size, size_t bin_lo, size_t bin_hi) const {
  if (fft_size < taps_ || bin_hi > fft_size / 2 || bin_lo > bin_hi)
    throw std::invalid_argument("HrtfSet::frequencyResponse: need fft_size >= taps and bin_lo <= bin_hi <= fft_size/2");
  const auto L = realDft(left_[i].data(), taps_, fft_size);
  const auto R = realDft(right_[i].data(), taps_, fft_size);
  HrtfBins out;
  out.left.assign(L.begin() + bin_lo, L.begin() + bin_hi + 1);
  out.right.assign(R.begin() + bin_lo, R.begin() + bin_hi + 1);
  return out;
}

}  // namespace binloc

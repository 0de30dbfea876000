#include "binloc/render/signal_source.h"

#include <cmath>
#include <stdexcept>

#include <algorithm>
#include <complex>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/real_dft.h"

namespace binloc {

WhiteNoiseSource::WhiteNoiseSource(double sample_rate, uint64_t seed, double rms)
    : rms_(rms), nyquist_(0.5 * sample_rate), rng_(seed), normal_(0.0, rms) {}

void WhiteNoiseSource::generate(float* out, size_t n) {
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(normal_(rng_));
}

double BandNoiseSource::Biquad::step(double x) {  // transposed direct form II
  const double y = b0 * x + z1;
  z1 = b1 * x - a1 * y + z2;
  z2 = b2 * x - a2 * y;
  return y;
}

BandNoiseSource::BandNoiseSource(double sample_rate, double centre_hz, double bandwidth_hz, uint64_t seed, double rms)
    : rms_(rms),
      low_(centre_hz - 0.5 * bandwidth_hz),
      high_(centre_hz + 0.5 * bandwidth_hz),
      sample_rate_(sample_rate),
      rng_(seed),
      normal_(0.0, 1.0) {
  if (!(low_ > 0.0) || !(high_ < 0.5 * sample_rate))
    throw std::invalid_argument("BandNoiseSource: band must lie within (0, Nyquist)");
  // 4th-order Butterworth = two biquads with Q = 1/(2 cos(pi/8)), 1/(2 cos(3 pi/8)) (RBJ
  // cookbook forms, which put the -3 dB point exactly at the cut-off).
  for (bool high_pass : {true, false}) {
    const double w0 = 2.0 * kPi * (high_pass ? low_ : high_) / sample_rate, cw = std::cos(w0);
    for (double q : {1.0 / (2.0 * std::cos(kPi / 8)), 1.0 / (2.0 * std::cos(3 * kPi / 8))}) {
      const double alpha = std::sin(w0) / (2.0 * q), a0 = 1.0 + alpha;
      Biquad s{};
      s.b0 = (high_pass ? (1.0 + cw) : (1.0 - cw)) / 2.0 / a0;
      s.b1 = (high_pass ? -(1.0 + cw) : (1.0 - cw)) / a0;
      s.b2 = s.b0;
      s.a1 = -2.0 * cw / a0;
      s.a2 = (1.0 - alpha) / a0;
      sections_.push_back(s);
    }
  }
  // Noise gain = sum of the squared impulse response (until it has died away).
  double energy = 0.0;
  for (size_t i = 0; i < static_cast<size_t>(4 * sample_rate); ++i) {
    const double h = filter(i == 0 ? 1.0 : 0.0);
    energy += h * h;
  }
  for (Biquad& s : sections_) s.z1 = s.z2 = 0.0;
  gain_ = rms_ / std::sqrt(energy);
}

double BandNoiseSource::filter(double x) {
  for (Biquad& s : sections_) x = s.step(x);
  return x;
}

double BandNoiseSource::spectralDensity(double frequency_hz) const {
  // Unit white noise has one-sided density 2/fs; the filter multiplies it by |B(e^jw)|^2.
  const std::complex<double> z = std::polar(1.0, -2.0 * kPi * frequency_hz / sample_rate_);  // z^-1
  double gain2 = gain_ * gain_;
  for (const Biquad& s : sections_)
    gain2 *= std::norm((s.b0 + s.b1 * z + s.b2 * z * z) / (1.0 + s.a1 * z + s.a2 * z * z));
  return gain2 * 2.0 / sample_rate_;
}

void BandNoiseSource::generate(float* out, size_t n) {
  for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(gain_ * filter(normal_(rng_)));
}

WavSource::WavSource(const AudioBuffer& audio, double sample_rate) : nyquist_(0.5 * sample_rate) {
  if (audio.frames() == 0) throw std::invalid_argument("WavSource: empty audio");
  if (std::abs(audio.sample_rate - sample_rate) > 1e-6)
    throw std::invalid_argument("WavSource: audio is at " + std::to_string(audio.sample_rate) + " Hz, renderer at " +
                                std::to_string(sample_rate) + " Hz (resample it)");
  samples_.resize(audio.frames());
  for (size_t i = 0; i < samples_.size(); ++i) {
    samples_[i] = audio.samples[i * static_cast<size_t>(audio.channels)];
    power_ += static_cast<double>(samples_[i]) * samples_[i];
  }
  power_ /= static_cast<double>(samples_.size());
  if (!(power_ > 0.0)) throw std::invalid_argument("WavSource: audio is silent");
  // Welch periodogram over the (looped) recording, scaled so that it integrates to power().
  const size_t n = 1024;
  density_.assign(n / 2 + 1, 0.0);
  std::vector<float> frame(n);
  const size_t frames = std::max<size_t>(1, samples_.size() / (n / 2));
  for (size_t f = 0; f < frames; ++f) {
    for (size_t i = 0; i < n; ++i)
      frame[i] =
          static_cast<float>(samples_[(f * n / 2 + i) % samples_.size()] * (0.5 - 0.5 * std::cos(2.0 * kPi * i / n)));
    const auto X = realDft(frame.data(), n, n);
    for (size_t k = 0; k < X.size(); ++k) density_[k] += std::norm(X[k]);
  }
  double total = 0.0;
  for (size_t k = 0; k < density_.size(); ++k) total += density_[k] * ((k == 0 || k == n / 2) ? 0.5 : 1.0);
  const double bin_hz = sample_rate / n;
  for (double& d : density_) d *= power_ / (total * bin_hz);
}

double WavSource::spectralDensity(double frequency_hz) const {
  const double bin_hz = 2.0 * nyquist_ / (2 * (density_.size() - 1));
  const size_t k =
      static_cast<size_t>(std::lround(std::clamp(frequency_hz / bin_hz, 0.0, double(density_.size() - 1))));
  return density_[k];
}

void WavSource::generate(float* out, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    out[i] = samples_[position_];
    position_ = (position_ + 1) % samples_.size();
  }
}

IntermittentSource::IntermittentSource(std::unique_ptr<SignalSource> inner, double sample_rate, double period_s,
                                       double duty)
    : inner_(std::move(inner)) {
  if (!inner_ || !(period_s > 0.0) || !(duty > 0.0 && duty <= 1.0))
    throw std::invalid_argument("IntermittentSource: need a source, period_s > 0 and duty in (0, 1]");
  period_samples_ = std::max<size_t>(1, static_cast<size_t>(std::lround(period_s * sample_rate)));
  on_samples_ = static_cast<size_t>(std::lround(duty * period_samples_));
  ramp_samples_ = std::min(static_cast<size_t>(std::lround(0.005 * sample_rate)), on_samples_ / 2);
}

void IntermittentSource::generate(float* out, size_t n) {
  inner_->generate(out, n);
  if (on_samples_ >= period_samples_) return;
  for (size_t i = 0; i < n; ++i) {
    double gate = 0.0;
    if (phase_ < on_samples_) {
      gate = 1.0;
      const size_t from_edge = std::min(phase_, on_samples_ - 1 - phase_);
      if (from_edge < ramp_samples_) gate = 0.5 - 0.5 * std::cos(kPi * (from_edge + 0.5) / ramp_samples_);
    }
    out[i] = static_cast<float>(out[i] * gate);
    phase_ = (phase_ + 1) % period_samples_;
  }
}

}  // namespace binloc

#pragma once
// Source signals for the binaural renderer: streaming, seeded, no allocation after construction.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include <boost/random/normal_distribution.hpp>

#include "binloc/io/wav.h"

namespace binloc {

class SignalSource {
 public:
  virtual ~SignalSource() = default;
  /// Writes the next n samples of the emitted signal.
  virtual void generate(float* out, size_t n) = 0;
  /// Mean power of the signal while it is on (sample units), used to set the SNR.
  virtual double power() const = 0;
  /// One-sided power spectral density at f (0 <= f <= Nyquist), power per Hz: its integral
  /// over [0, Nyquist] is power(). Sets the SNR through the HRTF's gain at each frequency.
  virtual double spectralDensity(double frequency_hz) const = 0;
};

/// The renderer's Gaussian generator: Boost's ziggurat normal distribution, 2.5 times faster
/// than libstdc++'s polar method (log and sqrt per pair); a simulated run draws about three per
/// stereo frame, 2.6 million for 20 s at 44.1 kHz.
using GaussianDistribution = boost::random::normal_distribution<double>;

/// Gaussian white noise of standard deviation `rms` (flat up to Nyquist).
class WhiteNoiseSource : public SignalSource {
 public:
  WhiteNoiseSource(double sample_rate, uint64_t seed, double rms = 0.1);
  void generate(float* out, size_t n) override;
  double power() const override { return rms_ * rms_; }
  double spectralDensity(double) const override { return rms_ * rms_ / nyquist_; }

 private:
  double rms_, nyquist_;
  std::mt19937_64 rng_;
  GaussianDistribution normal_;
};

/// Gaussian white noise through a band-pass filter (4th-order Butterworth high-pass at
/// centre - bandwidth/2 then 4th-order Butterworth low-pass at centre + bandwidth/2, -3 dB
/// edges), scaled to standard deviation `rms` exactly (the filter's noise gain is measured from
/// its impulse response at construction). The paper's source: centre 1 kHz, bandwidth 1 kHz.
class BandNoiseSource : public SignalSource {
 public:
  BandNoiseSource(double sample_rate, double centre_hz, double bandwidth_hz, uint64_t seed, double rms = 0.1);
  void generate(float* out, size_t n) override;
  double power() const override { return rms_ * rms_; }
  double spectralDensity(double frequency_hz) const override;
  double bandLowHz() const { return low_; }
  double bandHighHz() const { return high_; }

 private:
  struct Biquad {
    double b0, b1, b2, a1, a2, z1 = 0.0, z2 = 0.0;
    double step(double x);
  };
  double filter(double x);
  double rms_, low_, high_, sample_rate_, gain_ = 1.0;
  std::vector<Biquad> sections_;
  std::mt19937_64 rng_;
  GaussianDistribution normal_;
};

/// A recorded signal (channel 0 of a buffer at the renderer's rate), looped.
class WavSource : public SignalSource {
 public:
  /// Throws std::invalid_argument when the buffer is empty, silent or at another rate.
  WavSource(const AudioBuffer& audio, double sample_rate);
  void generate(float* out, size_t n) override;
  double power() const override { return power_; }
  /// Welch estimate (Hann, 1024-point frames) of the recording's spectrum, nearest bin.
  double spectralDensity(double frequency_hz) const override;

 private:
  std::vector<float> samples_;
  size_t position_ = 0;
  double power_ = 0.0, nyquist_;
  std::vector<double> density_;  ///< per bin of the Welch estimate
};

/// Switches another source on and off: on for duty * period, off for the rest, starting on,
/// with 5 ms raised-cosine ramps so the switching itself makes no click. The inner source runs
/// all the time (a continuous signal gated), power() is the inner power (the power while on).
class IntermittentSource : public SignalSource {
 public:
  IntermittentSource(std::unique_ptr<SignalSource> inner, double sample_rate, double period_s, double duty);
  void generate(float* out, size_t n) override;
  double power() const override { return inner_->power(); }
  double spectralDensity(double f) const override { return inner_->spectralDensity(f); }
  /// True if the sample about to be generated is in the "on" part (after ramps are ignored).
  bool on() const { return phase_ < on_samples_; }

 private:
  std::unique_ptr<SignalSource> inner_;
  size_t period_samples_, on_samples_, ramp_samples_, phase_ = 0;
};

}  // namespace binloc

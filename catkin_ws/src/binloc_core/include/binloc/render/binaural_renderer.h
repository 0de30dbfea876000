#pragma once
// A point source heard by a moving binaural head: what the two ears of the KEMAR receive.
//
// Signal path per ear e: the emitted signal s (a SignalSource) travels the true distance r(t)
// from the source to the head centre: delay r/c (fractional, 4-point Lagrange interpolation, so
// a moving source gets its Doppler shift; flat within 0.05 dB below 5 kHz, 0.8 dB down at
// 10 kHz at half-sample delays) and gain r_ref/r (spherical spreading, r_ref = 1 m by default;
// r is clamped at min_distance_m); then it is filtered by the HRIR of the current direction
// theta(t) = atan2(y, x) (linear blend of the two nearest grid HRIRs), and independent white
// Gaussian sensor noise is added. The HRIRs are the far-field ones of the HRTF set (KEMAR:
// measured at 1.4 m); near-field effects are not modelled.
//
// Time variation without clicks: the direction and distance are updated every `block` samples;
// within a block the output is a linear crossfade from the previous block's HRIR to the new one,
// and the delay and gain are interpolated per sample.
//
// SNR definition: snr_db = 10 log10(P_s / s_n^2), where s_n^2 is the noise variance per ear and
// P_s is the mean power over both ears of the source's contribution at the ears for the source
// at r_ref straight ahead (azimuth 0): P_s = integral over [0, Nyquist] of
// S(f) * mean_ears |H_e(0, f)|^2 df, with S the source's spectral density (exact for the noise
// sources, a Welch estimate for a recording). The noise level is therefore fixed: a farther
// source gives a lower SNR (1/r^2 in power). Note the MIT KEMAR HRIRs carry the measurement
// loudspeaker's weak response below 1 kHz (|H|^2 ~ 0.1 at 500 Hz, ~ 10 at 2.5 kHz).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "binloc/hrtf/hrtf_set.h"
#include "binloc/render/signal_source.h"

namespace binloc {

struct RendererParams {
  double snr_db = 20.0;           ///< see the SNR definition above; +inf: no noise
  uint64_t noise_seed = 1;        ///< seed of the sensor noise (the source has its own)
  double speed_of_sound = 343.0;  ///< m/s
  double reference_distance_m = 1.0;
  double min_distance_m = 0.1;   ///< gain clamp: 1/r is not followed closer than this
  double max_distance_m = 30.0;  ///< propagation delay line length
  size_t block = 32;             ///< direction update period, samples
};

class BinauralRenderer {
 public:
  /// `sample_rate` must equal hrtf.sampleRate(). Throws std::invalid_argument otherwise or on
  /// bad parameters. The HRTF set must outlive the renderer.
  BinauralRenderer(const HrtfSet& hrtf, double sample_rate, std::unique_ptr<SignalSource> source,
                   const RendererParams& params = {});

  /// Renders `frames` interleaved stereo frames (left first) while the source, in the head
  /// frame, moves linearly from `source_in_head_start` to `source_in_head_end` (metres).
  /// Streams across calls (delay line, filter history and crossfade state are kept). No heap
  /// allocation. Positions farther than max_distance_m are clamped to it for the delay.
  void render(const Eigen::Vector2d& source_in_head_start, const Eigen::Vector2d& source_in_head_end,
              float* interleaved_out, size_t frames);

  /// Noise standard deviation per ear (sample units) that realises params.snr_db.
  double noiseStd() const { return noise_std_; }
  const RendererParams& params() const { return params_; }

 private:
  void setHrir(double azimuth, std::vector<float>* left_reversed, std::vector<float>* right_reversed) const;
  void prime();

  const HrtfSet& hrtf_;
  double sample_rate_;
  std::unique_ptr<SignalSource> source_;
  RendererParams params_;
  double noise_std_ = 0.0;
  size_t taps_;

  // Emitted signal history (ring, power-of-two length) for the propagation delay.
  std::vector<float> emitted_;
  size_t emitted_mask_, emitted_pos_ = 0;  ///< index of the next emitted sample
  // Delayed, attenuated signal at the head centre: taps-1 samples of history then one block.
  std::vector<float> at_head_;
  std::vector<float> block_scratch_;  ///< one block of the emitted signal
  // HRIRs (time-reversed for a forward dot product) of the previous and the current block.
  std::vector<float> old_left_, old_right_, new_left_, new_right_;
  double old_azimuth_ = 0.0, old_distance_ = 0.0;
  bool primed_ = false;
  std::mt19937_64 noise_rng_;
  GaussianDistribution normal_;
};

}  // namespace binloc

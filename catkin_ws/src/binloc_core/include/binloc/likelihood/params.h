#pragma once
// Parameters of the stage-1 azimuth pseudo-likelihood and activity detector.
#include <cstddef>
#include <string>
#include <vector>

#include "binloc/common/param_table.h"

namespace binloc {

enum class StftWindow { kHann, kRectangular };

struct LikelihoodParams {
  /// Analysis window, s: one likelihood per window (0.05 s = the 20 Hz filter rate).
  double window_s = 0.05;
  /// STFT frame length and hop, s, rounded to whole samples at the audio rate (so one parameter
  /// file serves a 16 kHz card and a 96 kHz one). Default: 1500 and 669 samples at 44.1 kHz, two
  /// 34 ms Hann frames overlapping by 55% that span the 50 ms window (1500 + 669 + the alignment
  /// margin below = 2205); every rate from 16 to 96 kHz rounds them to two frames in the window.
  /// Long frames matter: the model Y = H S per bin is exact only for frames much longer than the
  /// interaural delay (the Hann window's slope weights a delay d by a relative error of about
  /// (pi d / N)^2, i.e. -26 dB for 0.45 ms at N = 1024); measured on rendered KEMAR sources the
  /// noise-free azimuth spread at 60 deg drops from 0.20 deg RMS (1024/512) to 0.15 deg.
  double frame_s = 1500.0 / 44100.0;
  double hop_s = 669.0 / 44100.0;
  /// Realign the two ears' frames by the ITD of a first-pass best direction before the final
  /// likelihood (see AzimuthEstimator::realign); the frames then keep half the largest
  /// ITD (~15 samples for KEMAR at 44.1 kHz) free at each end of the window, hence 1500 + 669 +
  /// 2 x 15 + slack = 2205.
  bool interaural_alignment = true;
  StftWindow window = StftWindow::kHann;
  /// Analysis band, Hz. Default: the paper's source (white noise through a 1 kHz wide band-pass
  /// centred on 1 kHz), which is also where speech has most of its energy (first formant and the
  /// lower second formant) and where the interaural phase is unambiguous. Up to 3 kHz speech
  /// converges faster (independent scenes, espeak-ng speech at 20 dB, 10 seeds: time to -4 nats
  /// 7.5 s against 9.3 s, final range error 0.5 % against 1.1 %, azimuth 0.11 against 0.15 deg)
  /// and so reaches, in one of the 10, the filter's known failure at the switch from rotation to
  /// translation; it costs 1.8 to 2.7 times the time per window with the elevated rings (0.18 to
  /// 0.27 ms CPU, likelihood_bench: at or over stage 1's 0.2 ms budget), and the paper's band noise gains nothing: the
  /// default stays.
  double band_low_hz = 500.0;
  double band_high_hz = 1500.0;
  /// Largest fraction of a window's samples (both ears) that may be clipped (clipping.h); a
  /// window with more is refused like one holding NaN or Inf: its interaural cues are the
  /// clipping's. 1 accepts every window.
  double max_clipped_fraction = 0.05;
  /// Elevation range of the source, deg (the HRTF set's rings in it: HrtfSet::load's
  /// elevations, elevationsDeg()): the likelihood is marginalised over it (elevation_marginal.h),
  /// so that a talker above or below the ears is placed right in azimuth. The horizontal ring
  /// is always used; min = max = 0 is the horizontal model alone (the seed paper's), the
  /// default: with the filter's model-mismatch adaptation a talker up to 30 deg above the ears is
  /// already within 3 deg, while the marginal over -20..+40 flattens the likelihood of a head
  /// whose elevated rings sound alike (a rigid sphere: 0.02 -> 5 deg) and lets an in-band
  /// interferer pull harder (2.6 -> 5 deg); it gains on KEMAR-like heads (30 deg up: 2.6 ->
  /// 0.5 deg). Scenes, 10 seeds: bench/scenes/monte_carlo.py with --params.
  double elevation_min_deg = 0.0;
  double elevation_max_deg = 0.0;
  /// Spacing of the rings in that range, deg (the MIT KEMAR measured every 10 deg).
  double elevation_step_deg = 10.0;
  /// Probability that a noise-only window is declared active.
  double false_alarm_rate = 1e-3;
  /// Exponential forgetting factor of the noise variance, per inactive window (0 < a <= 1).
  double noise_adaptation = 0.05;
  /// Initial noise variance per ear, in sample units (float samples squared). <= 0: estimated
  /// from the first valid window's residual (the part of both ears' spectra that no direction
  /// explains, which under the model is noise only, whether a source is on or not).
  double initial_noise_variance = 0.0;
  /// Forgetting factor of the noise's interaural cross-spectrum shape (per band bin: the
  /// spectrum and the coherence between the ears, see noise_model.h), per noise-only window.
  /// 0: the noise is taken as white and independent between the ears (the paper's model).
  double noise_shape_adaptation = 0.01;
  /// Upper bound of the learnt interaural coherence of the noise (< 1: the whitening stays finite
  /// for a fully coherent noise).
  double noise_max_coherence = 0.99;
  /// The first windows of this duration after start-up (or reset) are noise by declaration: the
  /// estimator listens to the room, learns its noise (a radio, a fan, babble: whatever is there
  /// then becomes part of the noise and stops pulling the estimate) and reports no activity.
  double noise_learning_s = 0.0;
  /// Re-learn the noise level when the part of the windows that no direction explains (the
  /// residual, noise only under the model) stays this many times above what the noise model
  /// predicts behind a source (averaged over ~5 windows): the noise got louder while every window
  /// looked active, which would otherwise never be learnt (or a loud source's misfit to the model
  /// outweighs the noise: the likelihood then counts it as noise).
  double noise_relearn_ratio = 1.5;
  /// CUSUM threshold of the noise change detector on noise-only windows (the detection
  /// statistic standardised by its null law, drift 0.5): above it the noise shape is re-learnt
  /// from scratch (the statistics changed, e.g. babble started).
  double noise_change_threshold = 10.0;
  /// Number of likelihood peaks reported (the front/back pair needs 2).
  size_t max_peaks = 4;
  /// Noise-only windows simulated at construction to calibrate the detector's null law, and
  /// their seed (deterministic). ~7.6 us each (44.1 kHz defaults). Over 40 seeds the fitted
  /// law's false-alarm rate at 1e-3 (measured on 150000 noise windows through process()) was
  /// 0.50-1.60 times the parameter with 2000 windows (log standard deviation 0.29) and
  /// 0.53-1.35 with 4000 (0.23): the skewness estimate limits it.
  size_t calibration_windows = 4000;
  unsigned calibration_seed = 20130614;

  /// The elevations of the range, deg, from elevation_min_deg every elevation_step_deg: the
  /// rings to load (HrtfSet::load).
  std::vector<double> elevationsDeg() const;
  /// Empty when the parameters are consistent, else a one-line message naming the parameter.
  std::string validate() const;
  /// The `likelihood` section of a parameter file (`window` is "hann" or "rectangular").
  static const ParamTable<LikelihoodParams>& table();
};

}  // namespace binloc

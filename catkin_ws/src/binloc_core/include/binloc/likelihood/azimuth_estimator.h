#pragma once
// Stage 1: short-term azimuth pseudo-likelihood and source activity detection from the STFT of
// both ears (Portello, Danes, Argentieri & Pledel, IROS 2013; the seed paper's [15]).
//
// Model per frame t and bin f of the analysis band: Y(t,f) = H(theta,f) S(t,f) + N(t,f), with
// Y, H in C^2 (left, right), S the unknown source spectrum, N circular white Gaussian noise,
// independent between ears, of variance s2 per bin. The log-likelihood of (theta, S) is
//   -(1/s2) sum_{t,f} |Y - H S|^2 + const.
// Separation property: for fixed theta it is maximised by S = H^H Y / |H|^2 in each bin
// independently (least squares on one complex unknown), and what is left is the part of Y
// orthogonal to H. With H_perp = (-conj(H_R), conj(H_L)) (orthogonal to H, same norm):
//   |Y - H S_ml|^2 = |H_perp^H Y|^2 / |H|^2 = |Y_L H_R - Y_R H_L|^2 / (|H_L|^2 + |H_R|^2),
// so the concentrated ("pseudo") log-likelihood is
//   L(theta) = -(1/s2) sum_{t,f} |Y_L H_R(theta) - Y_R H_L(theta)|^2 / (|H_L|^2 + |H_R|^2),
// which depends on H only through the interaural transfer function H_L / H_R (scaling both ears
// by a common filter, e.g. propagation, cancels). Since |Y|^2 = |H^H Y|^2/|H|^2 + residual,
// maximising L also maximises the energy captured by direction theta,
//   C(theta) = (1/s2) sum_{t,f} |H^H Y|^2 / |H|^2,
// which is the activity statistic. Under noise only, for a fixed theta each term is |CN(0,1)|^2
// = Exp(1) (2 real degrees of freedom, chi-square(2)/2), so C ~ Gamma(K, 1) = chi-square(2K)/2
// for K independent (t,f) bins. The STFT's window and overlap correlate neighbouring bins; the
// fixed-direction law matches the exact mean and variance of C under noise only (computed from
// the window) with a gamma law (Satterthwaite), which reduces to Gamma(K, 1) for a rectangular
// window without overlap. The detector's statistic is C at the BEST direction, a maximum over
// directions, whose law is calibrated at construction (see calibrateNullLaw): a gamma law
// shifted to match its first three moments.
//
// Noise that is not white or not independent between the ears (babble, a fan, an interferer
// learnt as noise): the model above holds for the whitened data, with the noise's interaural
// cross-spectrum learnt while no source is active (noise_model.h); L, C and the null law are
// then those of the whitened bins, and for white independent noise exactly the above.
#include <complex>
#include <cstddef>
#include <vector>

#include <Eigen/Dense>
#include <fftw3.h>

#include "binloc/hrtf/hrtf_set.h"
#include "binloc/likelihood/clipping.h"
#include "binloc/likelihood/noise_model.h"
#include "binloc/likelihood/elevation_marginal.h"
#include "binloc/likelihood/params.h"
#include "binloc/likelihood/stft_noise_law.h"

namespace binloc {

struct WindowResult {
  std::vector<double> azimuth;         ///< grid azimuths, rad (the HRTF grid)
  std::vector<double> log_likelihood;  ///< L(theta) on the grid, shifted so that its max is 0
  /// Argmax of L refined between grid points, rad: for the Hann window on L of the STFT model
  /// corrected to second order in the HRIR length (see AzimuthEstimator::correctedResidual)
  double best_azimuth = 0.0;
  /// Elevation of the best direction, rad: the ring of the HRTF set (LikelihoodParams'
  /// elevation range) whose direction explains the window best; 0 with the horizontal ring alone.
  double best_elevation = 0.0;
  std::vector<double> peak_azimuth;         ///< local maxima of L (refined), strongest first (= best_azimuth), rad
  std::vector<double> peak_log_likelihood;  ///< L at those peaks (<= 0)
  bool valid = false;                       ///< false: non-finite samples, a silent (all-zero) window, or no
                                            ///< energy in the analysis band (a DC offset alone); the
                                            ///< likelihood is then flat, no peaks, inactive, noise kept
  /// Refused because more than max_clipped_fraction of its samples were clipped (valid false).
  bool clipped = false;
  bool active = false;          ///< statistic > threshold: a source is present
  double statistic = 0.0;       ///< C(best azimuth) in units of the noise variance per bin, on the
                                ///< frame grid (before the interaural realignment)
  double threshold = 0.0;       ///< detection threshold on the statistic (false-alarm rate)
  double noise_variance = 0.0;  ///< current noise variance per ear, sample units (after update)
  bool noise_changed = false;   ///< the noise statistics changed: the noise model is re-learnt
  /// K_eff / K <= 1: the window and the overlap correlate the K (t,f) bins, which carry the
  /// information of K_eff independent ones (Satterthwaite dof of the fixed-direction law).
  /// log_likelihood * information_scale is the magnitude-adjusted (composite-likelihood)
  /// log-likelihood, whose curvature is not over-confident; a constant of the estimator.
  double information_scale = 1.0;
  /// Interaural realignment d of the frames used for the likelihood, samples (see
  /// LikelihoodParams::interaural_alignment): left frames floor(d/2) earlier, right d - floor(d/2) later.
  int alignment_samples = 0;
};

class AzimuthEstimator {
 public:
  /// `sample_rate` must equal hrtf.sampleRate() (load the HRTF at the audio rate or resample
  /// the audio). Throws std::invalid_argument on a rate mismatch or invalid params.
  AzimuthEstimator(const HrtfSet& hrtf, double sample_rate, const LikelihoodParams& params = {});
  ~AzimuthEstimator();
  AzimuthEstimator(const AzimuthEstimator&) = delete;
  AzimuthEstimator& operator=(const AzimuthEstimator&) = delete;

  /// Processes one analysis window of windowFrames() interleaved stereo frames (left first).
  /// No heap allocation (real-time safe). The result is owned by the estimator and valid until
  /// the next call. Throws std::invalid_argument if frames != windowFrames().
  const WindowResult& process(const float* interleaved_stereo, size_t frames);

  size_t windowFrames() const { return window_frames_; }
  /// STFT frame length and hop, samples: frame_s and hop_s rounded at the audio rate.
  size_t frameLength() const { return frame_length_; }
  size_t hop() const { return hop_; }
  size_t bins() const { return bin_hi_ - bin_lo_ + 1; }  ///< STFT bins in the band
  size_t framesPerWindow() const { return stft_frames_; }
  /// Start of the first frame in the window, samples (room for the interaural realignment).
  size_t frameMargin() const { return margin_; }
  /// Law of the statistic under noise only, calibrated at construction: location +
  /// Gamma(shape, scale) (Pearson type III: mean location + shape scale, variance shape scale^2).
  double nullLocation() const { return null_location_; }
  double nullShape() const { return null_shape_; }
  double nullScale() const { return null_scale_; }
  /// Analytic gamma law of the energy captured by one FIXED direction under noise only
  /// (exactly Gamma(K, 1) for independent bins); the statistic's law lies above it.
  double fixedDirectionShape() const { return fixed_shape_; }
  double fixedDirectionScale() const { return fixed_scale_; }
  /// Forgets the noise estimate (level and cross-spectrum: back to the initial strategy).
  void reset();
  /// The noise model: the learnt interaural cross-spectrum's whitening.
  const NoiseModel& noiseModel() const { return noise_; }
  const LikelihoodParams& params() const { return params_; }

 private:
  double analyse(const float* interleaved_stereo, int shift);
  double realign(const float* interleaved_stereo, Eigen::Index& best, double total);
  void addFrame(const std::complex<double>* left, const std::complex<double>* right, int shift);
  double correctedResidual(const std::complex<double>* model, int shift) const;
  double blendedResidual(size_t centre, double mu);
  double refineCorrected(size_t best);
  void computeFixedDirectionLaw(const StftNoiseLaw& law);
  void calibrateNullLaw(const StftNoiseLaw& law);
  void findPeaks();
  void rebuildWeights();
  void whiten();
  double initialNoiseVariance(double captured, double total, double min_residual) const;
  void learnNoise(const WindowResult& r, double total, double min_residual);

  LikelihoodParams params_;
  double sample_rate_;
  /// The directions of the likelihood: the HRTF grid, then the elevated rings in range.
  ElevationMarginal directions_;
  size_t frame_length_, hop_, window_frames_, stft_frames_, bin_lo_, bin_hi_;
  double window_energy_;  ///< sum of squared window samples: noise variance per bin / per sample
  std::vector<double> window_;
  double* frame_ = nullptr;           ///< fftw_malloc'd frame_length_ reals
  fftw_complex* spectrum_ = nullptr;  ///< fftw_malloc'd frame_length_/2+1 bins
  fftw_plan plan_ = nullptr;

  // Per direction (directions_: every ring of the elevation range) and band bin: capture weights under the noise
  // model's whitening Q
  // (|H_L|^2, |H_R|^2, 2 Re c, -2 Im c) / (H^H Q H), c = conj(H_L) H_R, laid out as one row per
  // direction so that the captured energy W * [M_LL; M_RR; Re M_LR; Im M_LR] (M = Q S Q per bin,
  // see noise_model.h) is one matrix-vector product. Rebuilt when Q is renewed.
  Eigen::MatrixXd weights_;
  Eigen::VectorXd cross_spectra_;                             ///< per-window sums over frames, 4 * bins()
  Eigen::VectorXd products_;                                  ///< Q S Q per bin, 4 * bins()
  Eigen::VectorXd noise_spectra_;                             ///< the first pass's cross_spectra_ (for learning)
  Eigen::VectorXd residual_;                                  ///< per direction, whitened
  double whitened_total_ = 0.0;                               ///< sum_f tr(Q S) of the last analyse()
  std::vector<size_t> peak_index_;                            ///< scratch for peak search, capacity = grid size
  std::vector<std::complex<double>> left_bins_, right_bins_;  ///< one frame's band bins per ear
  /// Per ear, the last analyse() pass's band spectra under the window and under its first and
  /// second derivatives (frames x bins each), for the model correction (Hann window only).
  std::vector<std::complex<double>> band_[2], slope_[2], curvature_[2];
  /// Per direction g: H_L, H_R, H_1L, H_1R, H_2L, H_2R on the band bins, blocks of bins() at
  /// 6 g + {0..5}.
  std::vector<std::complex<double>> model_;
  std::vector<std::complex<double>> blend_;  ///< one direction's 6 blocks, blended (scratch)
  bool corrected_ = false;                   ///< refine the argmax on the second-order model (Hann window)
  std::vector<double> itd_samples_;          ///< per direction
  int max_shift_ = 0, alignment_ = 0;
  size_t margin_ = 0;                           ///< frame grid offset, samples
  std::vector<std::complex<double>> rotation_;  ///< e^{j w_f d} per band bin f and shift d
  size_t rotation_stride_ = 1;

  double fixed_shape_ = 0.0, fixed_scale_ = 1.0;
  double null_location_ = 0.0, null_shape_ = 0.0, null_scale_ = 1.0, threshold_ = 0.0;
  double noise_variance_bin_ = 0.0;  ///< level s2 of the whitened noise per bin; <= 0: not yet initialised
  NoiseModel noise_;
  size_t learning_windows_ = 0;  ///< noise_learning_s in windows
  size_t windows_seen_ = 0;      ///< valid windows since reset (for the learning period and 1/n weights)
  double residual_ratio_ = 1.0;  ///< average residual over its noise-model prediction (level re-learning)
  double change_cusum_ = 0.0;    ///< change detector on noise-only windows
  WindowResult result_;
};

}  // namespace binloc

#include "binloc/likelihood/azimuth_estimator.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/real_dft.h"
#include "binloc/likelihood/elevation_marginal.h"
#include "binloc/likelihood/gamma_law.h"
#include "binloc/likelihood/stft_noise_law.h"

namespace binloc {
namespace {

using cd = std::complex<double>;

// Vertex offset, in grid steps within [-0.5, 0.5], of the parabola through three samples.
double parabolicOffset(double left, double centre, double right) {
  const double denom = left - 2.0 * centre + right;
  if (!(denom < 0.0)) return 0.0;
  return std::clamp(0.5 * (left - right) / denom, -0.5, 0.5);
}

// Value of that parabola at its vertex.
double parabolicPeak(double left, double centre, double right, double offset) {
  return centre - 0.25 * (left - right) * offset;
}

}  // namespace

AzimuthEstimator::AzimuthEstimator(const HrtfSet& hrtf, double sample_rate, const LikelihoodParams& params)
    : params_(params),
      sample_rate_(sample_rate),
      directions_(hrtf, deg2rad(params.elevation_min_deg), deg2rad(params.elevation_max_deg)) {
  const std::string problem = params_.validate();
  if (!problem.empty()) throw std::invalid_argument("AzimuthEstimator: " + problem);
  if (std::abs(sample_rate - hrtf.sampleRate()) > 1e-6)
    throw std::invalid_argument("AzimuthEstimator: audio at " + std::to_string(sample_rate) + " Hz but HRTF at " +
                                std::to_string(hrtf.sampleRate()) + " Hz (resample one of them)");
  frame_length_ = static_cast<size_t>(std::lround(params_.frame_s * sample_rate));
  hop_ = std::max<size_t>(1, static_cast<size_t>(std::lround(params_.hop_s * sample_rate)));
  const size_t n = frame_length_;
  const std::string at_rate = " samples at " + formatNumber(sample_rate) + " Hz";
  if (n < std::max<size_t>(16, hrtf.taps()))
    throw std::invalid_argument("AzimuthEstimator: frame_s (" + formatNumber(params_.frame_s) +
                                " s = " + std::to_string(n) + at_rate + ") must hold the HRIR (" +
                                std::to_string(hrtf.taps()) + " taps) and 16 samples; raise frame_s");
  window_frames_ = static_cast<size_t>(std::lround(params_.window_s * sample_rate));
  // Realignment room: the frames keep half the largest ITD of the directions free at both ends.
  double max_itd = 0.0;
  for (size_t d = 0; d < directions_.directions(); ++d) {
    itd_samples_.push_back(directions_.ring(directions_.ringOf(d)).itd(directions_.indexInRing(d)) * sample_rate);
    max_itd = std::max(max_itd, std::abs(itd_samples_.back()));
  }
  max_shift_ = params_.interaural_alignment ? static_cast<int>(std::ceil(max_itd)) : 0;
  margin_ = static_cast<size_t>((max_shift_ + 1) / 2);
  if (window_frames_ < n + 2 * margin_)
    throw std::invalid_argument("AzimuthEstimator: window_s (" + formatNumber(params_.window_s) +
                                " s = " + std::to_string(window_frames_) + at_rate +
                                ") is shorter than one STFT frame, frame_s (" + std::to_string(n) + at_rate +
                                "), plus the interaural alignment margin (2 x " + std::to_string(margin_) +
                                "); raise window_s or lower frame_s");
  stft_frames_ = (window_frames_ - 2 * margin_ - n) / hop_ + 1;
  bin_lo_ = static_cast<size_t>(std::ceil(params_.band_low_hz * n / sample_rate));
  // The DC and Nyquist bins are real: not complex degrees of freedom (and the window's 3-term
  // spectra in analyse() read one bin either side of the band).
  bin_hi_ = std::min(n / 2 - 1, static_cast<size_t>(std::floor(params_.band_high_hz * n / sample_rate)));
  bin_lo_ = std::max<size_t>(bin_lo_, 1);
  if (bin_hi_ < bin_lo_) throw std::invalid_argument("AzimuthEstimator: analysis band holds no STFT bin");

  window_.resize(n);
  window_energy_ = 0.0;
  for (size_t i = 0; i < n; ++i) {
    // Periodic Hann: overlapping frames at hop n/2 add up to a constant.
    window_[i] = params_.window == StftWindow::kHann ? 0.5 - 0.5 * std::cos(2.0 * kPi * i / n) : 1.0;
    window_energy_ += window_[i] * window_[i];
  }
  frame_ = static_cast<double*>(fftw_malloc(sizeof(double) * n));
  spectrum_ = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * (n / 2 + 1)));
  // FFTW_ESTIMATE: FFTW_MEASURE's plan is faster per transform (4.0 against 5.3 us at n = 1500,
  // ~10 us per window), but planning it costs ~0.18 s, the savings of ~17000 windows (14 min).
  plan_ = withFftwPlanner([&] { return fftw_plan_dft_r2c_1d(static_cast<int>(n), frame_, spectrum_, FFTW_ESTIMATE); });

  const size_t k = bins(), grid = hrtf.size(), directions = directions_.directions();
  weights_.resize(static_cast<Eigen::Index>(directions), static_cast<Eigen::Index>(4 * k));
  corrected_ = params_.window == StftWindow::kHann;  // the exact w', w'' spectra below need Hann
  model_.resize(6 * directions * k);
  // H_m = sum_l l^m h(l) e^{-j w l} (m = 0, 1, 2) of both ears on the band bins: one complex
  // FFT per m carries both ears, x = h_L + j h_R, H_L(k) = (X(k) + conj X(N-k)) / 2 and
  // H_R(k) = (X(k) - conj X(N-k)) / 2j.
  fftw_complex* packed = fftw_alloc_complex(n);
  fftw_complex* packed_bins = fftw_alloc_complex(n);
  const fftw_plan model_plan = withFftwPlanner(
      [&] { return fftw_plan_dft_1d(static_cast<int>(n), packed, packed_bins, FFTW_FORWARD, FFTW_ESTIMATE); });
  // The HRIRs (taps <= N) are zero-padded. fftw_complex is double[2]: fill the n pairs as 2n
  // doubles (indexing packed[0] past its 2 elements is undefined behaviour, UBSan says so).
  std::fill_n(reinterpret_cast<double*>(packed), 2 * n, 0.0);
  for (size_t g = 0; g < directions; ++g) {
    const HrtfSet& ring = directions_.ring(directions_.ringOf(g));
    const std::vector<float>&left = ring.left(directions_.indexInRing(g)),
          &right = ring.right(directions_.indexInRing(g));
    for (size_t m = 0; m < 3; ++m) {
      for (size_t l = 0; l < ring.taps(); ++l) {
        const double weight = m == 0 ? 1.0 : (m == 1 ? static_cast<double>(l) : static_cast<double>(l * l));
        packed[l][0] = weight * left[l];
        packed[l][1] = weight * right[l];
      }
      fftw_execute(model_plan);
      for (size_t f = 0; f < k; ++f) {
        const size_t b = bin_lo_ + f;
        const cd x(packed_bins[b][0], packed_bins[b][1]), mirror(packed_bins[n - b][0], -packed_bins[n - b][1]);
        model_[(6 * g + 2 * m) * k + f] = 0.5 * (x + mirror);
        model_[(6 * g + 2 * m + 1) * k + f] = cd(0.0, -0.5) * (x - mirror);
      }
    }
  }
  withFftwPlanner([&] { fftw_destroy_plan(model_plan); });
  fftw_free(packed);
  fftw_free(packed_bins);
  cross_spectra_.setZero(static_cast<Eigen::Index>(4 * k));
  products_.setZero(static_cast<Eigen::Index>(4 * k));
  noise_spectra_.setZero(static_cast<Eigen::Index>(4 * k));
  noise_ = NoiseModel(k, params_.noise_shape_adaptation, params_.noise_max_coherence);
  learning_windows_ = static_cast<size_t>(std::lround(params_.noise_learning_s / params_.window_s));
  residual_.setZero(static_cast<Eigen::Index>(directions));
  peak_index_.reserve(grid);
  left_bins_.assign(k, 0.0);
  right_bins_.assign(k, 0.0);
  blend_.assign(6 * k, 0.0);
  for (int ear = 0; ear < 2; ++ear) {
    band_[ear].assign(stft_frames_ * k, 0.0);
    slope_[ear].assign(stft_frames_ * k, 0.0);
    curvature_[ear].assign(stft_frames_ * k, 0.0);
  }
  rotation_stride_ = static_cast<size_t>(2 * max_shift_ + 1);
  for (size_t f = 0; f < k; ++f)
    for (int d = -max_shift_; d <= max_shift_; ++d)
      rotation_.push_back(std::polar(1.0, 2.0 * kPi * static_cast<double>(bin_lo_ + f) * d / static_cast<double>(n)));

  rebuildWeights();  // white (Q = I): the null-law calibration below assumes it
  result_.azimuth = hrtf.azimuths();
  result_.log_likelihood.assign(grid, 0.0);
  result_.peak_azimuth.reserve(params_.max_peaks);
  result_.peak_log_likelihood.reserve(params_.max_peaks);
  const StftNoiseLaw noise_law = stftNoiseLaw(window_, hop_, stft_frames_, bin_lo_, bin_hi_);
  computeFixedDirectionLaw(noise_law);
  result_.information_scale = fixed_shape_ / static_cast<double>(k * stft_frames_);
  calibrateNullLaw(noise_law);
  reset();
}

AzimuthEstimator::~AzimuthEstimator() {
  withFftwPlanner([this] { fftw_destroy_plan(plan_); });
  fftw_free(frame_);
  fftw_free(spectrum_);
}

void AzimuthEstimator::reset() {
  noise_variance_bin_ = params_.initial_noise_variance > 0.0 ? params_.initial_noise_variance * window_energy_ : 0.0;
  noise_.reset();
  rebuildWeights();
  windows_seen_ = 0;
  residual_ratio_ = 1.0;
  change_cusum_ = 0.0;
}

// Capture weights of every grid direction under the noise model's current whitening, column by
// column (the matrix is column-major: a row at a time cost 4x more, ~250 us on a 1-degree grid).
void AzimuthEstimator::rebuildWeights() {
  const size_t k = bins();
  const auto kk = static_cast<Eigen::Index>(k);
  for (size_t f = 0; f < k; ++f) {
    const auto column = static_cast<Eigen::Index>(f);
    for (Eigen::Index g = 0; g < weights_.rows(); ++g) {
      const cd* h = model_.data() + 6 * static_cast<size_t>(g) * k;
      const Eigen::Vector4d w = noise_.captureWeights(f, h[f], h[k + f]);
      for (Eigen::Index c = 0; c < 4; ++c) weights_(g, c * kk + column) = w[c];
    }
  }
}

// Null law of the statistic: under white noise of variance s2 per sample the band STFT
// coefficients X(t,k) of one ear are Gaussian with covariance s2 G, G = stftNoiseLaw(...)
// (diagonal sum w^2). C = sum |z|^2 over the K band bins with z = u^H Y / sqrt(s2 sum w^2),
// u = H/|H| a unit vector that varies slowly with frequency (u_k^H u_k' ~ 1 where G is not
// negligible, i.e. for neighbouring bins), so E[C] = K and Var[C] = sum_{b,b'} |G_bb'|^2 /
// (sum w^2)^2. A gamma law with that mean and variance (shape K^2/Var, scale Var/K) is the
// Satterthwaite approximation; for uncorrelated bins Var = K and it is exactly Gamma(K, 1).
void AzimuthEstimator::computeFixedDirectionLaw(const StftNoiseLaw& law) {
  const double mean = static_cast<double>(bins() * stft_frames_);
  const double variance = law.covariance.cwiseAbs2().sum() / (window_energy_ * window_energy_);
  fixed_shape_ = mean * mean / variance;
  fixed_scale_ = variance / mean;
}

// The statistic is the captured energy of the BEST direction, a maximum over a continuum of
// correlated gamma variables: larger than any fixed direction's (on the KEMAR ring and the
// default band, by ~11 on a mean of K = 70), without a closed form. Its null law is therefore
// calibrated once, here, by simulation: noise-only windows of unit variance (fixed seed,
// deterministic) analysed exactly as process() computes the statistic. A shifted gamma law
// (Pearson type III) is fitted to the statistic's mean, variance and skewness; the threshold is
// its upper quantile at the false-alarm rate. The maximum's right tail is heavier than a gamma
// law's with the same mean and variance (skewness 0.38 against 0.28 on KEMAR): fitting two
// moments only put the threshold 1.7 too low (of 121) and the false-alarm rate at 1.4 times the
// parameter at 1e-3 (150000 noise windows through process()); the third moment brings it to 1.00.
// The statistic depends on the noise only through the band coefficients of both ears' frames,
// so the simulation draws those directly from their exact Gaussian law (stftNoiseLaw: 2 x 70
// real numbers per ear instead of 2205 samples and two FFTs), in batches whose residuals are one
// matrix product.
void AzimuthEstimator::calibrateNullLaw(const StftNoiseLaw& law) {
  // Real covariance = P' L D L' P (LDLT with pivoting: it is only semi-definite when the band
  // holds the DC or Nyquist bin; rounding noise on D clamped), so the coefficients of one draw
  // are P' L (sqrt(D) .* standard normal vector).
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(realCovariance(law));
  const Eigen::Index dim = ldlt.rows(), half = dim / 2;
  const Eigen::VectorXf scale = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt().cast<float>();
  const Eigen::MatrixXf lower = Eigen::MatrixXd(ldlt.matrixL()).cast<float>();
  // The batch products run in single precision (twice the SIMD width; the statistic's rounding
  // error is ~1e-5 of its spread), and the white capture weights (Q = I at construction) have
  // w_LL + w_RR = 1 (|H_L|^2 + |H_R|^2 = |H|^2): capture = sum S_RR + [w_LL, w_re, w_im]
  // [S_LL - S_RR; Re S_LR; Im S_LR].
  const size_t n = params_.calibration_windows, batch = 250, k = bins();
  const auto kk = static_cast<Eigen::Index>(k);
  Eigen::MatrixXf weights(weights_.rows(), 3 * kk);
  weights << weights_.leftCols(kk).cast<float>(), weights_.rightCols(2 * kk).cast<float>();

  // Boost's ziggurat normal: ~3x faster than libstdc++'s polar method, deterministic.
  boost::random::mt19937 rng(params_.calibration_seed);
  boost::random::normal_distribution<float> normal;
  Eigen::MatrixXf draws(dim, 2 * batch), coefficients, spectra(3 * kk, batch), residuals;
  std::vector<double> right(batch);
  double sum = 0.0, sum2 = 0.0, sum3 = 0.0;
  for (size_t start = 0; start < n; start += batch) {
    const auto m = static_cast<Eigen::Index>(std::min(batch, n - start));
    for (Eigen::Index c = 0; c < 2 * m; ++c)
      for (Eigen::Index i = 0; i < dim; ++i) draws(i, c) = scale[i] * normal(rng);
    coefficients.noalias() =
        lower.triangularView<Eigen::UnitLower>() * draws.leftCols(2 * m);  // left, right, left, ...
    coefficients = ldlt.transpositionsP().transpose() * coefficients;
    for (Eigen::Index w = 0; w < m; ++w) {
      cross_spectra_.setZero();
      for (size_t t = 0; t < stft_frames_; ++t) {
        for (size_t f = 0; f < k; ++f) {
          const auto b = static_cast<Eigen::Index>(t * k + f);
          left_bins_[f] = cd(coefficients(b, 2 * w), coefficients(half + b, 2 * w));
          right_bins_[f] = cd(coefficients(b, 2 * w + 1), coefficients(half + b, 2 * w + 1));
        }
        addFrame(left_bins_.data(), right_bins_.data(), 0);
      }
      const auto u = static_cast<size_t>(w);
      right[u] = cross_spectra_.segment(kk, kk).sum();
      spectra.col(w) << (cross_spectra_.head(kk) - cross_spectra_.segment(kk, kk)).cast<float>(),
          cross_spectra_.tail(2 * kk).cast<float>();
    }
    residuals.noalias() = weights * spectra.leftCols(m);
    for (Eigen::Index w = 0; w < m; ++w) {
      const auto u = static_cast<size_t>(w);
      const double t = (right[u] + residuals.col(w).maxCoeff()) / window_energy_;
      sum += t;
      sum2 += t * t;
      sum3 += t * t * t;
    }
  }
  // Central moments from the raw ones (the mean is ~80 and the spread ~11: no cancellation
  // that double precision notices).
  const double mean = sum / n, variance = sum2 / n - mean * mean;
  const double third = sum3 / n - 3.0 * mean * sum2 / n + 2.0 * mean * mean * mean;
  // location + Gamma(shape, scale) has skewness 2 / sqrt(shape); a (never seen) non-positive
  // skewness is clamped to a nearly normal law.
  const double skewness = std::max(third / std::pow(variance, 1.5), 0.05);
  null_shape_ = 4.0 / (skewness * skewness);
  null_scale_ = std::sqrt(variance / null_shape_);
  null_location_ = mean - null_shape_ * null_scale_;
  threshold_ = null_location_ + null_scale_ * gammaUpperQuantile(null_shape_, params_.false_alarm_rate);
}

// Adds one frame's band bins of both ears to the cross-spectral sums: S_LL, S_RR and
// S_LR = Y_L conj(Y_R) rotated by the realignment `shift` (see analyse).
void AzimuthEstimator::addFrame(const cd* left, const cd* right, int shift) {
  const size_t k = bins();
  const size_t column = static_cast<size_t>(shift + max_shift_);
  for (size_t f = 0; f < k; ++f) {
    const cd lr = left[f] * std::conj(right[f]) * rotation_[f * rotation_stride_ + column];
    cross_spectra_[static_cast<Eigen::Index>(f)] += std::norm(left[f]);
    cross_spectra_[static_cast<Eigen::Index>(k + f)] += std::norm(right[f]);
    cross_spectra_[static_cast<Eigen::Index>(2 * k + f)] += lr.real();
    cross_spectra_[static_cast<Eigen::Index>(3 * k + f)] += lr.imag();
  }
}

// STFT of both ears over the window, cross-spectral sums per band bin (S_LL, S_RR,
// S_LR = sum_t Y_L conj(Y_R)), residual per direction; returns the total band energy.
// `shift` d realigns the ears: the left frames start floor(d/2) samples earlier and the right
// ones d - floor(d/2) later than the frame grid, and S_LR is rotated by e^{j w d} so that the
// model (H_L, H_R) still applies (Y_L ~ H_L e^{-j w a} S, Y_R ~ H_R e^{j w b} S, a + b = d).
// One FFT of the unwindowed frame R gives both band spectra the model correction needs: the
// periodic Hann window w = 1/2 - (e^{j2pi i/N} + e^{-j2pi i/N})/4 has Y(k) = R(k)/2 -
// (R(k-1) + R(k+1))/4 exactly, and its slope w' = (pi/N) sin(2 pi i/N) has
// Y'(k) = (pi/N) (R(k-1) - R(k+1)) / 2j, and w'' = (2 pi^2/N^2) cos(2 pi i/N) has
// Y''(k) = (pi/N)^2 (R(k-1) + R(k+1)). All three are kept per frame (band_, slope_, curvature_).
double AzimuthEstimator::analyse(const float* x, int shift) {
  const size_t n = frame_length_, k = bins();
  const int left_offset = -static_cast<int>(std::floor(shift / 2.0)), right_offset = shift + left_offset;
  const cd slope_gain(0.0, -0.5 * kPi / static_cast<double>(n));  // (pi/N) / 2j
  const double curvature_gain = kPi * kPi / static_cast<double>(n * n);
  cross_spectra_.setZero();
  for (size_t t = 0; t < stft_frames_; ++t) {
    const long base = static_cast<long>(margin_ + t * hop_);
    for (int ear = 0; ear < 2; ++ear) {
      const float* frame_start = x + 2 * (base + (ear == 0 ? left_offset : right_offset));
      for (size_t i = 0; i < n; ++i) frame_[i] = frame_start[2 * i + ear];
      fftw_execute(plan_);
      const auto bin = [this](size_t b) { return cd(spectrum_[b][0], spectrum_[b][1]); };
      cd* y = band_[ear].data() + t * k;
      cd* slope = slope_[ear].data() + t * k;
      cd* curvature = curvature_[ear].data() + t * k;
      for (size_t f = 0; f < k; ++f) {
        const size_t b = bin_lo_ + f;
        if (corrected_) {
          y[f] = 0.5 * bin(b) - 0.25 * (bin(b - 1) + bin(b + 1));
          slope[f] = slope_gain * (bin(b - 1) - bin(b + 1));
          curvature[f] = curvature_gain * (bin(b - 1) + bin(b + 1));
        } else {
          y[f] = bin(b);
        }
      }
    }
    addFrame(band_[0].data() + t * k, band_[1].data() + t * k, shift);
  }
  whiten();
  return cross_spectra_.head(static_cast<Eigen::Index>(2 * k)).sum();
}

// Whitened residual per direction from the cross-spectral sums: tr(Q S) minus the captured
// energy W (Q S Q) (noise_model.h).
void AzimuthEstimator::whiten() {
  noise_.whitenedProducts(cross_spectra_, &products_);
  whitened_total_ = noise_.whitenedEnergy(cross_spectra_);
  residual_.noalias() = -weights_ * products_;
  residual_.array() += whitened_total_;
}

// The per-bin model Y = H S is the zeroth order of the windowed convolution: with the frame
// window w and the HRIR h, w(i) = w(i - l) + l w'(i - l) + l^2/2 w''(i - l) + ... gives
//   Y = H A + H_1 B + H_2 C / 2 + ...,   H_m = sum_l l^m h(l) e^{-j w l},
// A, B, C the source's spectra under w, w', w''. The higher orders bias the argmax where the
// likelihood is flat, near the interaural axis (noise-free: up to 2.7 deg at 85-87 deg with
// the zeroth order, 1.2 deg with the first, 0.8 deg with the second). The spectra of the data
// under w' and w'' are Y' ~ H B + H_1 C and Y'' ~ H C, so for each direction C and then B are
// estimated by least squares (as S is), the data corrected to Y - H_1 B - H_2 C / 2, and the
// residual orthogonal to H evaluated. The frames realigned by `shift` d (left a earlier, right b
// later) see the effective HRIRs h_L(l - a) and h_R(l + b), whose H_m follow from the binomial
// expansion of (l -+ shift)^m; all responses are taken times e^{j w a}, a common factor. A
// common delay of both ears (the propagation) changes the H_m by multiples of lower orders,
// which leaves the residual unchanged, so the HRIRs' time origin does not matter.
// The least squares and the residual are those of the noise model's metric <a, b> = a^H Q b
// (noise_model.h), in the frame of the rotated cross-spectra: the right ear's data times
// e^{-j w d}, so that the responses are the unshifted ones (Q is learnt there); for Q = I the
// residual is |z_L u_R - z_R u_L|^2 / |u|^2.
double AzimuthEstimator::correctedResidual(const cd* h, int shift) const {
  const size_t k = bins(), column = static_cast<size_t>(shift + max_shift_);
  const double a = std::floor(shift / 2.0), b = shift - a;  // left frames a earlier, right b later
  double sum = 0.0;
  for (size_t f = 0; f < k; ++f) {
    const cd derotation = std::conj(rotation_[f * rotation_stride_ + column]);
    const cd hl = h[f], hr = h[k + f], h1l = h[2 * k + f], h1r = h[3 * k + f], h2l = h[4 * k + f], h2r = h[5 * k + f];
    // Responses of the shifted frames' effective HRIRs h_L(l - a), h_R(l + b), times e^{j w a}
    // and, for the right ear, e^{-j w d}.
    const cd u_left = hl, u_right = hr;
    const cd v_left = h1l + a * hl, v_right = h1r - b * hr;
    const cd q_left = h2l + 2.0 * a * h1l + a * a * hl, q_right = h2r - 2.0 * b * h1r + b * b * hr;
    const auto inner = [this, f](cd x_left, cd x_right, cd y_left, cd y_right) {
      return noise_.inner(f, x_left, x_right, y_left, y_right);
    };
    const double norm2 = inner(u_left, u_right, u_left, u_right).real();
    for (size_t t = 0; t < stft_frames_; ++t) {
      const size_t i = t * k + f;
      const cd c = inner(u_left, u_right, curvature_[0][i], derotation * curvature_[1][i]) / norm2;
      const cd slope_left = slope_[0][i] - v_left * c, slope_right = derotation * slope_[1][i] - v_right * c;
      const cd s1 = inner(u_left, u_right, slope_left, slope_right) / norm2;
      const cd z_left = band_[0][i] - v_left * s1 - 0.5 * q_left * c,
               z_right = derotation * band_[1][i] - v_right * s1 - 0.5 * q_right * c;
      sum +=
          inner(z_left, z_right, z_left, z_right).real() - std::norm(inner(u_left, u_right, z_left, z_right)) / norm2;
    }
  }
  return sum;
}

// Residual of the corrected model at fraction mu in [-1, 1] between grid direction `centre` and
// its neighbour on mu's side: every response blended linearly, as the renderer and the HRTF
// grid's own interpolation blend HRIRs between grid points.
double AzimuthEstimator::blendedResidual(size_t centre, double mu) {
  const size_t block = 6 * bins();
  const size_t other = directions_.neighbour(centre, mu < 0.0 ? -1 : 1);
  const double w = std::abs(mu);
  const cd* a = model_.data() + centre * block;
  const cd* b = model_.data() + other * block;
  for (size_t i = 0; i < block; ++i) blend_[i] = (1.0 - w) * a[i] + w * b[i];
  return correctedResidual(blend_.data(), alignment_);
}

// Refined argmax on the corrected likelihood. A descent over grid neighbours of the zeroth-order
// argmax `best` (the correction moves the peak by a grid step or two), then, on each side of
// the minimum grid point, the parabola through it, the blended model half a step away and the
// neighbour, and the lower of the two parabolas' minima within their side. Not one parabola
// through three grid points: the grid interpolates measured directions (every 5 deg for KEMAR)
// and blends between grid points, so the likelihood is smooth between grid points but has kinks
// at them, where a three-point parabola put the peak 0.2 to 0.4 deg off. Returns the azimuth, rad.
double AzimuthEstimator::refineCorrected(size_t best) {
  const auto at = [this](size_t g, long step) { return directions_.neighbour(g, step); };
  const auto residual = [this](size_t g) { return correctedResidual(model_.data() + 6 * bins() * g, alignment_); };
  size_t centre = best;
  double left = residual(at(centre, -1)), mid = residual(centre), right = residual(at(centre, 1));
  for (int moves = 0; moves < 8 && (left < mid || right < mid); ++moves) {
    const long step = left < right ? -1 : 1;
    centre = at(centre, step);
    if (step < 0) {
      right = mid;
      mid = left;
      left = residual(at(centre, -1));
    } else {
      left = mid;
      mid = right;
      right = residual(at(centre, 1));
    }
  }
  double best_offset = 0.0, best_value = mid;
  for (const double side : {-1.0, 1.0}) {
    // y(x) = a x^2 + b x + mid through x = 0, 1/2, 1 (in steps towards `side`).
    const double half = blendedResidual(centre, 0.5 * side), end = side < 0.0 ? left : right;
    const double a = 2.0 * mid + 2.0 * end - 4.0 * half, b = end - mid - a;
    const double x = a > 0.0 ? std::clamp(-b / (2.0 * a), 0.0, 1.0) : (end < mid ? 1.0 : 0.0);
    const double value = (a * x + b) * x + mid;
    if (value < best_value) {
      best_value = value;
      best_offset = side * x;
    }
  }
  return wrapAngle(directions_.azimuth(centre) + best_offset * directions_.step(centre));
}

// The per-bin model Y = H S holds for frames much longer than the delays involved; its error
// grows with the interaural delay (the two ears' frames see the source shifted by the ITD).
// Two passes: the first (analyse(x, 0), done by the caller) on aligned frame grids finds the
// best direction; this second one realigns the ears' frames by that direction's ITD (rounded
// to a sample), which removes most of the model error near the peak, where it biases the
// argmax, and evaluates L again. Returns the band energy of the pass that residual_ holds.
double AzimuthEstimator::realign(const float* x, Eigen::Index& best, double total) {
  alignment_ = 0;
  if (params_.interaural_alignment) {
    alignment_ =
        std::clamp(static_cast<int>(std::lround(itd_samples_[static_cast<size_t>(best)])), -max_shift_, max_shift_);
    if (alignment_ != 0) {
      total = analyse(x, alignment_);
      residual_.minCoeff(&best);
    }
  }
  return total;
}

const WindowResult& AzimuthEstimator::process(const float* x, size_t frames) {
  if (frames != window_frames_)
    throw std::invalid_argument("AzimuthEstimator::process: expected " + std::to_string(window_frames_) + " frames");
  WindowResult& r = result_;
  r.threshold = threshold_;
  r.peak_azimuth.clear();
  r.peak_log_likelihood.clear();

  // Bad numbers, clipping, digital silence and a window with no energy in the analysis band (a
  // DC offset alone, say) carry no direction: report them, keep the state.
  r.clipped = false;
  const auto refuse = [this, &r]() -> const WindowResult& {
    r.valid = false;
    r.active = false;
    r.noise_changed = false;
    r.statistic = 0.0;
    std::fill(r.log_likelihood.begin(), r.log_likelihood.end(), 0.0);
    r.best_azimuth = 0.0;
    r.noise_variance = noise_variance_bin_ / window_energy_;
    return r;
  };
  double energy = 0.0;
  bool finite = true;
  size_t clipped = 0;
  for (size_t i = 0; i < 2 * frames; ++i) {
    finite = finite && std::isfinite(x[i]);
    clipped += isClipped(x[i]) ? 1 : 0;
    energy += static_cast<double>(x[i]) * x[i];
  }
  if (finite && static_cast<double>(clipped) > params_.max_clipped_fraction * static_cast<double>(2 * frames)) {
    r.clipped = true;
    return refuse();
  }
  if (!finite || !(energy > 0.0) || !std::isfinite(energy)) return refuse();

  // Activity statistic: the energy captured by the best direction on the frame grid (first
  // pass), whose law calibrateNullLaw simulates exactly. The realignment serves the likelihood;
  // for detection it would recover a fraction ~(pi d / N)^2 <= 4e-3 of a lateral source's
  // energy (measured at equal threshold: -2 to -4% relative detection probability between -16
  // and -14 dB, about 0.1 dB).
  Eigen::Index best = 0;
  const double grid_total = analyse(x, 0);
  // Band energy (~ the band's share of the window's energy times window_energy_) below 1e-12
  // of the whole is float rounding, not signal; at 0 the noise variance below would be 0/0.
  if (!(grid_total > 1e-12 * window_energy_ * energy)) return refuse();
  r.valid = true;
  const double captured = whitened_total_ - residual_.minCoeff(&best);
  const double noise_total = whitened_total_;  // the first pass's, whose spectra the noise is learnt from
  noise_spectra_ = cross_spectra_;
  realign(x, best, grid_total);
  const double min_residual = residual_[best];
  r.alignment_samples = alignment_;
  if (!(noise_variance_bin_ > 0.0)) noise_variance_bin_ = initialNoiseVariance(captured, noise_total, min_residual);

  // L = -residual / s2 marginalised over elevation, normalised to a max of 0, refined argmax
  // of the best direction (on its ring), peaks.
  directions_.combine(residual_, noise_variance_bin_, &r.log_likelihood);
  const size_t b = static_cast<size_t>(best);
  const auto ring_likelihood = [&](long step) {
    return -(residual_[static_cast<Eigen::Index>(directions_.neighbour(b, step))] - min_residual) / noise_variance_bin_;
  };
  const double off = parabolicOffset(ring_likelihood(-1), 0.0, ring_likelihood(1));
  r.best_azimuth = corrected_ ? refineCorrected(b) : wrapAngle(directions_.azimuth(b) + off * directions_.step(b));
  r.best_elevation = directions_.elevation(b);
  findPeaks();
  if (!r.peak_azimuth.empty()) r.peak_azimuth[0] = r.best_azimuth;  // the strongest peak is b's

  // Activity: energy captured by the best direction against its noise-only gamma law.
  r.statistic = captured / noise_variance_bin_;
  ++windows_seen_;
  r.active = r.statistic > threshold_ && windows_seen_ > learning_windows_;
  learnNoise(r, noise_total, min_residual);
  r.noise_variance = noise_variance_bin_ / window_energy_;
  return r;
}

// The first window's noise level s2. Its residual (the part no direction explains) is noise
// only under the model whether a source is on or not, but its expectation is not the same:
// K s2 (K = bins x frames) behind a source, whose direction takes one of the two complex
// degrees of freedom per bin; (2K - E[statistic]) s2 under noise only, since the best direction
// then captures more than one degree of freedom's worth (~11 of 70 at the defaults): dividing
// by K there put s2 16% low, the false-alarm rate at ~3% instead of 0.1% (more when the window
// was quieter than the average), and kept it there for as long as a source stayed active, since
// active windows do not teach the level. Which case holds is decided by the statistic measured
// against the window's own level (total / 2K), which a noise-only window keeps below the
// threshold (its level is unbiased, the statistic's law lies below the calibrated one).
double AzimuthEstimator::initialNoiseVariance(double captured, double total, double min_residual) const {
  const double dof = static_cast<double>(bins() * stft_frames_);
  const bool noise_only = captured * 2.0 * dof <= threshold_ * total;
  const double expected = noise_only ? 2.0 * dof - (null_location_ + null_shape_ * null_scale_) : dof;
  return std::max(min_residual, 1e-30 * total) / expected;
}

// Learns the noise from this window (whitened energy `total` of the first pass and the
// residual at the best direction, both in the noise model's whitened units):
// - the level, re-learnt from the residual when that stays (over ~5 windows) noise_relearn_ratio
//   times above the K s2 the model predicts behind a source (the most it predicts): the noise
//   got louder while every window looked active, which the noise-only windows alone would never
//   teach, or the source's misfit to the model (a loud source's residual is mostly the STFT
//   model's error) outweighs the noise, which the likelihood then counts as noise, as the first
//   window's estimate already does;
// - from noise-only windows (and every window of the learning period, which weigh 1/n), the
//   level (forgetting factor noise_adaptation) and the cross-spectrum's shape (NoiseModel), with
//   a CUSUM on the standardised statistic of those windows: a noise whose structure the model
//   does not hold yet (babble starting) raises it, and the shape is then learnt afresh.
void AzimuthEstimator::learnNoise(const WindowResult& r, double total, double min_residual) {
  const double dof = static_cast<double>(bins() * stft_frames_), a = params_.noise_adaptation;
  result_.noise_changed = false;
  constexpr double kResidualAveraging = 0.2;  // ~5 windows: a level step is followed in a few
  residual_ratio_ += kResidualAveraging * (min_residual / (dof * noise_variance_bin_) - residual_ratio_);
  if (residual_ratio_ > params_.noise_relearn_ratio) {
    noise_variance_bin_ *= residual_ratio_;
    residual_ratio_ = 1.0;
    noise_.relearn();
    result_.noise_changed = true;
  }
  const bool learning = windows_seen_ <= learning_windows_;
  if (r.active) return;
  const double null_mean = null_location_ + null_shape_ * null_scale_, null_sd = std::sqrt(null_shape_) * null_scale_;
  change_cusum_ = std::max(0.0, change_cusum_ + (r.statistic - null_mean) / null_sd - 0.5);
  if (change_cusum_ > params_.noise_change_threshold) {
    change_cusum_ = 0.0;
    noise_.relearn();
    result_.noise_changed = true;
  }
  const double w = learning ? std::max(a, 1.0 / static_cast<double>(windows_seen_)) : a;
  noise_variance_bin_ = (1.0 - w) * noise_variance_bin_ + w * total / (2.0 * dof);
  if (noise_.learn(noise_spectra_)) rebuildWeights();
}

void AzimuthEstimator::findPeaks() {
  WindowResult& r = result_;
  const std::vector<double>& l = r.log_likelihood;
  const size_t grid = l.size();
  peak_index_.clear();
  for (size_t g = 0; g < grid; ++g) {
    const double prev = l[(g + grid - 1) % grid], next = l[(g + 1) % grid];
    if (l[g] > prev && l[g] >= next) peak_index_.push_back(g);
  }
  const size_t count = std::min(params_.max_peaks, peak_index_.size());
  std::partial_sort(peak_index_.begin(), peak_index_.begin() + static_cast<long>(count), peak_index_.end(),
                    [&l](size_t a, size_t b) { return l[a] > l[b]; });
  const double step = grid > 1 ? wrapAngle(r.azimuth[1] - r.azimuth[0]) : 0.0;
  for (size_t p = 0; p < count; ++p) {
    const size_t g = peak_index_[p];
    const double prev = l[(g + grid - 1) % grid], next = l[(g + 1) % grid];
    const double off = parabolicOffset(prev, l[g], next);
    r.peak_azimuth.push_back(wrapAngle(r.azimuth[g] + off * step));
    r.peak_log_likelihood.push_back(std::min(0.0, parabolicPeak(prev, l[g], next, off)));
  }
}

}  // namespace binloc

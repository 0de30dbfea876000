#include <algorithm>
#include <cmath>
#include <cstdio>
#include <complex>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "binloc/rt/angles.h"
#include "binloc/likelihood/azimuth_crb.h"
#include "binloc/likelihood/azimuth_estimator.h"
#include "binloc/likelihood/gamma_law.h"
#include "binloc/render/binaural_renderer.h"

namespace binloc {
namespace {

const HrtfSet& kemar() {
  static const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 1.0);
  return set;
}

Eigen::Vector2d at(double azimuth_rad, double r) {
  return r * Eigen::Vector2d(std::cos(azimuth_rad), std::sin(azimuth_rad));
}

double degDiff(double a, double b) { return std::abs(rad2deg(angleDiff(a, b))); }

// Feeds `windows` windows of white Gaussian noise of standard deviation `std` per ear.
void feedNoise(AzimuthEstimator& est, double std, size_t windows, uint64_t seed, size_t* actives = nullptr) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, static_cast<float>(std));
  std::vector<float> x(2 * est.windowFrames());
  for (size_t w = 0; w < windows; ++w) {
    for (float& v : x) v = normal(rng);
    const WindowResult& r = est.process(x.data(), est.windowFrames());
    if (actives) *actives += r.active;
  }
}

// Static band-limited noise sources (the paper's: 1 kHz centre, 1 kHz wide) all round the head
// at SNR 20 dB, off the grid: the refined argmax is within 2 deg of the truth or of its
// front/back mirror, and the truth is one of the two main peaks. Near the interaural axis no
// estimator can do that in one window: the interaural delay stops changing with azimuth and the
// Cramer-Rao bound of the azimuth (all cues, azimuth_crb.h) rises to 1.8-2.1 deg between 86 and
// 90 deg for this source at 1.5 m, so a 2 deg bound is one standard deviation there. The bound
// is therefore 2 deg or three times the bound, whichever is larger: 2 deg everywhere except,
// of the directions below, +-82.5 deg (2.2 deg), +-87.5 deg (5.6 deg) and +-92.5 deg (3.5 deg).
// Where truth and mirror lie within twice the bound of each other the front/back pair is a
// single peak, which then stands for both.
void expectFound(const WindowResult& r, double truth, double bound, int* direct) {
  const double deg = rad2deg(truth);
  ASSERT_TRUE(r.valid);
  EXPECT_TRUE(r.active) << deg;
  const double mirror = frontBackMirror(truth);
  const double err = std::min(degDiff(r.best_azimuth, truth), degDiff(r.best_azimuth, mirror));
  EXPECT_LT(err, bound) << "truth " << deg << " best " << rad2deg(r.best_azimuth);
  ASSERT_GE(r.peak_azimuth.size(), 1u);
  EXPECT_DOUBLE_EQ(r.peak_azimuth[0], r.best_azimuth);
  const bool one_peak = degDiff(truth, mirror) < 2.0 * bound;
  const auto distance = [&](double peak) {
    return one_peak ? std::min(degDiff(peak, truth), degDiff(peak, mirror)) : degDiff(peak, truth);
  };
  double near = distance(r.peak_azimuth[0]);
  if (r.peak_azimuth.size() > 1) near = std::min(near, distance(r.peak_azimuth[1]));
  EXPECT_LT(near, bound) << "truth " << deg << " peaks " << rad2deg(r.peak_azimuth[0]) << " "
                         << (r.peak_azimuth.size() > 1 ? rad2deg(r.peak_azimuth[1]) : NAN);
  *direct += degDiff(r.best_azimuth, truth) < bound;
}

TEST(AzimuthEstimator, FindsStaticSourcesAllRoundAtSnr20) {
  const double fs = kemar().sampleRate(), distance = 1.5;
  AzimuthEstimator est(kemar(), fs);
  RendererParams rp;
  rp.snr_db = 20.0;
  const BandNoiseSource spectrum(fs, 1000, 1000, 0);
  const auto source_psd = [&spectrum, distance](double f) {
    return spectrum.spectralDensity(f) / (distance * distance);
  };
  int direct = 0, windows = 0;
  for (double deg = -177.3; deg < 180.0; deg += 5.0) {
    const double truth = deg2rad(deg);
    rp.noise_seed = static_cast<uint64_t>(deg + 1000);
    BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 11), rp);
    const double crb =
        rad2deg(azimuthCrb(kemar(), truth, source_psd, 2.0 * ren.noiseStd() * ren.noiseStd() / fs,
                           est.windowFrames() / fs, est.params().band_low_hz, est.params().band_high_hz));
    const double bound = std::max(2.0, 3.0 * crb);
    if (bound > 2.0) {
      EXPECT_LT(std::abs(90.0 - std::abs(deg)), 10.0) << deg << " deg: CRB " << crb;  // only near the axis
    }
    std::vector<float> x(2 * est.windowFrames());
    for (int w = 0; w < 2; ++w) {
      ren.render(at(truth, distance), at(truth, distance), x.data(), est.windowFrames());
      expectFound(est.process(x.data(), est.windowFrames()), truth, bound, &direct);
      ++windows;
    }
  }
  // The pinna makes the true side the stronger peak more often than not.
  EXPECT_GT(direct, windows / 2);
}

// Without noise the refined argmax is off only by the STFT model's error, which the
// second-order correction (AzimuthEstimator::correctedResidual) keeps small where the zeroth-
// order model Y = H S was worst: near the interaural axis (up to 2.7 deg at 85-87 deg before,
// 0.8 deg after) and at the measured directions every 5 deg, where the grid's interpolation has
// kinks that biased a three-point parabola by 0.2-0.4 deg (now 0.1 deg at 70 and 75 deg).
TEST(AzimuthEstimator, RefinedArgmaxIsAccurateWithoutNoise) {
  const double fs = kemar().sampleRate();
  LikelihoodParams p;
  p.calibration_windows = 100;
  AzimuthEstimator est(kemar(), fs, p);
  RendererParams rp;
  rp.snr_db = std::numeric_limits<double>::infinity();
  std::vector<float> x(2 * est.windowFrames());
  for (double deg : {20.0, 45.0, 60.0, 70.0, 75.0, 85.0, 86.5, 88.0, -87.0, -60.0}) {
    const double truth = deg2rad(deg), bound = std::abs(deg) < 84.0 ? 0.15 : 1.0;
    BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 11), rp);
    for (int w = 0; w < 4; ++w) {
      ren.render(at(truth, 1.5), at(truth, 1.5), x.data(), est.windowFrames());
      const double best = est.process(x.data(), est.windowFrames()).best_azimuth;
      EXPECT_LT(std::min(degDiff(best, truth), degDiff(best, frontBackMirror(truth))), bound)
          << "truth " << deg << " best " << rad2deg(best);
    }
  }
}

// The likelihood equals an independent brute-force computation: naive DFT of the Hann-windowed
// frames (realigned by the estimator's interaural shift d: left frames floor(d/2) earlier,
// right ones the rest later, so the model is (H_L, H_R e^{j w d})), and for each direction the
// source spectrum fitted by least squares (Householder QR) in each bin, then
// -(1/s2) sum |Y - H S|^2; compared after normalising both to a max of 0.
TEST(AzimuthEstimator, MatchesBruteForceConcentratedLikelihood) {
  const double fs = kemar().sampleRate();
  LikelihoodParams p;
  p.initial_noise_variance = 1e-4;
  p.calibration_windows = 100;
  AzimuthEstimator est(kemar(), fs, p);
  RendererParams rp;
  rp.snr_db = 5.0;
  BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 3), rp);
  std::vector<float> x(2 * est.windowFrames());
  ren.render(at(deg2rad(50), 2.0), at(deg2rad(50), 2.0), x.data(), est.windowFrames());
  const WindowResult& r = est.process(x.data(), est.windowFrames());
  const int d = r.alignment_samples;
  EXPECT_GT(d, 10);  // a source on the left: the right ear lags by ~20 samples
  const long left_shift = -static_cast<long>(std::floor(d / 2.0)), right_shift = d + left_shift;

  const size_t n = est.frameLength(), lo = static_cast<size_t>(std::ceil(p.band_low_hz * n / fs)),
               hi = static_cast<size_t>(std::floor(p.band_high_hz * n / fs));
  double w2 = 0;
  for (size_t i = 0; i < n; ++i) w2 += std::pow(0.5 - 0.5 * std::cos(2 * kPi * i / n), 2);
  std::vector<double> brute(kemar().size(), 0.0);
  for (size_t g = 0; g < kemar().size(); g += 7) {
    const HrtfBins h = kemar().frequencyResponse(g, n, lo, hi);
    double sum = 0;
    for (size_t t = 0; t < est.framesPerWindow(); ++t)
      for (size_t k = lo; k <= hi; ++k) {
        Eigen::Vector2cd y = Eigen::Vector2cd::Zero();
        const long base = static_cast<long>(est.frameMargin() + t * est.hop());
        for (size_t i = 0; i < n; ++i) {
          const double w = 0.5 - 0.5 * std::cos(2 * kPi * i / n);
          const std::complex<double> e = std::polar(1.0, -2 * kPi * double(k * i % n) / n);
          y[0] += w * x[2 * (base + left_shift + static_cast<long>(i))] * e;
          y[1] += w * x[2 * (base + right_shift + static_cast<long>(i)) + 1] * e;
        }
        Eigen::Matrix<std::complex<double>, 2, 1> hv(h.left[k - lo],
                                                     h.right[k - lo] * std::polar(1.0, 2 * kPi * double(k) * d / n));
        const Eigen::Matrix<std::complex<double>, 1, 1> s = hv.householderQr().solve(y);
        sum += (y - hv * s).squaredNorm();
      }
    brute[g] = -sum / (1e-4 * w2);
  }
  // Compare differences to direction 0 (the normalisation constants differ).
  for (size_t g = 7; g < kemar().size(); g += 7)
    EXPECT_NEAR(r.log_likelihood[g] - r.log_likelihood[0], brute[g] - brute[0],
                1e-6 * std::abs(brute[g] - brute[0]) + 1e-6)
        << g;
}

// Null law: with a rectangular window and no overlap the STFT bins of white noise are
// independent, so the statistic is exactly Gamma(K, 1) with K = bins x frames.
TEST(AzimuthEstimator, NullLawIsGammaKForIndependentBins) {
  LikelihoodParams p;
  p.window = StftWindow::kRectangular;
  p.interaural_alignment = false;
  p.frame_s = 1024 / kemar().sampleRate();
  p.hop_s = p.frame_s;
  AzimuthEstimator est(kemar(), kemar().sampleRate(), p);
  const double k = static_cast<double>(est.bins() * est.framesPerWindow());
  EXPECT_NEAR(est.fixedDirectionShape(), k, 1e-6);
  EXPECT_NEAR(est.fixedDirectionScale(), 1.0, 1e-9);
  // The best direction captures more than a fixed one (the max over directions), with a
  // spread of the same size.
  const double mean = est.nullLocation() + est.nullShape() * est.nullScale(),
               var = est.nullShape() * est.nullScale() * est.nullScale();
  EXPECT_GT(mean, k + 1.0);
  EXPECT_NEAR(var / k, 1.0, 0.3);
  // Independent bins: no information adjustment.
  std::vector<float> x(2 * est.windowFrames(), 0.01f);
  EXPECT_NEAR(est.process(x.data(), est.windowFrames()).information_scale, 1.0, 1e-9);
}

// With the default Hann frames the bins are correlated (neighbouring bins of a Hann-windowed
// frame by 2/3, overlapping frames too): fewer effective degrees of freedom than bins.
TEST(AzimuthEstimator, HannFramesCarryFewerEffectiveDegreesOfFreedom) {
  AzimuthEstimator est(kemar(), kemar().sampleRate());
  const double k = static_cast<double>(est.bins() * est.framesPerWindow());
  // In-frame only: Var = K (1 + 2 (2/3)^2 + 2 (1/6)^2) minus band-edge terms, so K_eff ~ K / 1.94.
  EXPECT_LT(est.fixedDirectionShape(), 0.6 * k);
  EXPECT_GT(est.fixedDirectionShape(), 0.4 * k);
  std::vector<float> x(2 * est.windowFrames(), 0.01f);
  EXPECT_NEAR(est.process(x.data(), est.windowFrames()).information_scale, est.fixedDirectionShape() / k, 1e-12);
}

// The null law is simulated in the STFT domain (band coefficients drawn from their exact
// Gaussian law); the statistic process() computes from time-domain noise, with the true noise
// variance, must follow it: mean and variance of 2000 windows against the calibrated law's,
// within 4 standard errors (the calibration's own 4000 windows included). And the calibration is
// deterministic: a second estimator gets the same law, another seed a different one.
// The likelihood marginalised over -20 to +40 deg elevation, and the KEMAR set with those rings.
LikelihoodParams elevatedParams() {
  LikelihoodParams p;
  p.elevation_min_deg = -20.0;
  p.elevation_max_deg = 40.0;
  return p;
}
const HrtfSet& kemarElevated() {
  static const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 1.0, 0.0, elevatedParams().elevationsDeg());
  return set;
}

// The statistic of processed noise windows has the calibrated law's mean and variance.
void expectNullLawMatchesProcessedNoise(const HrtfSet& hrtf, LikelihoodParams p = {}) {
  const double fs = hrtf.sampleRate(), std = 0.01;
  p.initial_noise_variance = std * std;
  p.noise_adaptation = 1e-12;  // keep the true variance
  AzimuthEstimator est(hrtf, fs, p);
  const size_t windows = 2000;
  std::mt19937_64 rng(5);
  std::normal_distribution<float> normal(0.0f, static_cast<float>(std));
  std::vector<float> x(2 * est.windowFrames());
  double sum = 0.0, sum2 = 0.0;
  for (size_t w = 0; w < windows; ++w) {
    for (float& v : x) v = normal(rng);
    const double t = est.process(x.data(), est.windowFrames()).statistic;
    sum += t;
    sum2 += t * t;
  }
  const double mean = sum / windows, var = sum2 / windows - mean * mean;
  const double law_mean = est.nullLocation() + est.nullShape() * est.nullScale(),
               law_var = est.nullShape() * est.nullScale() * est.nullScale();
  const double inverse_counts = 1.0 / windows + 1.0 / static_cast<double>(est.params().calibration_windows);
  const double se_mean = std::sqrt(law_var * inverse_counts), se_var = law_var * std::sqrt(2.0 * inverse_counts);
  EXPECT_NEAR(mean, law_mean, 4.0 * se_mean);
  EXPECT_NEAR(var, law_var, 4.0 * se_var);
  // The maximum over directions lies well above a fixed direction's law (mean K).
  EXPECT_GT(law_mean, est.fixedDirectionShape() * est.fixedDirectionScale() + 5.0);

  AzimuthEstimator again(hrtf, fs, p);
  EXPECT_EQ(again.nullLocation(), est.nullLocation());
  EXPECT_EQ(again.nullShape(), est.nullShape());
  EXPECT_EQ(again.nullScale(), est.nullScale());
  p.calibration_seed += 1;
  EXPECT_NE(AzimuthEstimator(hrtf, fs, p).nullShape(), est.nullShape());
}

TEST(AzimuthEstimator, CalibratedNullLawMatchesProcessedNoise) { expectNullLawMatchesProcessedNoise(kemar()); }

// With the elevated rings the maximum runs over more directions: a higher null law, still the
// processed noise's.
TEST(AzimuthEstimator, CalibratedNullLawMatchesProcessedNoiseOverElevatedDirections) {
  expectNullLawMatchesProcessedNoise(kemarElevated(), elevatedParams());
  const AzimuthEstimator flat(kemar(), kemar().sampleRate()),
      raised(kemarElevated(), kemar().sampleRate(), elevatedParams());
  EXPECT_GT(raised.nullLocation() + raised.nullShape() * raised.nullScale(),
            flat.nullLocation() + flat.nullShape() * flat.nullScale());
}

// With the elevation range reduced to the horizontal plane, a set holding elevated rings gives
// exactly the horizontal set's likelihood; the elevated directions change it.
TEST(AzimuthEstimator, TheHorizontalRangeIsTheHorizontalModel) {
  const double fs = kemar().sampleRate();
  LikelihoodParams flat;
  flat.elevation_min_deg = flat.elevation_max_deg = 0.0;
  AzimuthEstimator alone(kemar(), fs), restricted(kemarElevated(), fs, flat),
      marginal(kemarElevated(), fs, elevatedParams());
  BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 3));
  std::vector<float> x(2 * alone.windowFrames());
  ren.render(at(deg2rad(40.0), 1.5), at(deg2rad(40.0), 1.5), x.data(), alone.windowFrames());
  const WindowResult a = alone.process(x.data(), x.size() / 2);
  const WindowResult& b = restricted.process(x.data(), x.size() / 2);
  EXPECT_EQ(a.log_likelihood, b.log_likelihood);
  EXPECT_EQ(a.best_azimuth, b.best_azimuth);
  EXPECT_EQ(a.statistic, b.statistic);
  EXPECT_EQ(b.best_elevation, 0.0);
  const WindowResult& c = marginal.process(x.data(), x.size() / 2);
  EXPECT_NE(c.log_likelihood, a.log_likelihood);
  EXPECT_LT(degDiff(c.best_azimuth, deg2rad(40.0)), 2.0);
}

// A source 30 deg above the ears (rendered with the KEMAR ring measured there) at 20 dB: the
// horizontal model puts it off in azimuth; the elevation marginal finds the azimuth (median
// error over 30 windows under 1 deg, at 40 and 110 deg; measured 0.1 and 0.2 deg against 3 and 49 deg) and, in most
// windows, the elevation.
TEST(AzimuthEstimator, AnElevatedTalkerIsFoundInAzimuthByTheElevationMarginal) {
  const double fs = kemar().sampleRate();
  const HrtfSet raised = HrtfSet::fromRing(readSofaRing(kDefaultSofaPath, 0.0, 30.0), 1.0, "KEMAR at 30 deg");
  for (const double deg : {40.0, 110.0}) {
    AzimuthEstimator horizontal(kemar(), fs), marginal(kemarElevated(), fs, elevatedParams());
    BinauralRenderer ren(raised, fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 5));
    std::vector<float> x(2 * marginal.windowFrames());
    std::vector<double> flat_errors, errors;
    int elevation_right = 0;
    for (int w = 0; w < 30; ++w) {
      ren.render(at(deg2rad(deg), 1.5), at(deg2rad(deg), 1.5), x.data(), marginal.windowFrames());
      flat_errors.push_back(degDiff(horizontal.process(x.data(), x.size() / 2).best_azimuth, deg2rad(deg)));
      const WindowResult& r = marginal.process(x.data(), x.size() / 2);
      errors.push_back(degDiff(r.best_azimuth, deg2rad(deg)));
      elevation_right += std::abs(rad2deg(r.best_elevation) - 30.0) <= 10.0;
    }
    std::sort(flat_errors.begin(), flat_errors.end());
    std::sort(errors.begin(), errors.end());
    std::printf(
        "source at %.0f deg, 30 deg up: median azimuth error %.2f deg horizontal model, %.2f deg marginal; "
        "elevation within 10 deg in %d of 30\n",
        deg, flat_errors[15], errors[15], elevation_right);
    EXPECT_GT(flat_errors[15], 2.0) << deg;
    EXPECT_LT(errors[15], 1.0) << deg;
    EXPECT_GE(elevation_right, 20) << deg;
  }
}

// On noise alone the detector fires at its false-alarm rate (within a factor 2), with the
// noise variance learnt by the estimator itself (initial residual estimate, then adaptation).
TEST(AzimuthEstimator, FalseAlarmRateOnNoiseAlone) {
  for (double pfa : {1e-2, 1e-3}) {
    LikelihoodParams p;
    p.false_alarm_rate = pfa;
    AzimuthEstimator est(kemar(), kemar().sampleRate(), p);
    feedNoise(est, 0.01, 50, 99);  // settle the noise estimate
    const size_t windows = pfa > 5e-3 ? 4000 : 20000;
    size_t actives = 0;
    feedNoise(est, 0.01, windows, 1234, &actives);
    const double rate = static_cast<double>(actives) / windows;
    EXPECT_GT(rate, pfa / 2) << "pfa " << pfa << " measured " << rate;
    EXPECT_LT(rate, pfa * 2) << "pfa " << pfa << " measured " << rate;
  }
}

// At SNR 10 dB a source is detected in at least 99% of windows, all round the head.
TEST(AzimuthEstimator, DetectsSourcesAtSnr10) {
  const double fs = kemar().sampleRate();
  RendererParams rp;
  rp.snr_db = 10.0;
  size_t detected = 0, total = 0;
  AzimuthEstimator est(kemar(), fs);
  for (double deg = -175; deg < 180; deg += 20) {
    est.reset();
    rp.noise_seed = static_cast<uint64_t>(deg + 500);
    BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 21), rp);
    feedNoise(est, ren.noiseStd(), 20, 7);  // noise only before the source starts
    std::vector<float> x(2 * est.windowFrames());
    for (int w = 0; w < 12; ++w) {
      ren.render(at(deg2rad(deg), 1.0), at(deg2rad(deg), 1.0), x.data(), est.windowFrames());
      detected += est.process(x.data(), est.windowFrames()).active;
      ++total;
    }
  }
  EXPECT_GE(static_cast<double>(detected) / total, 0.99) << detected << " of " << total;
}

TEST(AzimuthEstimator, ReportsBadSamplesWithoutPoisoningItsState) {
  const double fs = kemar().sampleRate();
  AzimuthEstimator est(kemar(), fs);
  feedNoise(est, 0.01, 5, 1);
  const double noise =
      est.process(std::vector<float>(2 * est.windowFrames(), 0.0f).data(), est.windowFrames()).noise_variance;
  std::vector<float> x(2 * est.windowFrames(), 0.01f);
  x[17] = NAN;
  const WindowResult& r = est.process(x.data(), est.windowFrames());
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.active);
  EXPECT_TRUE(r.peak_azimuth.empty());
  EXPECT_DOUBLE_EQ(r.noise_variance, noise);
  for (double l : r.log_likelihood) EXPECT_EQ(l, 0.0);
  x[17] = INFINITY;
  EXPECT_FALSE(est.process(x.data(), est.windowFrames()).valid);
  feedNoise(est, 0.01, 1, 2);
  EXPECT_TRUE(std::isfinite(est.process(x.data(), est.windowFrames()).noise_variance));
}

// Clipping (samples at full scale, clipping.h) up to max_clipped_fraction of the window is
// analysed; one sample more and the window is refused as clipped, the noise estimate kept. A
// sample beyond full scale (float audio over 1) counts, one just below it does not.
TEST(AzimuthEstimator, RefusesAWindowWithMoreClippedSamplesThanItsParameterAllows) {
  const double fs = kemar().sampleRate();
  LikelihoodParams p;
  p.max_clipped_fraction = 0.02;
  AzimuthEstimator est(kemar(), fs, p);
  BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 5));
  std::vector<float> x(2 * est.windowFrames());
  ren.render(at(deg2rad(40), 1.5), at(deg2rad(40), 1.5), x.data(), est.windowFrames());
  ren.render(at(deg2rad(40), 1.5), at(deg2rad(40), 1.5), x.data(), est.windowFrames());
  const double noise = est.process(x.data(), est.windowFrames()).noise_variance;
  const size_t allowed = static_cast<size_t>(std::floor(0.02 * static_cast<double>(x.size())));
  for (size_t i = 0; i < allowed; ++i) x[7 * i] = i % 2 ? 1.5f : -kClipLevel;
  x[7 * allowed] = std::nextafter(kClipLevel, 0.0f);  // just below full scale: not clipped
  const WindowResult& kept = est.process(x.data(), est.windowFrames());
  EXPECT_TRUE(kept.valid);
  EXPECT_FALSE(kept.clipped);
  const double noise_kept = kept.noise_variance;
  x[7 * allowed] = 1.0f;
  const WindowResult& refused = est.process(x.data(), est.windowFrames());
  EXPECT_FALSE(refused.valid);
  EXPECT_TRUE(refused.clipped);
  EXPECT_FALSE(refused.active);
  EXPECT_TRUE(refused.peak_azimuth.empty());
  EXPECT_DOUBLE_EQ(refused.noise_variance, noise_kept);
  EXPECT_GT(noise, 0.0);
  x[0] = NAN;  // bad numbers are named first: a window with both is not called clipped
  EXPECT_FALSE(est.process(x.data(), est.windowFrames()).clipped);
}

// A window whose energy lies outside the analysis band (a DC offset, the fuzzer's find: as the
// first window it set the noise variance to 0 and the likelihood to 0/0) carries no direction:
// refused like silence, and the estimator goes on with finite numbers.
TEST(AzimuthEstimator, RefusesAWindowWithNoEnergyInTheBand) {
  const double fs = kemar().sampleRate();
  AzimuthEstimator est(kemar(), fs);
  std::vector<float> dc(2 * est.windowFrames(), -0.5f);
  const WindowResult& r = est.process(dc.data(), est.windowFrames());
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.active);
  for (double l : r.log_likelihood) EXPECT_EQ(l, 0.0);
  feedNoise(est, 0.01, 1, 3);
  const WindowResult& next = est.process(dc.data(), est.windowFrames());
  EXPECT_FALSE(next.valid);
  EXPECT_GT(next.noise_variance, 0.0);
  EXPECT_TRUE(std::isfinite(next.noise_variance));
}

// A band reaching DC and Nyquist is clipped to the complex bins (the 3-term Hann spectra read one
// bin either side): no out-of-range read, a finite likelihood.
TEST(AzimuthEstimator, FullBandIsClippedToComplexBins) {
  const double fs = kemar().sampleRate();
  LikelihoodParams p;
  p.band_low_hz = 0.0;
  p.band_high_hz = fs / 2;
  p.calibration_windows = 100;
  p.frame_s = p.hop_s = kemar().taps() / fs;  // one short frame: 255 band bins keep this quick
  p.window_s = 0.0125;
  AzimuthEstimator est(kemar(), fs, p);
  EXPECT_EQ(est.frameLength(), kemar().taps());
  EXPECT_EQ(est.bins(), est.frameLength() / 2 - 1);
  std::vector<float> x(2 * est.windowFrames());
  std::mt19937 rng(3);
  std::normal_distribution<float> normal(0.0f, 0.01f);
  for (float& v : x) v = normal(rng);
  const WindowResult& r = est.process(x.data(), est.windowFrames());
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(std::isfinite(r.best_azimuth));
  EXPECT_TRUE(std::isfinite(r.statistic));
}

TEST(LikelihoodParams, ValidateNamesTheParameter) {
  LikelihoodParams p;
  EXPECT_EQ(p.validate(), "");
  p.band_high_hz = 100;
  EXPECT_NE(p.validate().find("band"), std::string::npos);
  p = LikelihoodParams();
  p.false_alarm_rate = 0;
  EXPECT_NE(p.validate().find("false_alarm_rate"), std::string::npos);
  EXPECT_THROW(AzimuthEstimator(kemar(), 48000.0), std::invalid_argument);
}

}  // namespace
}  // namespace binloc

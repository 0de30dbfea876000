// The noise model of stage 1 (noise_model.h) and the estimator's noise learning: whitened
// likelihood against independent computations, the detector's null law under non-white noise,
// and the false-alarm rate on noise heard after a source.
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <fftw3.h>
#include <gtest/gtest.h>

#include "binloc/likelihood/azimuth_estimator.h"
#include "binloc/likelihood/noise_model.h"
#include "binloc/render/binaural_renderer.h"
#include "binloc/rt/angles.h"

namespace binloc {
namespace {

using cd = std::complex<double>;

const HrtfSet& kemar() {
  static const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 1.0);
  return set;
}

// Cross-spectral sums (noise_model.h layout) of `frames` draws per bin of a complex Gaussian
// pair with covariance C_f = [[a_f, c_f], [conj c_f, d_f]].
Eigen::VectorXd spectraOf(const std::vector<Eigen::Matrix2cd>& y) {
  const auto k = static_cast<Eigen::Index>(y.size());
  Eigen::VectorXd s(4 * k);
  for (Eigen::Index f = 0; f < k; ++f) {
    const Eigen::Matrix2cd& m = y[static_cast<size_t>(f)];
    s[f] = m(0, 0).real();
    s[k + f] = m(1, 1).real();
    s[2 * k + f] = m(0, 1).real();
    s[3 * k + f] = m(0, 1).imag();
  }
  return s;
}

// A known interaural covariance, the same in every bin, learnt from its own exact
// cross-spectra (any level: each window is normalised to its band-average power): Q is its
// inverse times that level (Q C / level = I), and the coherence bound holds for a fully
// coherent one.
TEST(NoiseModel, PrecisionIsTheInverseOfTheLearntCrossSpectrum) {
  const size_t k = 4;
  Eigen::Matrix2cd c;
  c << 1.5, std::polar(0.6, 0.7), std::polar(0.6, -0.7), 0.5;
  NoiseModel model(k, 0.1, 0.99);
  for (int i = 0; i < 400; ++i) model.learn(spectraOf(std::vector<Eigen::Matrix2cd>(k, (1.0 + i % 3) * c)));
  for (size_t f = 0; f < k; ++f) {
    const Eigen::VectorXd& p = model.precision();
    const auto i = static_cast<Eigen::Index>(f), n = static_cast<Eigen::Index>(k);
    Eigen::Matrix2cd q;
    q << p[i], cd(p[2 * n + i], p[3 * n + i]), cd(p[2 * n + i], -p[3 * n + i]), p[n + i];
    EXPECT_TRUE((q * c).isApprox(Eigen::Matrix2cd::Identity(), 1e-6)) << f << "\n" << q * c;
  }
  // Fully coherent: Q stays finite, with the coherence at the bound.
  NoiseModel coherent(1, 1.0, 0.99);
  Eigen::Matrix2cd one;
  one << 1.0, 1.0, 1.0, 1.0;
  coherent.learn(spectraOf({one}));
  for (int i = 0; i < 20; ++i) coherent.learn(spectraOf({one}));
  const Eigen::VectorXd& p = coherent.precision();
  EXPECT_TRUE(p.allFinite());
  EXPECT_NEAR(std::hypot(p[2], p[3]) / std::sqrt(p[0] * p[1]), 0.99, 1e-9);
}

// Capture weights and products: for any Q and data, W (Q S Q) = |H^H Q Y|^2 / (H^H Q H) and
// tr(Q S) - capture = min_S (Y - H S)^H Q (Y - H S), computed by whitening (Cholesky) and QR.
TEST(NoiseModel, WhitenedResidualIsTheGeneralisedLeastSquaresOne) {
  const size_t k = 1;
  NoiseModel model(k, 1.0, 0.99);
  Eigen::Matrix2cd c;
  c << 1.3, cd(0.5, -0.7), cd(0.5, 0.7), 0.9;
  for (int i = 0; i < 40; ++i) model.learn(spectraOf({c}));
  const Eigen::VectorXd& p = model.precision();
  Eigen::Matrix2cd q;
  q << p[0], cd(p[2], p[3]), cd(p[2], -p[3]), p[1];
  std::mt19937 rng(4);
  std::normal_distribution<double> normal;
  const auto draw = [&] { return cd(normal(rng), normal(rng)); };
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Vector2cd h(draw(), draw());
    Eigen::Matrix2cd s = Eigen::Matrix2cd::Zero();
    std::vector<Eigen::Vector2cd> ys;
    for (int t = 0; t < 3; ++t) {
      ys.emplace_back(draw(), draw());
      s += ys.back() * ys.back().adjoint();
    }
    Eigen::VectorXd products(4);
    model.whitenedProducts(spectraOf({s}), &products);
    const double capture = model.captureWeights(0, h[0], h[1]).dot(products),
                 energy = model.whitenedEnergy(spectraOf({s}));
    // Independent: whiten by L^H (Q = L L^H) and fit by QR.
    const Eigen::Matrix2cd lh = Eigen::LLT<Eigen::Matrix2cd>(q).matrixL().adjoint();
    double residual = 0.0, total = 0.0;
    for (const Eigen::Vector2cd& y : ys) {
      const Eigen::Vector2cd yw = lh * y;
      const Eigen::Matrix<cd, 2, 1> hw = lh * h;
      const Eigen::Matrix<cd, 1, 1> fit = hw.householderQr().solve(yw);
      residual += (yw - hw * fit).squaredNorm();
      total += yw.squaredNorm();
    }
    EXPECT_NEAR(energy, total, 1e-12 * total);
    EXPECT_NEAR(energy - capture, residual, 1e-10 * total);
  }
}

// Noise of both ears with a known, frequency-flat interaural covariance: left a, right
// g (rho a + sqrt(1 - rho^2) b) for independent white a, b (coherence rho, level ratio g^2).
void coherentNoise(std::mt19937_64& rng, double rho, double gain, double std, std::vector<float>* x) {
  std::normal_distribution<double> normal(0.0, std);
  for (size_t i = 0; i + 1 < x->size(); i += 2) {
    const double a = normal(rng), b = normal(rng);
    (*x)[i] = static_cast<float>(a);
    (*x)[i + 1] = static_cast<float>(gain * (rho * a + std::sqrt(1.0 - rho * rho) * b));
  }
}

struct NullMoments {
  double mean = 0.0, variance = 0.0, rate = 0.0;
};

// Moments of the detection statistic (or, with `direction` set and no realignment, of the
// energy captured by that fixed grid direction: the statistic plus its log-likelihood there, in
// units of the noise level) and the active fraction.
template <class Noise>
NullMoments measureNull(AzimuthEstimator& est, size_t settle, size_t windows, Noise noise, int direction = -1) {
  std::vector<float> x(2 * est.windowFrames());
  for (size_t w = 0; w < settle; ++w) {
    noise(&x);
    est.process(x.data(), est.windowFrames());
  }
  double sum = 0.0, sum2 = 0.0;
  size_t actives = 0;
  for (size_t w = 0; w < windows; ++w) {
    noise(&x);
    const WindowResult& r = est.process(x.data(), est.windowFrames());
    const double t = r.statistic + (direction < 0 ? 0.0 : r.log_likelihood[static_cast<size_t>(direction)]);
    sum += t;
    sum2 += t * t;
    actives += r.active;
  }
  NullMoments m;
  m.mean = sum / windows;
  m.variance = sum2 / windows - m.mean * m.mean;
  m.rate = static_cast<double>(actives) / windows;
  return m;
}

// Coherent noise (rho = 0.8, right ear 4 dB louder), there from start-up: to the per-ear white
// model it is a source straight ahead, active in every window, so it is learnt during the
// start-up learning period (noise_learning_s) and on the noise-only windows after it. With the
// cross-spectrum learnt the whitened bins are white, and the energy captured by a FIXED
// direction keeps exactly the white law (Gamma with the Satterthwaite shape and scale of
// computeFixedDirectionLaw: mean and variance within 5 standard errors, for two directions).
// The statistic, the maximum over directions, is calibrated on the white directions' geometry;
// the whitening maps the directions (Q^1/2 H) closer together, so its maximum is slightly
// smaller (-2% of the mean here): the false-alarm rate at 1e-2 stays within a factor 2, on the
// safe side. The per-ear white model on the same noise fires in almost every window.
TEST(AzimuthEstimator, NullLawStaysCalibratedUnderCoherentNoise) {
  const double fs = kemar().sampleRate();
  LikelihoodParams p;
  p.false_alarm_rate = 1e-2;
  p.noise_learning_s = 2.0;
  std::mt19937_64 rng(11);
  const auto noise = [&rng](std::vector<float>* x) { coherentNoise(rng, 0.8, 1.6, 0.01, x); };
  const size_t windows = 3000;
  {
    AzimuthEstimator est(kemar(), fs, p);
    const NullMoments m = measureNull(est, 600, windows, noise);
    const double law_mean = est.nullLocation() + est.nullShape() * est.nullScale();
    EXPECT_NEAR(m.mean, law_mean, 0.03 * law_mean);
    EXPECT_GT(m.rate, p.false_alarm_rate / 2);
    EXPECT_LT(m.rate, p.false_alarm_rate * 2);
  }
  p.interaural_alignment = false;  // the log-likelihood and the statistic from the same frames
  AzimuthEstimator fixed(kemar(), fs, p);
  const double mean = fixed.fixedDirectionShape() * fixed.fixedDirectionScale(),
               var = fixed.fixedDirectionShape() * fixed.fixedDirectionScale() * fixed.fixedDirectionScale();
  for (const int direction : {0, 17}) {
    const NullMoments m = measureNull(fixed, 600, windows, noise, direction);
    EXPECT_NEAR(m.mean, mean, 5.0 * std::sqrt(var / windows)) << direction;
    EXPECT_NEAR(m.variance, var, 5.0 * var * std::sqrt(2.0 / windows)) << direction;
  }
  p.noise_shape_adaptation = 0.0;
  AzimuthEstimator white(kemar(), fs, p);
  EXPECT_GT(measureNull(white, 50, 500, noise).rate, 0.9);
}

// Diffuse noise as two omnidirectional microphones d = 0.18 m apart hear it: per frequency the
// interaural coherence is sinc(2 pi f d / c) (Cook et al. 1955), synthesised exactly in the
// frequency domain (blocks of 2^16 samples, each bin a complex Gaussian pair with that
// correlation). The false-alarm rate at 1e-2 over 4000 windows with the cross-spectrum learnt
// is within a factor 2 of the parameter, and the statistic's mean within 5 standard errors of
// the calibrated law's; the white model's mean lies above it (+0.9, 6 standard errors: the
// free-field coherence is weak above 700 Hz, so the effect is small in this band).
// is within a factor 2 of the parameter; the white model exceeds it.
class DiffuseNoise {
 public:
  DiffuseNoise(double fs, uint64_t seed) : fs_(fs), rng_(seed) {
    in_ = fftw_alloc_complex(kBlock / 2 + 1);
    out_ = static_cast<double*>(fftw_malloc(sizeof(double) * kBlock));
    plan_ = fftw_plan_dft_c2r_1d(static_cast<int>(kBlock), in_, out_, FFTW_ESTIMATE);
  }
  ~DiffuseNoise() {
    fftw_destroy_plan(plan_);
    fftw_free(in_);
    fftw_free(out_);
  }
  void operator()(std::vector<float>* x) {
    for (size_t i = 0; i < x->size() / 2; ++i) {
      if (pos_ == kBlock) refill();
      (*x)[2 * i] = left_[pos_];
      (*x)[2 * i + 1] = right_[pos_];
      ++pos_;
    }
  }

 private:
  static constexpr size_t kBlock = 1 << 16;
  void refill() {
    std::normal_distribution<double> normal(0.0, 1e-3);
    std::vector<cd> a(kBlock / 2 + 1), b(kBlock / 2 + 1);
    for (size_t m = 0; m <= kBlock / 2; ++m) {
      const double kd = 2.0 * kPi * (m * fs_ / kBlock) * 0.18 / 343.0;
      const double rho = kd > 0.0 ? std::sin(kd) / kd : 1.0;
      a[m] = cd(normal(rng_), normal(rng_));
      b[m] = rho * a[m] + std::sqrt(1.0 - rho * rho) * cd(normal(rng_), normal(rng_));
    }
    for (int ear = 0; ear < 2; ++ear) {
      const std::vector<cd>& s = ear == 0 ? a : b;
      for (size_t m = 0; m <= kBlock / 2; ++m) {
        in_[m][0] = s[m].real();
        in_[m][1] = m == 0 || m == kBlock / 2 ? 0.0 : s[m].imag();
      }
      fftw_execute(plan_);
      std::vector<float>& out = ear == 0 ? left_ : right_;
      out.assign(out_, out_ + kBlock);
    }
    pos_ = 0;
  }
  double fs_;
  std::mt19937_64 rng_;
  fftw_complex* in_;
  double* out_;
  fftw_plan plan_;
  std::vector<float> left_, right_;
  size_t pos_ = kBlock;
};

TEST(AzimuthEstimator, FalseAlarmRateIsCalibratedInDiffuseNoise) {
  const double fs = kemar().sampleRate();
  LikelihoodParams p;
  p.false_alarm_rate = 1e-2;
  AzimuthEstimator est(kemar(), fs, p);
  DiffuseNoise noise(fs, 3);
  const NullMoments m = measureNull(est, 600, 4000, std::ref(noise));
  const double rate = m.rate;
  EXPECT_GT(rate, p.false_alarm_rate / 2);
  EXPECT_LT(rate, p.false_alarm_rate * 2);
  p.noise_shape_adaptation = 0.0;
  AzimuthEstimator white(kemar(), fs, p);
  DiffuseNoise same(fs, 3);
  const NullMoments w = measureNull(white, 50, 4000, std::ref(same));
  const double law_mean = est.nullLocation() + est.nullShape() * est.nullScale(),
               law_var = est.nullShape() * est.nullScale() * est.nullScale();
  const double se = std::sqrt(law_var * (1.0 / 4000 + 1.0 / static_cast<double>(p.calibration_windows)));
  EXPECT_NEAR(m.mean, law_mean, 5.0 * se);
  EXPECT_GT(w.mean - m.mean, 3.0 * std::sqrt(2.0 * law_var / 4000));
}

// A 3 s burst (the paper's band noise rendered 2 m away at 57 deg, SNR 20 dB), then 10 s of
// the same sensor noise alone, for 10 seeds; in half of them one noise-only window precedes the
// burst (the estimator's first window, which used to set the noise level 16% low: the best
// direction of a noise-only window captures more than the one degree of freedom per bin its
// residual was divided by, and the burst's active windows then froze that level). The
// false-alarm fraction over the noise after the burst stays in the calibrated band: the
// calibration's measured rate is 0.53-1.35 times the 1e-3 parameter (params.h), so at most
// 1.35e-3 x 2000 = 2.7 expected, and more than 8 has probability < 1e-4 (Poisson); the first
// second of noise (20 windows per seed, where a mislearnt level shows first) has none or one.
TEST(AzimuthEstimator, FalseAlarmRateAfterABurstIsTheCalibratedOne) {
  const double fs = kemar().sampleRate();
  AzimuthEstimator est(kemar(), fs);
  size_t false_alarms = 0, early = 0, windows = 0;
  std::vector<float> x(2 * est.windowFrames());
  for (uint64_t seed = 0; seed < 10; ++seed) {
    est.reset();
    RendererParams rp;
    rp.snr_db = 20.0;
    rp.noise_seed = seed + 1;
    BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 11 + seed), rp);
    std::mt19937_64 rng(100 + seed);
    std::normal_distribution<float> normal(0.0f, static_cast<float>(ren.noiseStd()));
    const auto noise = [&] {
      for (float& v : x) v = normal(rng);
    };
    if (seed % 2 == 1) {
      noise();
      est.process(x.data(), est.windowFrames());
    }
    const Eigen::Vector2d source(2.0 * std::cos(1.0), 2.0 * std::sin(1.0));
    size_t detected = 0;
    for (int w = 0; w < 60; ++w) {
      ren.render(source, source, x.data(), est.windowFrames());
      detected += est.process(x.data(), est.windowFrames()).active;
    }
    EXPECT_EQ(detected, 60u);
    for (size_t w = 0; w < 200; ++w) {
      noise();
      const bool active = est.process(x.data(), est.windowFrames()).active;
      false_alarms += active;
      early += active && w < 20;
      ++windows;
    }
  }
  EXPECT_LE(false_alarms, 8u) << false_alarms << " of " << windows;
  EXPECT_LE(early, 1u);
}

// A noise that gets 6 dB louder while a source is on: every window looks active, so noise-only
// windows cannot teach the new level. The residual stays above what the model predicts and the
// level is re-learnt from it (noise_changed reported); once the source stops, the false-alarm
// rate is back at its design value instead of every window active.
TEST(AzimuthEstimator, RelearnsALouderNoiseWhileASourceIsActive) {
  const double fs = kemar().sampleRate();
  AzimuthEstimator est(kemar(), fs);
  RendererParams rp;
  rp.snr_db = 15.0;
  BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 5), rp);
  std::vector<float> x(2 * est.windowFrames());
  std::mt19937_64 rng(8);
  std::normal_distribution<float> normal(0.0f, static_cast<float>(ren.noiseStd()));
  const Eigen::Vector2d source(1.5, -0.5);
  const float louder = static_cast<float>(std::sqrt(3.0));
  for (int w = 0; w < 20; ++w) {
    ren.render(source, source, x.data(), est.windowFrames());
    est.process(x.data(), est.windowFrames());
  }
  const double quiet = est.process(x.data(), est.windowFrames()).noise_variance;
  bool changed = false;
  for (int w = 0; w < 100; ++w) {
    ren.render(source, source, x.data(), est.windowFrames());
    for (float& v : x) v += louder * normal(rng);  // four times the noise power
    changed = est.process(x.data(), est.windowFrames()).noise_changed || changed;
  }
  EXPECT_TRUE(changed);
  const double loud = est.process(x.data(), est.windowFrames()).noise_variance;
  EXPECT_GT(loud, 2.5 * quiet);
  size_t actives = 0;
  for (int w = 0; w < 200; ++w) {
    for (float& v : x) v = 2.0f * normal(rng);
    actives += est.process(x.data(), est.windowFrames()).active;
  }
  EXPECT_LE(actives, 3u);
}

// The whitened likelihood equals an independent computation: after learning a coherent noise,
// the likelihood of a rendered source plus that noise is, up to a constant,
// -(1/s2) sum_{t,f} min_S |L^H (Y - H S)|^2 with Q = L L^H the learnt precision (Cholesky),
// Y the naive DFT of the Hann-windowed frames realigned as the estimator reports, H the model
// with the realignment's phase, and S fitted by QR.
TEST(AzimuthEstimator, MatchesBruteForceWhitenedLikelihood) {
  const double fs = kemar().sampleRate();
  LikelihoodParams p;
  p.noise_learning_s = 5.0;
  AzimuthEstimator est(kemar(), fs, p);
  std::mt19937_64 rng(12);
  std::vector<float> x(2 * est.windowFrames()), noise(2 * est.windowFrames());
  for (int w = 0; w < 100; ++w) {
    coherentNoise(rng, 0.7, 0.8, 0.01, &x);
    est.process(x.data(), est.windowFrames());
  }
  RendererParams rp;
  rp.snr_db = std::numeric_limits<double>::infinity();
  BinauralRenderer ren(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 3, 0.02), rp);
  ren.render(Eigen::Vector2d(1.2, 1.4), Eigen::Vector2d(1.2, 1.4), x.data(), est.windowFrames());
  coherentNoise(rng, 0.7, 0.8, 0.01, &noise);
  for (size_t i = 0; i < x.size(); ++i) x[i] += noise[i];
  const Eigen::VectorXd q = est.noiseModel().precision();  // the window's Q (learning follows it)
  const WindowResult& r = est.process(x.data(), est.windowFrames());
  ASSERT_TRUE(r.active);
  const int d = r.alignment_samples;
  const long left_shift = -static_cast<long>(std::floor(d / 2.0)), right_shift = d + left_shift;
  const size_t n = est.frameLength(), lo = static_cast<size_t>(std::ceil(p.band_low_hz * n / fs)),
               hi = static_cast<size_t>(std::floor(p.band_high_hz * n / fs)), k = hi - lo + 1;
  ASSERT_EQ(k, est.bins());
  std::vector<double> brute(kemar().size(), 0.0);
  for (size_t g = 0; g < kemar().size(); g += 7) {
    const HrtfBins h = kemar().frequencyResponse(g, n, lo, hi);
    for (size_t t = 0; t < est.framesPerWindow(); ++t)
      for (size_t b = lo; b <= hi; ++b) {
        const size_t f = b - lo;
        Eigen::Vector2cd y = Eigen::Vector2cd::Zero();
        const long base = static_cast<long>(est.frameMargin() + t * est.hop());
        for (size_t i = 0; i < n; ++i) {
          const double w = 0.5 - 0.5 * std::cos(2 * kPi * i / n);
          const cd e = std::polar(1.0, -2 * kPi * double(b * i % n) / n);
          y[0] += w * x[2 * (base + left_shift + static_cast<long>(i))] * e;
          y[1] += w * x[2 * (base + right_shift + static_cast<long>(i)) + 1] * e;
        }
        // Q applies to the realigned data with the right ear's phase e^{j w d} removed.
        const cd rotation = std::polar(1.0, 2 * kPi * double(b) * d / n);
        Eigen::Matrix2cd qf;
        qf << q[f], cd(q[2 * k + f], q[3 * k + f]), cd(q[2 * k + f], -q[3 * k + f]), q[k + f];
        const Eigen::Matrix2cd lh = Eigen::LLT<Eigen::Matrix2cd>(qf).matrixL().adjoint();
        const Eigen::Vector2cd yw = lh * Eigen::Vector2cd(y[0], y[1] * std::conj(rotation));
        const Eigen::Matrix<cd, 2, 1> hw = lh * Eigen::Vector2cd(h.left[f], h.right[f]);
        const Eigen::Matrix<cd, 1, 1> s = hw.householderQr().solve(yw);
        brute[g] -= (yw - hw * s).squaredNorm();
      }
  }
  const double s2 = r.noise_variance * [&] {
    double w2 = 0;
    for (size_t i = 0; i < n; ++i) w2 += std::pow(0.5 - 0.5 * std::cos(2 * kPi * i / n), 2);
    return w2;
  }();
  for (size_t g = 7; g < kemar().size(); g += 7)
    EXPECT_NEAR(r.log_likelihood[g] - r.log_likelihood[0], (brute[g] - brute[0]) / s2,
                1e-6 * std::abs(brute[g] - brute[0]) / s2 + 1e-6)
        << g;
}

}  // namespace
}  // namespace binloc

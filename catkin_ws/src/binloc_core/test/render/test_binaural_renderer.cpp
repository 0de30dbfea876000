#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "binloc/rt/angles.h"
#include "binloc/hrtf/real_dft.h"
#include "binloc/render/binaural_renderer.h"

namespace binloc {
namespace {

const HrtfSet& kemar() {
  static const HrtfSet set = HrtfSet::load(kDefaultSofaPath, 1.0);
  return set;
}

Eigen::Vector2d at(double azimuth_deg, double r) {
  return r * Eigen::Vector2d(std::cos(deg2rad(azimuth_deg)), std::sin(deg2rad(azimuth_deg)));
}

std::vector<float> renderStatic(const Eigen::Vector2d& p, size_t frames, std::unique_ptr<SignalSource> src,
                                double snr_db = INFINITY) {
  RendererParams params;
  params.snr_db = snr_db;
  BinauralRenderer r(kemar(), kemar().sampleRate(), std::move(src), params);
  std::vector<float> out(2 * frames);
  r.render(p, p, out.data(), frames);
  return out;
}

std::vector<float> channel(const std::vector<float>& x, int c) {
  std::vector<float> y(x.size() / 2);
  for (size_t i = 0; i < y.size(); ++i) y[i] = x[2 * i + c];
  return y;
}

// Lag (samples, fractional by parabolic fit) maximising sum a[n] b[n + lag] over |lag| <= max_lag.
double xcorrLag(const std::vector<float>& a, const std::vector<float>& b, int max_lag) {
  std::vector<double> c(2 * max_lag + 1, 0.0);
  for (int lag = -max_lag; lag <= max_lag; ++lag)
    for (size_t n = max_lag; n + max_lag < a.size(); ++n) c[lag + max_lag] += a[n] * b[n + lag];
  size_t best = 0;
  for (size_t i = 1; i < c.size(); ++i)
    if (c[i] > c[best]) best = i;
  double frac = 0.0;
  if (best > 0 && best + 1 < c.size())
    frac = 0.5 * (c[best - 1] - c[best + 1]) / (c[best - 1] - 2 * c[best] + c[best + 1]);
  return static_cast<double>(best) - max_lag + frac;
}

double rms(const std::vector<float>& x) {
  double p = 0;
  for (float v : x) p += static_cast<double>(v) * v;
  return std::sqrt(p / x.size());
}

// The interaural delay of the rendered signals (lag of the cross-correlation of the two ears
// for white noise) is the HRIRs' (lag of the cross-correlation of h_L and h_R, which is what
// the ears' cross-correlation converges to for a white source), off the grid too.
TEST(BinauralRenderer, InterauralDelayMatchesTheHrirs) {
  const double fs = kemar().sampleRate();
  for (double deg : {0.0, 30.0, 62.5, 90.0, -45.0, 150.0}) {
    const auto out = renderStatic(at(deg, 1.4), 44100, std::make_unique<WhiteNoiseSource>(fs, 5));
    const double lag = xcorrLag(channel(out, 0), channel(out, 1), 45);  // right lags left by ITD
    HrirPair h = kemar().at(deg2rad(deg));
    for (auto* v : {&h.left, &h.right}) {  // zero margins: every lag sees the whole responses
      v->insert(v->begin(), 45, 0.0f);
      v->insert(v->end(), 45, 0.0f);
    }
    EXPECT_NEAR(lag, xcorrLag(h.left, h.right, 45), 0.1) << deg;
    // And it has the sign and size of the set's broadband-delay ITD (low-frequency estimate).
    EXPECT_NEAR(lag / fs, kemar().itd(kemar().nearestIndex(deg2rad(deg))), 0.1e-3) << deg;
  }
}

// Level follows 1/r and the propagation delay is r/c (same source signal at 1, 2 and 4 m).
TEST(BinauralRenderer, LevelFollowsInverseDistanceAndDelayFollowsDistance) {
  const double fs = kemar().sampleRate();
  std::vector<std::vector<float>> left;
  for (double r : {1.0, 2.0, 4.0})
    left.push_back(channel(renderStatic(at(20, r), 44100, std::make_unique<BandNoiseSource>(fs, 1500, 2000, 9)), 0));
  EXPECT_NEAR(rms(left[0]) / rms(left[1]), 2.0, 0.02);
  EXPECT_NEAR(rms(left[0]) / rms(left[2]), 4.0, 0.04);
  // Cross-correlation over +-200 samples: 1 m more is 128.6 samples later.
  EXPECT_NEAR(xcorrLag(left[0], left[1], 200), fs / 343.0, 0.1);
}

TEST(BinauralRenderer, NoiseRealisesTheSnrDefinition) {
  // A silent source: what comes out is the sensor noise, at the level the SNR definition gives.
  const double fs = kemar().sampleRate();
  RendererParams params;
  params.snr_db = 10.0;
  BinauralRenderer r(kemar(), fs, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 1, 0.1), params);
  std::vector<float> out(2 * 44100);
  r.render(at(0, 1.0), at(0, 1.0), out.data(), 44100);
  // Signal at 1 m ahead, noise-free, with the same source, for the reference power.
  const auto clean = renderStatic(at(0, 1.0), 44100, std::make_unique<BandNoiseSource>(fs, 1000, 1000, 1, 0.1));
  const double ps = 0.5 * (std::pow(rms(channel(clean, 0)), 2) + std::pow(rms(channel(clean, 1)), 2));
  std::vector<float> noise(out.size());
  for (size_t i = 0; i < out.size(); ++i) noise[i] = out[i] - clean[i];
  EXPECT_NEAR(rms(noise), r.noiseStd(), 0.01 * r.noiseStd());
  EXPECT_NEAR(10.0 * std::log10(ps / (r.noiseStd() * r.noiseStd())), 10.0, 0.3);
}

// Chunked calls give exactly the one-call result (the renderer streams).
TEST(BinauralRenderer, StreamsAcrossCalls) {
  const double fs = kemar().sampleRate();
  BinauralRenderer one(kemar(), fs, std::make_unique<WhiteNoiseSource>(fs, 2));
  BinauralRenderer many(kemar(), fs, std::make_unique<WhiteNoiseSource>(fs, 2));
  const size_t n = 64 * 40;
  std::vector<float> a(2 * n), b(2 * n);
  one.render(at(10, 2.0), at(70, 1.0), a.data(), n);
  const size_t chunk = 64 * 8;
  for (size_t k = 0; k < n / chunk; ++k) {
    const double f0 = static_cast<double>(k) / (n / chunk), f1 = static_cast<double>(k + 1) / (n / chunk);
    many.render(at(10, 2.0) + f0 * (at(70, 1.0) - at(10, 2.0)), at(10, 2.0) + f1 * (at(70, 1.0) - at(10, 2.0)),
                b.data() + 2 * k * chunk, chunk);
  }
  for (size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 1e-6) << i;
}

// A 500 Hz tone circling the head fast (half a turn in 0.5 s) stays a clean tone: direction
// changes put no click energy above 4 kHz (a hard HRIR switch every block would).
TEST(BinauralRenderer, MovingSourceMakesNoClicks) {
  const double fs = kemar().sampleRate();
  AudioBuffer tone;
  tone.sample_rate = fs;
  tone.channels = 1;
  for (size_t i = 0; i < 44100; ++i) tone.samples.push_back(static_cast<float>(0.3 * std::sin(2 * kPi * 500 * i / fs)));
  RendererParams params;
  params.snr_db = INFINITY;
  BinauralRenderer r(kemar(), fs, std::make_unique<WavSource>(tone, fs), params);
  const size_t n = 22050, steps = 50;
  std::vector<float> out(2 * n);
  for (size_t k = 0; k < steps; ++k)
    r.render(at(-90 + 180.0 * k / steps, 1.5), at(-90 + 180.0 * (k + 1) / steps, 1.5), out.data() + 2 * k * (n / steps),
             n / steps);
  for (int c = 0; c < 2; ++c) {
    auto x = channel(out, c);
    const size_t m = 16384;
    std::vector<float> seg(x.begin() + 2048, x.begin() + 2048 + m);
    for (size_t i = 0; i < m; ++i)
      seg[i] *= static_cast<float>(0.5 - 0.5 * std::cos(2 * kPi * i / m));  // Hann: no leakage
    const auto X = realDft(seg.data(), m, m);
    double high = 0, total = 0;
    for (size_t k = 1; k < X.size(); ++k) {
      total += std::norm(X[k]);
      if (k * fs / m > 4000) high += std::norm(X[k]);
    }
    EXPECT_LT(high / total, 1e-5) << "ear " << c;
  }
}

}  // namespace
}  // namespace binloc

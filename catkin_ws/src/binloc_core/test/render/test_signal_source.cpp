#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "binloc/hrtf/real_dft.h"
#include "binloc/render/signal_source.h"

namespace binloc {
namespace {

constexpr double kFs = 44100.0;

double meanPower(const std::vector<float>& x, size_t from = 0) {
  double p = 0;
  for (size_t i = from; i < x.size(); ++i) p += static_cast<double>(x[i]) * x[i];
  return p / static_cast<double>(x.size() - from);
}

TEST(BandNoiseSource, HasItsPowerInsideItsBand) {
  BandNoiseSource s(kFs, 1000.0, 1000.0, 7, 0.2);
  std::vector<float> x(static_cast<size_t>(4 * kFs));
  s.generate(x.data(), x.size());
  EXPECT_NEAR(meanPower(x) / (0.2 * 0.2), 1.0, 0.03);
  // Periodogram: power within [400, 1700] Hz vs outside [250, 3000] Hz.
  const size_t n = 1 << 16;
  const auto X = realDft(x.data(), n, n);
  double inside = 0, outside = 0, total = 0;
  for (size_t k = 1; k < X.size(); ++k) {
    const double f = k * kFs / n, p = std::norm(X[k]);
    total += p;
    if (f >= 400 && f <= 1700) inside += p;
    if (f < 250 || f > 3000) outside += p;
  }
  EXPECT_GT(inside / total, 0.85);
  EXPECT_LT(outside / total, 0.02);
  EXPECT_DOUBLE_EQ(s.bandLowHz(), 500.0);
  EXPECT_DOUBLE_EQ(s.bandHighHz(), 1500.0);
  // The spectral density integrates to the power and is 3 dB down at the band edges.
  double integral = 0;
  for (double f = 0.5; f < kFs / 2; f += 1.0) integral += s.spectralDensity(f);
  EXPECT_NEAR(integral / s.power(), 1.0, 1e-3);
  EXPECT_NEAR(s.spectralDensity(500.0) / s.spectralDensity(std::sqrt(500.0 * 1500.0)), 0.5, 0.05);
}

TEST(SignalSources, AreReproducibleFromTheirSeed) {
  WhiteNoiseSource a(kFs, 3), b(kFs, 3), c(kFs, 4);
  std::vector<float> xa(100), xb(100), xc(100);
  a.generate(xa.data(), 100);
  b.generate(xb.data(), 100);
  c.generate(xc.data(), 100);
  EXPECT_EQ(xa, xb);
  EXPECT_NE(xa, xc);
}

TEST(IntermittentSource, IsOnForItsDutyCycleWithoutSteps) {
  IntermittentSource s(std::make_unique<WhiteNoiseSource>(kFs, 1, 0.1), kFs, 0.5, 0.3);
  std::vector<float> x(static_cast<size_t>(2 * kFs));
  s.generate(x.data(), x.size());
  size_t zeros = 0;
  for (float v : x) zeros += v == 0.0f;
  EXPECT_NEAR(1.0 - static_cast<double>(zeros) / x.size(), 0.3, 0.01);
  // On-segment power close to the inner power (ramps excluded by taking the middle).
  std::vector<float> mid(x.begin() + 1000, x.begin() + 6000);  // on for 6615 samples
  EXPECT_NEAR(meanPower(mid) / s.power(), 1.0, 0.05);
}

TEST(WavSource, LoopsTheRecording) {
  AudioBuffer a;
  a.sample_rate = kFs;
  a.channels = 2;
  a.samples = {0.1f, 9.f, 0.2f, 9.f, 0.3f, 9.f};
  WavSource s(a, kFs);
  std::vector<float> x(7);
  s.generate(x.data(), 7);
  EXPECT_EQ(x, (std::vector<float>{0.1f, 0.2f, 0.3f, 0.1f, 0.2f, 0.3f, 0.1f}));
  EXPECT_THROW(WavSource(a, 48000.0), std::invalid_argument);
}

}  // namespace
}  // namespace binloc

#include <cmath>

#include <gtest/gtest.h>

#include "binloc/rt/angles.h"
#include "binloc/io/resample.h"

namespace binloc {
namespace {

// A 1 kHz tone resampled 48 kHz -> 44.1 kHz must be the same tone sampled at the new rate
// (a band-limited signal far below both Nyquist frequencies is reproduced exactly by ideal
// resampling; the sinc converter must get close away from the edges).
TEST(Resample, ToneKeepsFrequencyAmplitudeAndPhase) {
  AudioBuffer in;
  in.sample_rate = 48000;
  in.channels = 2;
  const size_t n = 4800;
  for (size_t i = 0; i < n; ++i) {
    const double t = i / in.sample_rate;
    in.samples.push_back(static_cast<float>(0.5 * std::sin(2 * kPi * 1000 * t)));
    in.samples.push_back(static_cast<float>(0.25 * std::cos(2 * kPi * 1000 * t)));
  }
  const AudioBuffer out = resample(in, 44100);
  EXPECT_DOUBLE_EQ(out.sample_rate, 44100);
  EXPECT_EQ(out.channels, 2);
  EXPECT_NEAR(static_cast<double>(out.frames()), n * 44100.0 / 48000.0, 2.0);
  double max_err = 0;
  for (size_t i = 500; i + 500 < out.frames(); ++i) {
    const double t = i / 44100.0;
    max_err = std::max(max_err, std::abs(out.samples[2 * i] - 0.5 * std::sin(2 * kPi * 1000 * t)));
    max_err = std::max(max_err, std::abs(out.samples[2 * i + 1] - 0.25 * std::cos(2 * kPi * 1000 * t)));
  }
  EXPECT_LT(max_err, 1e-3);
}

TEST(Resample, SameRateIsACopyAndBadRateThrows) {
  AudioBuffer in;
  in.sample_rate = 8000;
  in.channels = 1;
  in.samples = {0.1f, 0.2f, 0.3f};
  EXPECT_EQ(resample(in, 8000).samples, in.samples);
  EXPECT_THROW(resample(in, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace binloc

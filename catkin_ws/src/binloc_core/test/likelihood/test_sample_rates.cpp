// Stage 1 at every rate a sound card or a recording gives: the default parameters (frames and
// hops in seconds) hold at 16, 22.05, 32, 44.1, 48 and 96 kHz with the HRTF loaded at that rate,
// and a rendered source is localised at each.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "binloc/likelihood/azimuth_estimator.h"
#include "binloc/render/binaural_renderer.h"
#include "binloc/rt/angles.h"

namespace binloc {
namespace {

class SampleRate : public ::testing::TestWithParam<double> {};

// Frames and hops are the parameters' seconds rounded at the rate, and the 50 ms window holds two
// frames at every rate (the alignment margin grows with the rate as the ITD in samples does).
TEST_P(SampleRate, DefaultFramesRoundToTheRateAndTwoFitTheWindow) {
  const double fs = GetParam();
  const HrtfSet hrtf = HrtfSet::load(kDefaultSofaPath, 5.0, fs);
  LikelihoodParams p;
  p.calibration_windows = 100;
  const AzimuthEstimator est(hrtf, fs, p);
  EXPECT_EQ(est.frameLength(), static_cast<size_t>(std::lround(p.frame_s * fs)));
  EXPECT_EQ(est.hop(), static_cast<size_t>(std::lround(p.hop_s * fs)));
  EXPECT_EQ(est.windowFrames(), static_cast<size_t>(std::lround(p.window_s * fs)));
  EXPECT_EQ(est.framesPerWindow(), 2u);
  EXPECT_LE(est.frameLength() + est.hop() + 2 * est.frameMargin(), est.windowFrames());
}

// Band noise (the paper's, 20 dB SNR) from 40 deg left and from 120 deg right-behind, 1.5 m away,
// rendered with the HRTF at the rate: over 20 windows each, every window active and the median
// error of the best azimuth (or of its front/back mirror) under 1 deg, the worst under 3 deg
// (at 44.1 kHz the single-window spread there is ~0.2 deg RMS, test_azimuth_estimator).
TEST_P(SampleRate, LocalisesARenderedSource) {
  const double fs = GetParam();
  const HrtfSet hrtf = HrtfSet::load(kDefaultSofaPath, 1.0, fs);
  AzimuthEstimator est(hrtf, fs);
  for (const double truth_deg : {40.0, -120.0}) {
    const double truth = deg2rad(truth_deg);
    const Eigen::Vector2d source = 1.5 * Eigen::Vector2d(std::cos(truth), std::sin(truth));
    BinauralRenderer renderer(hrtf, fs, std::make_unique<BandNoiseSource>(fs, 1000.0, 1000.0, 7));
    std::vector<float> x(2 * est.windowFrames());
    std::vector<double> errors;
    for (int w = 0; w < 21; ++w) {
      renderer.render(source, source, x.data(), est.windowFrames());
      const WindowResult& r = est.process(x.data(), est.windowFrames());
      if (w == 0) continue;  // the renderer's delay line is still filling
      ASSERT_TRUE(r.valid) << fs << " Hz";
      EXPECT_TRUE(r.active) << fs << " Hz, window " << w;
      errors.push_back(std::min(std::abs(rad2deg(angleDiff(r.best_azimuth, truth))),
                                std::abs(rad2deg(angleDiff(r.best_azimuth, frontBackMirror(truth))))));
    }
    std::sort(errors.begin(), errors.end());
    std::printf("%6.0f Hz, source at %4.0f deg: median error %.2f deg, worst %.2f deg\n", fs, truth_deg,
                errors[errors.size() / 2], errors.back());
    EXPECT_LT(errors[errors.size() / 2], 1.0) << fs << " Hz, source at " << truth_deg << " deg";
    EXPECT_LT(errors.back(), 3.0) << fs << " Hz, source at " << truth_deg << " deg";
  }
}

INSTANTIATE_TEST_SUITE_P(CardAndFileRates, SampleRate,
                         ::testing::Values(16000.0, 22050.0, 32000.0, 44100.0, 48000.0, 96000.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return std::to_string(static_cast<int>(info.param)) + "Hz";
                         });

}  // namespace
}  // namespace binloc

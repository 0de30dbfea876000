// Bad numbers at the component with the library's real stages (issue 11): rendered audio of a
// source heard by a head that slides and turns, with NaN and Inf chunks throughout and two
// bursts of digital silence. The windows holding them are counted exactly and not analysed,
// every posterior is finite, and the estimate still converges to the truth, as it does on the
// same audio without the faults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "binloc/rt/angles.h"
#include "binloc/component/maths_pipeline.h"
#include "binloc/likelihood/clipping.h"
#include "binloc/likelihood/params.h"
#include "rendered_feed.h"

using namespace binloc;
using namespace binloc::component;

namespace {

constexpr int kCycles = 160;  // 8 s

// Chunk n: a NaN sample when n % 23 == 3, +Inf and -Inf when n % 29 == 8, and all zeros for
// chunks 100 .. 109 and 250 .. 259 (each covers two whole 5-chunk windows).
bool silentChunk(std::uint64_t n) { return (n >= 100 && n < 110) || (n >= 250 && n < 260); }
int nonFiniteSamples(std::uint64_t n) {
  if (silentChunk(n)) return 0;
  return (n % 23 == 3 ? 1 : 0) + (n % 29 == 8 ? 2 : 0);
}
void injectFaults(std::uint64_t n, float* x, int frames) {
  if (silentChunk(n)) std::fill(x, x + 2 * frames, 0.0f);
  if (n % 23 == 3 && !silentChunk(n)) x[2 * 17] = std::numeric_limits<float>::quiet_NaN();
  if (n % 29 == 8 && !silentChunk(n)) {
    x[2 * 100 + 1] = std::numeric_limits<float>::infinity();
    x[2 * 300] = -std::numeric_limits<float>::infinity();
  }
}

struct Outcome {
  StatePort state;
  double final_error = 0.0;  // m, moment-matched estimate against the true source, in odom
  double final_entropy = 0.0;
  int posteriors = 0, nonfinite_posteriors = 0;
};

Outcome run(const HrtfSet& hrtf, const RenderedFeed::Shape& faults) {
  MathsConfig config;
  config.sample_rate = RenderedFeed::kRate;
  Attributes attributes;
  attributes.phase_lock = false;  // the releases are driven by the test
  Component component(std::make_unique<MathsPipeline>(config), attributes);
  // 1.6 m along odom y while turning 0.6 rad/s: parallax for the range, rotation for front/back.
  RenderedFeed feed(hrtf, Eigen::Vector2d(1.5, 1.0), [](double t) { return Pose2{0.0, 0.2 * t, wrapAngle(0.6 * t)}; });
  Outcome r;
  std::uint64_t seq = 0;
  for (int c = 0; c < kCycles; ++c) {
    feed.cycle(component, faults);
    const PosteriorPort& p = component.posteriorPort().front();
    if (p.header.seq == seq) continue;
    seq = p.header.seq;
    ++r.posteriors;
    r.nonfinite_posteriors += allFinite(p) ? 0 : 1;
  }
  r.state = component.statePort().front();
  const PosteriorPort& p = component.posteriorPort().front();
  const TrackValue& track = p.tracks[0];
  const Eigen::Vector2d estimate = p.head_in_odom.transform(Eigen::Vector2d(track.mean[0], track.mean[1]));
  r.final_error = (estimate - feed.source()).norm();
  r.final_entropy = track.entropy;
  return r;
}

}  // namespace

TEST(ComponentBadNumbers, RenderedAudioWithNaNInfAndSilenceStillConverges) {
  const HrtfSet hrtf = HrtfSet::load(kDefaultSofaPath, 1.0, RenderedFeed::kRate);
  const Outcome clean = run(hrtf, nullptr);
  const Outcome faulty = run(hrtf, injectFaults);

  // The expected counts, from the schedule. Each cycle's window is the newest window_s of
  // audio: whole chunks, the last of them the cycle's fifth.
  const std::uint64_t per_window =
      static_cast<std::uint64_t>(std::lround(LikelihoodParams{}.window_s * RenderedFeed::kRate / RenderedFeed::kChunk));
  ASSERT_EQ(per_window * RenderedFeed::kChunk, static_cast<std::uint64_t>(std::lround(0.05 * RenderedFeed::kRate)));
  std::uint64_t chunks = 0, samples = 0, nonfinite_windows = 0, silent_windows = 0;
  for (std::uint64_t n = 0; n < 5u * kCycles; ++n) {
    chunks += nonFiniteSamples(n) > 0;
    samples += static_cast<std::uint64_t>(nonFiniteSamples(n));
  }
  for (std::uint64_t w = 0; w < kCycles; ++w) {
    bool nonfinite = false, silent = true;
    for (std::uint64_t n = 5 * (w + 1) - per_window; n < 5 * (w + 1); ++n) {
      nonfinite = nonfinite || nonFiniteSamples(n) > 0;
      silent = silent && silentChunk(n);
    }
    nonfinite_windows += nonfinite;
    silent_windows += silent;
  }
  const StatePort& s = faulty.state;
  EXPECT_EQ(s.windows, static_cast<std::uint64_t>(kCycles));
  EXPECT_EQ(s.nonfinite_chunks, chunks);
  EXPECT_EQ(s.nonfinite_samples, samples);
  EXPECT_EQ(s.nonfinite_windows, nonfinite_windows);
  EXPECT_EQ(s.silent_windows, silent_windows);
  EXPECT_EQ(silent_windows, 4u);
  EXPECT_EQ(s.posterior_rejections, 0u);
  EXPECT_EQ(s.filter.total(), 0u) << "stage 1 refused the bad windows: nothing bad reached the filter";
  EXPECT_EQ(clean.state.nonfinite_windows + clean.state.silent_windows + clean.state.nonfinite_chunks, 0u);

  // Every posterior finite; the filter predicted through the refused windows (one step each).
  EXPECT_EQ(faulty.nonfinite_posteriors, 0);
  EXPECT_EQ(faulty.posteriors, kCycles);
  EXPECT_EQ(s.filter_steps, static_cast<std::uint64_t>(kCycles));

  RecordProperty("refused_windows", static_cast<int>(nonfinite_windows + silent_windows));
  RecordProperty("final_error_mm", static_cast<int>(std::lround(1000.0 * faulty.final_error)));
  RecordProperty("final_error_clean_mm", static_cast<int>(std::lround(1000.0 * clean.final_error)));
  RecordProperty("final_entropy_x100", static_cast<int>(std::lround(100.0 * faulty.final_entropy)));
  RecordProperty("final_entropy_clean_x100", static_cast<int>(std::lround(100.0 * clean.final_entropy)));
  EXPECT_LT(clean.final_error, 0.15);
  EXPECT_LT(faulty.final_error, 0.15);
  EXPECT_TRUE(std::isfinite(faulty.final_entropy));
}

// Chunks 200 .. 239 (windows 40 .. 47) amplified 50 times into the rails: every sample counted as
// clipped by its chunk, exactly those eight windows refused as clipped (not as silent or
// non-finite), nothing reaching the filter, and the estimate converging as on the clean audio.
TEST(ComponentBadNumbers, ClippedAudioIsCountedAndItsWindowsRefused) {
  const HrtfSet hrtf = HrtfSet::load(kDefaultSofaPath, 1.0, RenderedFeed::kRate);
  std::uint64_t clipped_samples = 0;
  const Outcome r = run(hrtf, [&clipped_samples](std::uint64_t n, float* x, int frames) {
    if (n < 200 || n >= 240) return;
    for (float* v = x; v < x + 2 * frames; ++v) {
      *v = std::clamp(50.0f * *v, -1.0f, 1.0f);
      clipped_samples += std::abs(*v) >= kClipLevel;
    }
  });
  const StatePort& s = r.state;
  EXPECT_EQ(s.clipped_chunks, 40u);
  EXPECT_EQ(s.clipped_samples, clipped_samples);
  EXPECT_GT(clipped_samples, 40u * 2 * RenderedFeed::kChunk / 2) << "most of them";
  EXPECT_EQ(s.clipped_windows, 8u);
  EXPECT_EQ(s.silent_windows + s.nonfinite_windows + s.nonfinite_chunks, 0u);
  EXPECT_EQ(s.filter.total(), 0u);
  EXPECT_EQ(r.nonfinite_posteriors, 0);
  EXPECT_LT(r.final_error, 0.15);
}

// The audio in port: windows from the chunk stream, their timestamps, loss detection, and the
// non-finite samples it counts and marks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "binloc/component/audio_input.h"
#include "binloc/likelihood/clipping.h"

using namespace binloc::component;
using binloc::kClipLevel;

namespace {
constexpr double kRate = 1000.0;

// A chunk whose samples encode their own index (left = i, right = -i).
std::unique_ptr<AudioChunk> chunk(std::uint64_t first, std::uint32_t frames, std::uint32_t xruns = 0) {
  auto c = std::make_unique<AudioChunk>();
  c->first_sample_index = first;
  c->frames = frames;
  c->xrun_count = xruns;
  c->stamp = 100.0 + static_cast<double>(first) / kRate;
  c->arrival_ns = static_cast<std::int64_t>(first) * 1000000;
  for (std::uint32_t f = 0; f < frames; ++f) {
    c->samples[2 * f] = static_cast<float>(first + f);
    c->samples[2 * f + 1] = -static_cast<float>(first + f);
  }
  return c;
}
}  // namespace

TEST(AudioAccumulator, GivesTheNewestWindowWithItsCentreTime) {
  AudioAccumulator acc(kRate, 25);
  Exception gap;
  ASSERT_TRUE(acc.ingest(*chunk(0, 10), gap));
  ASSERT_TRUE(acc.ingest(*chunk(10, 10), gap));
  EXPECT_FALSE(acc.windowReady());  // 20 < 25 frames
  ASSERT_TRUE(acc.ingest(*chunk(20, 10), gap));
  ASSERT_TRUE(acc.windowReady());
  std::vector<float> w(50);
  const double t = acc.takeWindow(w.data());
  // frames 5..29; centre sample index 5 + 12.5 = 17.5 -> 100 + 17.5 ms
  EXPECT_NEAR(t, 100.0175, 1e-12);
  EXPECT_EQ(w[0], 5.0f);
  EXPECT_EQ(w[1], -5.0f);
  EXPECT_EQ(w[48], 29.0f);
  EXPECT_FALSE(acc.windowReady());  // nothing new since
  EXPECT_EQ(acc.lastArrivalNs(), 20 * 1000000);
}

TEST(AudioAccumulator, WindowsStayContiguousAcrossTheRingWrap) {
  AudioAccumulator acc(kRate, 30);
  Exception gap;
  std::vector<float> w(60);
  for (std::uint64_t first = 0; first < 200000; first += 4096) {
    ASSERT_TRUE(acc.ingest(*chunk(first, 4096), gap));
    acc.takeWindow(w.data());
    for (int f = 0; f < 30; ++f) ASSERT_EQ(w[2 * f], static_cast<float>(first + 4096 - 30 + f));
  }
}

TEST(AudioAccumulator, AnIndexJumpIsAGapAndRestartsTheHistory) {
  AudioAccumulator acc(kRate, 25);
  Exception gap;
  ASSERT_TRUE(acc.ingest(*chunk(0, 30), gap));
  EXPECT_FALSE(acc.ingest(*chunk(40, 10), gap));
  EXPECT_EQ(gap.code, ExceptionCode::kAudioGap);
  EXPECT_NE(std::string(gap.detail).find("10 samples lost before sample index 40"), std::string::npos) << gap.detail;
  EXPECT_EQ(acc.gaps(), 1u);
  EXPECT_FALSE(acc.windowReady());  // a window never spans a gap
  ASSERT_TRUE(acc.ingest(*chunk(50, 20), gap));
  ASSERT_TRUE(acc.windowReady());
  std::vector<float> w(50);
  acc.takeWindow(w.data());
  EXPECT_EQ(w[0], 45.0f);
}

TEST(AudioAccumulator, AnXrunOrARestartedIndexIsAGap) {
  AudioAccumulator acc(kRate, 5);
  Exception gap;
  ASSERT_TRUE(acc.ingest(*chunk(0, 10, 2), gap));  // xruns before we started listening: fine
  EXPECT_FALSE(acc.ingest(*chunk(10, 10, 3), gap));
  EXPECT_NE(std::string(gap.detail).find("xrun count rose from 2 to 3"), std::string::npos) << gap.detail;
  EXPECT_FALSE(acc.ingest(*chunk(0, 10, 3), gap));
  EXPECT_NE(std::string(gap.detail).find("went back from 20 to 0"), std::string::npos) << gap.detail;
  EXPECT_EQ(acc.gaps(), 2u);
}

TEST(AudioAccumulator, CountsNonFiniteSamplesAndKeepsThemForStageOneToRefuse) {
  // Which windows hold them is stage 1's to tell (StageChain::lastRefusal): the accumulator
  // only counts them and hands them on unchanged.
  AudioAccumulator acc(kRate, 25);
  Exception gap;
  std::vector<float> w(50);
  auto c = chunk(0, 30);
  c->samples[2 * 4] = std::numeric_limits<float>::quiet_NaN();     // frame 4, left
  c->samples[2 * 4 + 1] = std::numeric_limits<float>::infinity();  // frame 4, right
  ASSERT_TRUE(acc.ingest(*c, gap));
  EXPECT_EQ(acc.nonFiniteChunks(), 1u);
  EXPECT_EQ(acc.nonFiniteSamples(), 2u);
  acc.takeWindow(w.data());  // frames 5..29: the bad frame 4 is just outside
  EXPECT_TRUE(std::all_of(w.begin(), w.end(), [](float x) { return std::isfinite(x); }));

  c = chunk(30, 10);
  c->samples[2 * 9 + 1] = -std::numeric_limits<float>::infinity();  // frame 39, right
  ASSERT_TRUE(acc.ingest(*c, gap));
  acc.takeWindow(w.data());                // frames 15..39
  EXPECT_TRUE(std::isinf(w[2 * 24 + 1]));  // kept as they are: stage 1 refuses the window
  EXPECT_EQ(acc.nonFiniteChunks(), 2u);
  EXPECT_EQ(acc.nonFiniteSamples(), 3u);
}

// Clipped samples (at or beyond full scale, either sign; clipping.h) are counted per chunk and
// kept as they are; NaN and Inf are not clipped, a value just below full scale is not either.
TEST(AudioAccumulator, CountsClippedSamples) {
  AudioAccumulator acc(kRate, 25);
  Exception gap;
  const auto quiet = [](std::uint64_t first, std::uint32_t frames) {  // chunk()'s ramp passes full scale
    auto c = chunk(first, frames);
    std::fill_n(c->samples, 2 * frames, 0.25f);
    return c;
  };
  auto c = quiet(0, 30);
  c->samples[2 * 3] = 1.0f;
  c->samples[2 * 3 + 1] = -1.0f;
  c->samples[2 * 7] = 1.7f;
  c->samples[2 * 8] = std::nextafter(kClipLevel, 0.0f);
  c->samples[2 * 9] = std::numeric_limits<float>::infinity();
  ASSERT_TRUE(acc.ingest(*c, gap));
  EXPECT_EQ(acc.clippedChunks(), 1u);
  EXPECT_EQ(acc.clippedSamples(), 3u);
  EXPECT_EQ(acc.nonFiniteSamples(), 1u);
  ASSERT_TRUE(acc.ingest(*quiet(30, 10), gap));
  EXPECT_EQ(acc.clippedChunks(), 1u);
  c = quiet(40, 10);
  c->samples[2 * 2 + 1] = -kClipLevel;
  ASSERT_TRUE(acc.ingest(*c, gap));
  EXPECT_EQ(acc.clippedChunks(), 2u);
  EXPECT_EQ(acc.clippedSamples(), 4u);
  std::vector<float> w(50);
  acc.takeWindow(w.data());
  EXPECT_EQ(w[2 * 17 + 1], -kClipLevel);  // frame 42 of frames 25..49: kept as it is
}

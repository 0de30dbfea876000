// The three front ends run one chain of stages: the same audio and head poses given to the
// robot's component (the real MathsPipeline, a scripted clock, its filter task stepped here as
// the ROS shell's thread would), to the replay (OfflinePipeline) and to the chain that the
// simulator runs (StageChain, fed directly) give the same posterior at every window: every
// hypothesis' weight, mean and covariance, bit for bit, and the same refused windows.
//
// Bit for bit needs the front ends' own bookkeeping to be exact, not only the chain to be
// shared: the audio is at 16384 Hz in windows of 1/16 s, so that every window time (the
// component's from the chunk stamps, the replay's from the window index) is a binary fraction,
// and the head moves linearly with binary-fraction rates sampled at the chunk times, on which
// the component's and the replay's pose interpolations give back the samples exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "binloc/component/component.h"
#include "binloc/component/maths_pipeline.h"
#include "binloc/pipeline/stage_chain.h"
#include "binloc/render/binaural_renderer.h"
#include "binloc/render/signal_source.h"
#include "binloc/replay/offline_pipeline.h"

using namespace binloc;
using namespace binloc::component;

namespace {

constexpr double kRate = 16384.0;
constexpr size_t kWindow = 1024;  // 1/16 s
constexpr size_t kChunk = 256;    // four chunks per window, as the driver hands them in
constexpr int kWindows = 80;      // 5 s

LikelihoodParams likelihoodParams() {
  LikelihoodParams p;
  p.window_s = kWindow / kRate;
  p.frame_s = 512 / kRate;
  p.hop_s = 256 / kRate;
  return p;
}

FilterParams filterParams() {
  FilterParams p;
  p.source_motion_density = 1e-3;  // m^2/s: so that the prediction's time interval counts too
  return p;
}

// Head in odom: it slides and turns (front/back and range get resolved), at binary-fraction rates.
Pose2 head(double t) { return {0.5 + 0.25 * t, -0.125 * t, -1.25 + 0.5 * t}; }

// A source fixed in odom heard by that head; silent windows 30 to 32 and one NaN sample in
// window 50, which stage 1 refuses (the filter then only predicts).
std::vector<float> renderAudio(const HrtfSet& hrtf) {
  const Eigen::Vector2d source(2.0, 1.5);
  BinauralRenderer renderer(hrtf, kRate, std::make_unique<BandNoiseSource>(kRate, 1000.0, 1000.0, 9));
  std::vector<float> audio(2 * kWindow * kWindows);
  for (size_t start = 0; start < kWindow * kWindows; start += kChunk) {
    const double t0 = start / kRate, t1 = (start + kChunk) / kRate;
    renderer.render(head(t0).inverseTransform(source), head(t1).inverseTransform(source), &audio[2 * start], kChunk);
  }
  std::fill(&audio[2 * kWindow * 30], &audio[2 * kWindow * 33], 0.0f);
  audio[2 * kWindow * 50 + 77] = std::numeric_limits<float>::quiet_NaN();
  return audio;
}

using Row = std::array<double, 7>;  // weight, mean x, y, covariance row-major
// The hypotheses in one order whatever the holder's (the port sorts them by weight).
std::vector<Row> sorted(std::vector<Row> rows) {
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a > b; });
  return rows;
}
std::vector<Row> rowsOf(const Mixture& m) {
  std::vector<Row> rows;
  for (const Hypothesis& h : m)
    rows.push_back({h.weight, h.gaussian.mean.x(), h.gaussian.mean.y(), h.gaussian.cov(0, 0), h.gaussian.cov(0, 1),
                    h.gaussian.cov(1, 0), h.gaussian.cov(1, 1)});
  return sorted(rows);
}
std::vector<Row> rowsOf(const TrackValue& p) {
  std::vector<Row> rows;
  for (size_t i = 0; i < p.count; ++i) {
    const HypothesisValue& h = p.hypotheses[i];
    rows.push_back({h.weight, h.mean[0], h.mean[1], h.cov[0], h.cov[1], h.cov[2], h.cov[3]});
  }
  return sorted(rows);
}

std::int64_t g_now = 0;  // the component's scripted clock, ns
std::int64_t scriptedClock() { return g_now; }

// The component as the ROS shell drives it: chunks and poses handed in, then the filter task.
class ComponentFeed {
 public:
  explicit ComponentFeed(const std::vector<float>& audio) : audio_(audio) {
    MathsConfig config;
    config.sample_rate = kRate;
    config.likelihood = likelihoodParams();
    config.filter = filterParams();
    ComponentOptions options;
    options.clock = scriptedClock;
    Attributes attributes;
    attributes.phase_lock = false;  // the releases are the test's
    component_ = std::make_unique<Component>(std::make_unique<MathsPipeline>(config), attributes, options);
  }
  /// One window's four chunks, with the head pose at each chunk's first sample, then one run
  /// of the filter task; returns the posterior it published.
  const PosteriorPort& window(int k) {
    for (size_t c = 0; c < kWindow / kChunk; ++c) {
      const size_t first = k * kWindow + c * kChunk;
      g_now += 15625000;  // ns per chunk
      AudioChunk* slot = component_->beginAudio();
      EXPECT_NE(slot, nullptr);
      slot->stamp = first / kRate;
      slot->arrival_ns = g_now;
      slot->first_sample_index = first;
      slot->xrun_count = 0;
      slot->frames = kChunk;
      std::memcpy(slot->samples, &audio_[2 * first], 2 * kChunk * sizeof(float));
      component_->commitAudio();
      component_->pushPose({first / kRate, head(first / kRate)});
    }
    component_->filterTask(g_now);
    component_->cycleEnd(g_now);
    EXPECT_TRUE(component_->posteriorPort().fetch()) << "window " << k;
    return component_->posteriorPort().front();
  }
  const StatePort& state() {
    component_->statePort().fetch();
    return component_->statePort().front();
  }

 private:
  const std::vector<float>& audio_;
  std::unique_ptr<Component> component_;
};

}  // namespace

TEST(FrontEnds, TheComponentTheReplayAndTheSimulatorsChainGiveTheSamePosteriorEveryWindow) {
  // The rings the component loads for its likelihood's elevation range (renderAudio uses the
  // horizontal ring).
  const HrtfSet hrtf = HrtfSet::load(kDefaultSofaPath, 1.0, kRate, likelihoodParams().elevationsDeg());
  const std::vector<float> audio = renderAudio(hrtf);

  ComponentFeed component(audio);
  PipelineParams params;
  params.likelihood = likelihoodParams();
  params.filter = filterParams();
  OfflinePipeline replay(hrtf, params);
  for (size_t i = 0; i <= kWindow * kWindows / kChunk; ++i)
    replay.addPose(i * kChunk / kRate, head(i * kChunk / kRate));
  StageChain chain(hrtf, params.likelihood, params.filter);
  ASSERT_EQ(chain.windowFrames(), kWindow);

  std::vector<EstimateRow> rows;
  int initialised = 0, most_hypotheses = 0;
  for (int k = 0; k < kWindows; ++k) {
    const PosteriorPort& port = component.window(k);
    ASSERT_EQ(port.track_count, 1u);  // the filter's one source
    const TrackValue& robot = port.tracks[0];
    replay.addAudio(&audio[2 * kWindow * k], kWindow);
    ASSERT_EQ(replay.process(&rows), 1u) << "window " << k;
    const double t = (k + 0.5) * chain.windowPeriod();
    chain.step(&audio[2 * kWindow * k], t, head(t));

    ASSERT_EQ(port.header.seq, static_cast<std::uint64_t>(k + 1));
    EXPECT_EQ(port.header.stamp, t);
    EXPECT_EQ(rows.back().t, t);
    ASSERT_EQ(robot.initialised, chain.initialised()) << "window " << k;
    ASSERT_EQ(replay.filter().initialised(), chain.initialised()) << "window " << k;
    const std::vector<Row> expected = rowsOf(chain.hypotheses());
    ASSERT_EQ(rowsOf(robot), expected) << "component, window " << k;
    ASSERT_EQ(rowsOf(replay.filter().hypotheses()), expected) << "replay, window " << k;
    if (!chain.initialised()) continue;
    ++initialised;
    most_hypotheses = std::max(most_hypotheses, static_cast<int>(expected.size()));
    const Gaussian2 mm = chain.estimate();
    EXPECT_EQ(robot.mean[0], mm.mean.x());
    EXPECT_EQ(robot.mean[1], mm.mean.y());
    EXPECT_EQ(robot.entropy, chain.entropy());
    EXPECT_EQ(rows.back().head.mean, mm.mean);
    EXPECT_EQ(rows.back().head.cov, mm.cov);
    EXPECT_EQ(rows.back().entropy, chain.entropy());
  }
  // The comparison saw a working filter: initialised early, with several hypotheses, and the
  // refused windows counted alike.
  EXPECT_GE(initialised, kWindows - 2);
  EXPECT_GE(most_hypotheses, 2);
  const StatePort& s = component.state();
  EXPECT_EQ(chain.refusedWindows().silent, 3u);
  EXPECT_EQ(chain.refusedWindows().nonfinite, 1u);
  EXPECT_EQ(replay.refusedWindows().silent, chain.refusedWindows().silent);
  EXPECT_EQ(replay.refusedWindows().nonfinite, chain.refusedWindows().nonfinite);
  EXPECT_EQ(s.silent_windows, chain.refusedWindows().silent);
  EXPECT_EQ(s.nonfinite_windows, chain.refusedWindows().nonfinite);
  EXPECT_EQ(s.filter.total(), 0u);
}

// The chain's window steps must not allocate (the component's filter task runs them at 20 Hz):
// this binary counts every call of the global operator new.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "binloc/pipeline/stage_chain.h"
#include "binloc/render/binaural_renderer.h"
#include "binloc/render/signal_source.h"
#include "../common/count_operator_new.h"

using namespace binloc;

TEST(StageChainRealTime, WindowStepsDoNotAllocate) {
  const HrtfSet hrtf = HrtfSet::load(kDefaultSofaPath, 1.0);
  const double fs = hrtf.sampleRate();
  StageChain chain(hrtf, LikelihoodParams{}, FilterParams{});
  BinauralRenderer renderer(hrtf, fs, std::make_unique<BandNoiseSource>(fs, 1000.0, 1000.0, 5));
  std::vector<float> window(2 * chain.windowFrames());
  const Eigen::Vector2d source(-1.0, 1.5);
  const long before = binloc_test::operator_new_calls;
  // A turning head; every tenth window silent (refused, counted), a reset half-way.
  for (int k = 0; k < 60; ++k) {
    const Pose2 head{0.0, 0.0, 0.02 * k};
    renderer.render(head.inverseTransform(source), head.inverseTransform(source), window.data(), chain.windowFrames());
    if (k % 10 == 9) std::fill(window.begin(), window.end(), 0.0f);
    if (k == 30) chain.reset();
    chain.step(window.data(), 0.05 * k + 0.025, head);
    volatile double h = chain.entropy();  // the outputs too
    (void)h;
  }
  EXPECT_EQ(binloc_test::operator_new_calls - before, 0);
  EXPECT_TRUE(chain.initialised());
  EXPECT_EQ(chain.refusedWindows().silent, 6u);
}

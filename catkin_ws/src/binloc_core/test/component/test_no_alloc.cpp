// The periodic path allocates nothing after warm-up: the component with the library's real
// stages (KEMAR HRTF, stage 1, GMsrUKF, controller), fed with rendered audio of a source heard
// by a turning head, runs its filter and control tasks through the executive while a counting
// malloc / operator new hook is armed. Also counted: the ROS-side hand-off calls (beginAudio,
// commitAudio, pushPose, the port fetches), which must not allocate either.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#include "binloc/rt/angles.h"
#include "binloc/component/component.h"
#include "binloc/component/maths_pipeline.h"
#include "binloc/testing/count_allocations.h"
#include "rendered_feed.h"

using binloc_test::g_armed;
using binloc_test::g_mallocs;
using binloc_test::g_news;

using namespace binloc;
using namespace binloc::component;

namespace {
class NoAllocation : public ::testing::Test {
 protected:
  NoAllocation()
      : hrtf_(HrtfSet::load(kDefaultSofaPath, 1.0, RenderedFeed::kRate)),
        // The head turns at 0.8 rad/s about its centre; the source is fixed at (1.5, 1.0) in odom.
        feed_(hrtf_, Eigen::Vector2d(1.5, 1.0), [](double t) {
          return Pose2{0.0, 0.0, wrapAngle(0.8 * t)};
        }) {
    MathsConfig config;
    config.sample_rate = RenderedFeed::kRate;
    Attributes attributes;
    attributes.phase_lock = false;  // the releases are driven by the test
    component_ = std::make_unique<Component>(std::make_unique<MathsPipeline>(config), attributes);
  }

  // One 50 ms cycle: five 10 ms chunks handed in as the ROS callback does, the executive, and
  // the ROS side's reads of the ports.
  void cycle() { feed_.cycle(*component_, shape_); }

  // Starts a Localize goal that never succeeds and warms up for 2 s (self-initialisation,
  // every capacity reached).
  void startLocalize(const char* strategy) {
    LocalizeGoal goal;
    std::strcpy(goal.strategy, strategy);
    goal.entropy_threshold = -1000.0;
    std::string error;
    ASSERT_GT(component_->localize(goal, &error), 0u) << error;
    for (int i = 0; i < 40; ++i) cycle();
    ASSERT_TRUE(component_->posteriorPort().front().tracks[0].initialised)
        << "the filter never initialised: test is void";
    ASSERT_EQ(component_->statePort().front().codel, CodelState::kExec);
  }

  // Selects another strategy outside the counted span (the service validates with strings;
  // the switch itself happens in the task) and lets it run a few cycles.
  void switchStrategy(const char* strategy) {
    Attributes a = component_->attributes();
    std::strcpy(a.strategy, strategy);
    ASSERT_EQ(component_->setAttributes(a), "");
    for (int i = 0; i < 4; ++i) cycle();
    ASSERT_STREQ(component_->statePort().front().strategy, strategy);
  }

  long countedCycles(int n) {
    g_mallocs = 0;
    g_news = 0;
    g_armed = true;
    for (int i = 0; i < n; ++i) cycle();
    g_armed = false;
    return g_mallocs + g_news;
  }

  HrtfSet hrtf_;
  RenderedFeed feed_;
  RenderedFeed::Shape shape_;  // bad numbers injected into the chunks
  std::unique_ptr<Component> component_;
};
}  // namespace

TEST_F(NoAllocation, FilterAndControlTasksAllocateNothingAfterWarmUp) {
  startLocalize("rotation");
  EXPECT_EQ(countedCycles(60), 0) << g_mallocs << " mallocs, " << g_news << " operator new";
  EXPECT_GT(component_->statePort().front().filter_steps, 90u);
  for (const char* strategy : {"circular", "static"}) {
    switchStrategy(strategy);
    EXPECT_EQ(countedCycles(20), 0) << strategy << ": " << g_mallocs << " mallocs, " << g_news << " operator new";
  }
}

// The information strategies differentiate the ITD model with fixed-size AutoDiff; Eigen 3.4's
// own AutoDiff atan2 would allocate (it did: 10 mallocs per info_gradient step, ~10000 per
// info_horizon step), hence binloc::atan2NoAlloc.
TEST_F(NoAllocation, InformationStrategiesAllocateNothingAfterWarmUp) {
  startLocalize("info_gradient");
  EXPECT_EQ(countedCycles(40), 0) << g_mallocs << " mallocs, " << g_news << " operator new";
  switchStrategy("info_horizon");
  EXPECT_EQ(countedCycles(40), 0) << g_mallocs << " mallocs, " << g_news << " operator new";
}

TEST_F(NoAllocation, SkippingBadNumbersAllocatesNothing) {
  startLocalize("rotation");
  shape_ = [](std::uint64_t chunk, float* x, int frames) {
    if (chunk % 7 == 3) x[5] = std::numeric_limits<float>::quiet_NaN();
    if (chunk % 11 == 5) x[0] = std::numeric_limits<float>::infinity();
    if (chunk % 60 < 10) std::fill(x, x + 2 * frames, 0.0f);
  };
  EXPECT_EQ(countedCycles(40), 0) << g_mallocs << " mallocs, " << g_news << " operator new";
  const StatePort& s = component_->statePort().front();
  EXPECT_GT(s.nonfinite_windows, 10u);
  EXPECT_GE(s.silent_windows, 2u);
}

TEST_F(NoAllocation, TheHookCountsAllocations) {
  // The hook is live: an allocation while armed is counted (else the test above proves nothing).
  g_mallocs = 0;
  g_news = 0;
  g_armed = true;
  std::unique_ptr<std::vector<int>> v(new std::vector<int>(100));
  void* p = std::malloc(16);
  g_armed = false;
  std::free(p);
  EXPECT_GE(g_news.load(), 1);
  EXPECT_GE(g_mallocs.load(), 1);
}

#pragma once
// The component on a scripted pipeline and a scripted clock, stepped by the test: 10 ms chunks
// of 10 frames, five per 50 ms cycle (one window each), the filter every cycle and the control
// every other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <string>

#include "binloc/rt/angles.h"
#include "binloc/component/component.h"
#include "scripted_pipeline.h"

namespace binloc {
namespace component {

inline std::int64_t g_now = 0;   // the scripted clock, ns
inline std::int64_t g_tick = 0;  // how far each reading moves it on (0: it stands still)
inline std::int64_t scriptedClock() { return g_now += g_tick; }
constexpr std::int64_t kMs = 1000000;

class ComponentTest : public ::testing::Test {
 protected:
  ComponentTest() {
    g_now = 1000 * kMs;
    g_tick = 0;
    ComponentOptions options;
    options.clock = scriptedClock;
    Attributes attributes;
    attributes.phase_lock = false;  // releases are scripted here
    attributes.outage_grace = 0.0;  // an outage ends the goal at once; test_outage_pause sets its own
    component = std::make_unique<Component>(std::make_unique<ScriptedPipeline>(script), attributes, options);
  }

  // 10 ms of audio (10 frames) arriving now, and the head pose at its stamp.
  void feedChunk() {
    if (audio) {
      AudioChunk* c = component->beginAudio();
      ASSERT_NE(c, nullptr);
      c->first_sample_index = next_index;
      c->frames = 10;
      c->xrun_count = 0;
      c->stamp = static_cast<double>(next_index) / ScriptedPipeline::kRate;
      c->arrival_ns = g_now;
      for (int f = 0; f < 20; ++f) c->samples[f] = static_cast<float>(next_index);
      if (shape) shape(next_index / 10, *c);
      component->commitAudio();
    }
    const double t = static_cast<double>(next_index) / ScriptedPipeline::kRate;
    if (tf) component->pushPose({t, head(t)});
    next_index += 10 + (gap_next ? 10 : 0);
    gap_next = false;
  }
  // One 50 ms cycle: five chunks, the filter, and the control every other cycle.
  void cycle() {
    for (int i = 0; i < 5; ++i) {
      g_now += 10 * kMs;
      feedChunk();
    }
    component->filterTask(g_now);
    if (cycles++ % 2 == 0) component->controlTask(g_now);
    component->cycleEnd(g_now);
  }
  // Runs cycles until the Localize instance ends; false after max_cycles.
  bool runUntilEvent(ActivityEvent& event, int max_cycles = 100) {
    for (int i = 0; i < max_cycles; ++i) {
      cycle();
      if (component->nextEvent(&event)) return true;
    }
    return false;
  }
  std::uint32_t localize(double threshold, double timeout = 0.0, const char* strategy = "") {
    LocalizeGoal goal;
    std::strncpy(goal.strategy, strategy, kNameSize - 1);
    goal.entropy_threshold = threshold;
    goal.timeout = timeout;
    std::string error;
    const std::uint32_t id = component->localize(goal, &error);
    EXPECT_EQ(error, "");
    return id;
  }

  // The head turns at 1 rad/s while moving out along a spiral in odom.
  static Pose2 head(double t) { return {t * std::cos(t), t * std::sin(t), wrapAngle(t)}; }

  Script script;
  std::unique_ptr<Component> component;
  std::function<void(std::uint64_t chunk, AudioChunk&)> shape;  // rewrites chunk number `chunk`
  std::uint64_t next_index = 0;
  int cycles = 0;
  bool audio = true, tf = true, gap_next = false;
};

}  // namespace component
}  // namespace binloc

// Bad numbers at the component (issue 11), on the scripted pipeline: NaN/Inf audio and silent
// windows are counted and not analysed, non-finite poses and neck angles are ignored, and a
// non-finite posterior is never published: the filter is reset, the state port says why, and
// a running Localize goes on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "component_fixture.h"

using namespace binloc;
using namespace binloc::component;

namespace {
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
constexpr float kInff = std::numeric_limits<float>::infinity();
}  // namespace

TEST_F(ComponentTest, NonFiniteAndSilentAudioIsCountedAndNotAnalysed) {
  // Cycle c holds chunks 5c .. 5c + 4, exactly its window. Chunk 12 (cycle 2): one NaN;
  // chunk 27 (cycle 5): +Inf and -Inf; chunks 40 .. 44 (cycle 8): zeros, a silent window;
  // chunk 52 (cycle 10): zeros, within a window that has sound.
  shape = [](std::uint64_t chunk, AudioChunk& c) {
    if (chunk == 12) c.samples[3] = kNaNf;
    if (chunk == 27) {
      c.samples[0] = kInff;
      c.samples[5] = -kInff;
    }
    if ((chunk >= 40 && chunk <= 44) || chunk == 52)
      for (float& x : c.samples) x = 0.0f;
  };
  std::vector<bool> valid;
  for (int i = 0; i < 12; ++i) {
    cycle();
    ASSERT_TRUE(component->likelihoodPort().fetch());
    valid.push_back(component->likelihoodPort().front().valid);
    EXPECT_EQ(component->likelihoodPort().front().active, valid.back());
  }
  const std::vector<bool> expected{true, true, false, true, true, false, true, true, false, true, true, true};
  EXPECT_EQ(valid, expected);
  ASSERT_TRUE(component->statePort().fetch());
  const StatePort& s = component->statePort().front();
  EXPECT_EQ(s.nonfinite_chunks, 2u);
  EXPECT_EQ(s.nonfinite_samples, 3u);
  EXPECT_EQ(s.nonfinite_windows, 2u);
  EXPECT_EQ(s.silent_windows, 1u);
  EXPECT_EQ(s.windows, 12u);
  // The filter still predicted by the head motion at every window, and published each time.
  EXPECT_EQ(s.filter_steps, 12u);
  EXPECT_EQ(s.posterior_rejections, 0u);
  EXPECT_EQ(s.last_exception.code, ExceptionCode::kNone);
}

TEST_F(ComponentTest, ANonFinitePosteriorIsNeverPublishedAndTheGoalGoesOn) {
  script.nan_posterior_at = {3};
  cycle();
  const std::uint32_t id = localize(2.45);
  ActivityEvent event;
  bool ended = false;
  for (int i = 0; i < 40 && !ended; ++i) {
    cycle();
    if (component->posteriorPort().fetch()) {
      EXPECT_TRUE(allFinite(component->posteriorPort().front())) << "cycle " << i;
      EXPECT_TRUE(std::isfinite(component->posteriorPort().front().tracks[0].entropy));
    }
    ASSERT_TRUE(component->statePort().fetch());
    const StatePort& s = component->statePort().front();
    if (s.windows == 3) {  // the cycle of the bad posterior
      EXPECT_EQ(s.posterior_rejections, 1u);
      EXPECT_EQ(s.filter_steps, 2u);
      EXPECT_EQ(script.filter_resets, 1);
      EXPECT_EQ(s.last_exception.code, ExceptionCode::kNonfinitePosterior);
      EXPECT_STREQ(s.last_exception.name(), "e_nonfinite_posterior");
      EXPECT_NE(std::string(s.last_exception.detail).find("not published, filter reset"), std::string::npos);
      EXPECT_EQ(s.codel, CodelState::kExec) << "the goal must go on";
    }
    ended = component->nextEvent(&event);
  }
  ASSERT_TRUE(ended);
  EXPECT_EQ(event.instance, id);
  EXPECT_EQ(event.end, ActivityEnd::kSucceeded);
  EXPECT_TRUE(std::isfinite(event.estimate.tracks[0].entropy));
  EXPECT_EQ(component->statePort().front().posterior_rejections, 1u);
  EXPECT_EQ(component->statePort().front().filter_steps + 1, component->statePort().front().windows);
}

TEST_F(ComponentTest, NonFinitePosesAndNeckAnglesAreIgnored) {
  component->setJoints(neckJoint(0.25), false, "");
  cycle();
  localize(-1000.0);
  // A NaN pose newer than the next chunks would, if kept, be interpolated into every window.
  component->pushPose({0.06, Pose2{std::nan(""), 0.0, 0.0}});
  component->pushPose({std::nan(""), Pose2{}});
  component->setJoints(neckJoint(std::nan("")), false, "");
  for (int i = 0; i < 8; ++i) cycle();
  ASSERT_TRUE(component->statePort().fetch());
  EXPECT_EQ(component->statePort().front().nonfinite_inputs, 3u);
  EXPECT_TRUE(component->statePort().front().head_pose_known);
  EXPECT_GE(script.controls, 2);
  EXPECT_EQ(script.last_neck_angle, 0.25) << "the controller got the last finite neck angle";
  for (const Pose2& m : script.heads) EXPECT_TRUE(std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.yaw));
  // The angle is ignored, not the drive's fault state that came with it.
  component->setJoints(neckJoint(std::nan("")), true, "EMCY 0x8611 following error");
  cycle();
  ASSERT_TRUE(component->statePort().fetch());
  EXPECT_EQ(component->statePort().front().nonfinite_inputs, 4u);
  EXPECT_TRUE(component->statePort().front().neck_fault);
}

TEST_F(ComponentTest, ANonFiniteJointKeepsItsLastAngleAndTheOthersMoveOn) {
  JointArray pan_tilt;
  pan_tilt.add("neck_joint", 0.25);
  pan_tilt.add("tilt", -0.1);
  component->setJoints(pan_tilt, false, "");
  cycle();
  localize(-1000.0);
  pan_tilt.position = {0.5, std::nan("")};
  component->setJoints(pan_tilt, false, "");
  for (int i = 0; i < 4; ++i) cycle();
  ASSERT_TRUE(component->statePort().fetch());
  EXPECT_EQ(component->statePort().front().nonfinite_inputs, 1u);
  ASSERT_EQ(script.last_joints.count, 2u);
  EXPECT_EQ(script.last_joints.position[script.last_joints.find("neck_joint")], 0.5);
  EXPECT_EQ(script.last_joints.position[script.last_joints.find("tilt")], -0.1);
}

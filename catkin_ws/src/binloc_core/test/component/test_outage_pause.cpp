// A running Localize goal pauses on a short outage of its inputs and resumes (issue 19): the
// pause rule on its own, then the component on a scripted clock with the audio, tf and neck cut
// for less and for more than outage_grace.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "binloc/component/outage_pause.h"
#include "component_fixture.h"

using namespace binloc;
using namespace binloc::component;

namespace {
constexpr std::int64_t kS = 1000000000;

Exception outageOf(ExceptionCode code, const char* detail) {
  Exception e;
  e.raise(code, "%s", detail);
  return e;
}
}  // namespace

TEST(OutagePause, WithoutAnOutageTheInstanceRuns) {
  OutagePause p;
  Exception end;
  EXPECT_EQ(p.step(Exception(), 0, 2.0, &end), OutagePause::Verdict::kRun);
  EXPECT_FALSE(p.paused());
  EXPECT_EQ(p.pauses(), 0u);
  EXPECT_FALSE(end);
}

TEST(OutagePause, AnOutageWithinTheGracePausesAndTheNominalInputsResume) {
  OutagePause p;
  Exception end;
  const Exception tf = outageOf(ExceptionCode::kNoTf, "no odom -> head pose");
  EXPECT_EQ(p.step(tf, 10 * kS, 2.0, &end), OutagePause::Verdict::kPause);
  EXPECT_TRUE(p.paused());
  EXPECT_EQ(p.cause().code, ExceptionCode::kNoTf);
  EXPECT_DOUBLE_EQ(p.pausedFor(10 * kS + kS / 2), 0.5);
  EXPECT_EQ(p.step(tf, 11 * kS, 2.0, &end), OutagePause::Verdict::kPause);
  EXPECT_EQ(p.pauses(), 1u) << "one pause, however many steps it spans";
  EXPECT_EQ(p.step(Exception(), 11 * kS + 1, 2.0, &end), OutagePause::Verdict::kRun);
  EXPECT_FALSE(p.paused());
  EXPECT_EQ(p.pausedFor(12 * kS), 0.0);
  EXPECT_FALSE(end);
  EXPECT_EQ(p.step(tf, 20 * kS, 2.0, &end), OutagePause::Verdict::kPause);
  EXPECT_EQ(p.pauses(), 2u);
  EXPECT_DOUBLE_EQ(p.pausedFor(21 * kS), 1.0) << "a new pause counts from its own start";
}

TEST(OutagePause, AnOutageLastingTheGraceEndsWithItsExceptionAndItsLength) {
  OutagePause p;
  Exception end;
  EXPECT_EQ(p.step(outageOf(ExceptionCode::kNoAudio, "no audio chunk for 0.6 s"), 0, 1.5, &end),
            OutagePause::Verdict::kPause);
  EXPECT_EQ(p.step(outageOf(ExceptionCode::kNoAudio, "no audio chunk for 2.0 s"), 1499999999, 1.5, &end),
            OutagePause::Verdict::kPause);
  EXPECT_FALSE(end);
  EXPECT_EQ(p.step(outageOf(ExceptionCode::kNoAudio, "no audio chunk for 2.1 s"), 1500000000, 1.5, &end),
            OutagePause::Verdict::kEnd);
  EXPECT_EQ(end.code, ExceptionCode::kNoAudio);
  EXPECT_STREQ(end.detail, "no audio chunk for 2.1 s (an outage of 1.50 s, beyond outage_grace 1.50 s)");
  EXPECT_FALSE(p.paused());
}

TEST(OutagePause, AGraceOfZeroEndsAtOnceWithTheExceptionUnchanged) {
  OutagePause p;
  Exception end;
  EXPECT_EQ(p.step(outageOf(ExceptionCode::kNeckFault, "neck drive fault: heartbeat lost"), 5 * kS, 0.0, &end),
            OutagePause::Verdict::kEnd);
  EXPECT_EQ(end.code, ExceptionCode::kNeckFault);
  EXPECT_STREQ(end.detail, "neck drive fault: heartbeat lost");
  EXPECT_EQ(p.pauses(), 0u);
}

namespace {
// The component's fixture with outage_grace set and a record of what each cycle showed.
class PauseTest : public ComponentTest {
 protected:
  void setGrace(double grace_s) {
    Attributes a = component->attributes();
    a.outage_grace = grace_s;
    ASSERT_EQ(component->setAttributes(a), "");
  }
  // One cycle; records the pause the state port shows and checks the command while paused.
  void observedCycle() {
    cycle();
    ASSERT_TRUE(component->statePort().fetch());
    const StatePort& s = component->statePort().front();
    if (s.paused_on) {
      if (causes.empty() || causes.back() != s.paused_on.code) causes.push_back(s.paused_on.code);
      longest_pause = std::max(longest_pause, s.paused_for);
      ASSERT_TRUE(component->commandPort().fetch() || command_seen);
      command_seen = true;
      const CommandPort& cmd = component->commandPort().front();
      EXPECT_FALSE(cmd.moving);
      EXPECT_EQ(cmd.base_vx, 0.0);
      ASSERT_EQ(cmd.joints.count, 1u);
      EXPECT_EQ(cmd.joints.velocity[0], 0.0);
    } else {
      command_seen = false;
    }
  }
  bool runObservedUntilEvent(ActivityEvent& event, int max_cycles) {
    for (int i = 0; i < max_cycles; ++i) {
      observedCycle();
      if (component->nextEvent(&event)) return true;
    }
    return false;
  }
  std::vector<ExceptionCode> causes;  // the pause causes in the order shown
  double longest_pause = 0.0;
  bool command_seen = false;
};
}  // namespace

TEST_F(PauseTest, AnAudioStallShorterThanTheGracePausesTheGoalWhichResumesAndSucceeds) {
  setGrace(2.0);
  for (int i = 0; i < 2; ++i) cycle();
  const std::uint32_t id = localize(1.05);  // 3.0 - 0.1 k < 1.05 from filter step 20 on
  for (int i = 0; i < 4; ++i) observedCycle();
  const int controls_before = script.controls;
  audio = false;  // 1 s without chunks; the indices run on, so the stream returns with a gap
  for (int i = 0; i < 14; ++i) observedCycle();  // 0.7 s: beyond no_audio_timeout and a control period
  const int controls_paused = script.controls;
  EXPECT_LE(controls_paused - controls_before, 6) << "at most the 0.5 s of control steps before no_audio_timeout";
  for (int i = 0; i < 6; ++i) observedCycle();
  EXPECT_EQ(script.controls, controls_paused) << "the controller stands during the pause";
  audio = true;
  ActivityEvent event;
  ASSERT_TRUE(runObservedUntilEvent(event, 60));
  EXPECT_EQ(event.instance, id);
  EXPECT_EQ(event.end, ActivityEnd::kSucceeded) << event.exception.detail;
  EXPECT_EQ(causes, (std::vector<ExceptionCode>{ExceptionCode::kNoAudio, ExceptionCode::kAudioGap}))
      << "paused on the silence, then one step on the gap it left";
  // From the first control step 0.5 s after the last chunk to the first after its return.
  EXPECT_GE(longest_pause, 0.4);
  EXPECT_LE(longest_pause, 0.6);
  EXPECT_GT(script.controls, controls_paused) << "the controller ran again after the pause";
  EXPECT_EQ(component->statePort().front().pauses, 1u);
  EXPECT_FALSE(component->statePort().front().paused_on);
}

TEST_F(PauseTest, AnAudioStallBeyondTheGraceEndsTheGoalWithNoAudioOnceTheGraceHasPassed) {
  setGrace(1.0);
  for (int i = 0; i < 2; ++i) cycle();
  localize(0.1);
  cycle();
  cycle();
  audio = false;
  const std::int64_t silent_from = g_now;  // the last chunk arrived now
  ActivityEvent event;
  ASSERT_TRUE(runObservedUntilEvent(event, 60));
  EXPECT_EQ(event.end, ActivityEnd::kFailed);
  EXPECT_EQ(event.exception.code, ExceptionCode::kNoAudio);
  EXPECT_NE(std::string(event.exception.detail).find("beyond outage_grace 1.00 s"), std::string::npos)
      << event.exception.detail;
  // 0.5 s to the pause and 1 s of it, each rounded up to a control step (0.1 s), then the stop
  // codel one control step later.
  const double ended_after = static_cast<double>(g_now - silent_from) * 1e-9;
  EXPECT_GE(ended_after, 1.5);
  EXPECT_LE(ended_after, 1.5 + 3 * 0.1 + 1e-9);
  EXPECT_EQ(causes, std::vector<ExceptionCode>{ExceptionCode::kNoAudio});
}

TEST_F(PauseTest, ATfPauseShorterThanTheGracePausesTheFilterAndTheGoalResumes) {
  setGrace(2.0);
  cycle();
  localize(1.55);  // from filter step 15 on
  for (int i = 0; i < 4; ++i) observedCycle();
  const std::size_t filter_steps = script.heads.size();
  tf = false;
  for (int i = 0; i < 16; ++i) observedCycle();  // 0.8 s: beyond tf_tolerance (0.25 s), within the grace
  EXPECT_LE(script.heads.size() - filter_steps, 6u) << "no filter step without the head pose beyond tf_tolerance";
  tf = true;
  ActivityEvent event;
  ASSERT_TRUE(runObservedUntilEvent(event, 60));
  EXPECT_EQ(event.end, ActivityEnd::kSucceeded) << event.exception.detail;
  EXPECT_EQ(causes, std::vector<ExceptionCode>{ExceptionCode::kNoTf});
  EXPECT_GT(longest_pause, 0.0);
  EXPECT_LT(longest_pause, 0.8);
}

TEST_F(PauseTest, ANeckFaultThatClearsWithinTheGraceHoldsTheHeadThenResumes) {
  setGrace(2.0);
  cycle();
  localize(0.1);
  component->setJoints(neckJoint(0.3), false, "");
  for (int i = 0; i < 4; ++i) observedCycle();
  component->setJoints(neckJoint(0.3), true, "neck: heartbeat lost");
  observedCycle();  // the control step of this cycle already saw the fault
  const int controls = script.controls;
  for (int i = 0; i < 10; ++i) observedCycle();
  EXPECT_EQ(script.controls, controls) << "no control step with the faulty neck";
  EXPECT_EQ(causes, std::vector<ExceptionCode>{ExceptionCode::kNeckFault});
  component->setJoints(neckJoint(0.3), false, "neck: operational");
  for (int i = 0; i < 4; ++i) observedCycle();
  EXPECT_GE(script.controls, controls + 1);
  EXPECT_EQ(component->statePort().front().codel, CodelState::kExec) << "the goal still runs";
  EXPECT_FALSE(component->statePort().front().paused_on);
  component->commandPort().fetch();
  EXPECT_TRUE(component->commandPort().front().moving);
}

TEST_F(PauseTest, TheGoalTimeoutStillHoldsDuringAPause) {
  setGrace(30.0);
  cycle();
  localize(0.1, 0.5);
  component->setJoints(neckJoint(0.0), true, "neck: bus-off");
  ActivityEvent event;
  ASSERT_TRUE(runObservedUntilEvent(event, 30));
  EXPECT_EQ(event.exception.code, ExceptionCode::kTimeout);
  EXPECT_EQ(causes, std::vector<ExceptionCode>{ExceptionCode::kNeckFault});
}

TEST_F(PauseTest, AnOutageGraceOutOfRangeOrNaNIsRefusedByName) {
  Attributes a = component->attributes();
  a.outage_grace = -1.0;
  EXPECT_NE(component->setAttributes(a).find("outage_grace"), std::string::npos);
  a.outage_grace = std::nan("");
  EXPECT_NE(component->setAttributes(a).find("outage_grace"), std::string::npos);
  a.outage_grace = 61.0;
  EXPECT_NE(component->setAttributes(a).find("outage_grace"), std::string::npos);
}

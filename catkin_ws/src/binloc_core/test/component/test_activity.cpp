// The codel state machine of an activity: one codel per step, interrupt and preemption.
#include <gtest/gtest.h>

#include <string>

#include "binloc/component/activity.h"

using namespace binloc::component;

namespace {
// Codels that log what ran and finish after `exec_steps` exec codels, or fail when asked.
struct ScriptedCodels : ActivityCodels {
  Activity* activity = nullptr;
  std::string log;
  int exec_steps = 1000, execs = 0;
  bool fail = false;
  CodelState startCodel() override {
    log += "S";
    execs = 0;
    return CodelState::kExec;
  }
  CodelState execCodel() override {
    log += "E";
    if (fail) {
      Exception e;
      e.raise(ExceptionCode::kNoAudio, "scripted");
      activity->fail(e);
      return CodelState::kStop;
    }
    if (++execs >= exec_steps) {
      activity->succeed();
      return CodelState::kStop;
    }
    return CodelState::kExec;
  }
  void stopCodel() override { log += "T"; }
};
}  // namespace

TEST(Activity, RunsStartExecStopOneCodelPerStep) {
  Activity a;
  ScriptedCodels c;
  c.activity = &a;
  c.exec_steps = 2;
  EXPECT_EQ(a.step(c).started, 0u);  // ether, nothing requested: no codel
  EXPECT_EQ(c.log, "");
  a.request(7);
  Activity::Step s = a.step(c);
  EXPECT_EQ(s.started, 7u);
  EXPECT_EQ(a.state(), CodelState::kExec);
  a.step(c);
  a.step(c);
  EXPECT_EQ(a.state(), CodelState::kStop);
  s = a.step(c);
  EXPECT_EQ(s.ended, 7u);
  EXPECT_EQ(s.end, ActivityEnd::kSucceeded);
  EXPECT_EQ(c.log, "SEET");
  EXPECT_FALSE(a.running());
  EXPECT_EQ(a.instance(), 0u);
}

TEST(Activity, FailureCarriesTheException) {
  Activity a;
  ScriptedCodels c;
  c.activity = &a;
  c.fail = true;
  a.request(1);
  a.step(c);
  a.step(c);
  const Activity::Step s = a.step(c);
  EXPECT_EQ(s.end, ActivityEnd::kFailed);
  EXPECT_EQ(s.exception.code, ExceptionCode::kNoAudio);
  EXPECT_STREQ(s.exception.name(), "e_no_audio");
  EXPECT_STREQ(s.exception.detail, "scripted");
}

TEST(Activity, InterruptRunsTheStopCodelNext) {
  Activity a;
  ScriptedCodels c;
  c.activity = &a;
  a.request(1);
  a.step(c);
  a.step(c);
  a.interrupt();
  const Activity::Step s = a.step(c);
  EXPECT_EQ(s.ended, 1u);
  EXPECT_EQ(s.end, ActivityEnd::kInterrupted);
  EXPECT_EQ(c.log, "SET");  // the exec codel did not run after the interrupt
  a.step(c);
  EXPECT_EQ(c.log, "SET");  // nothing pending: stays in ether
}

TEST(Activity, ASecondRequestInterruptsTheFirstThenStarts) {
  Activity a;
  ScriptedCodels c;
  c.activity = &a;
  a.request(1);
  a.step(c);
  a.request(2);
  EXPECT_EQ(a.pending(), 2u);
  Activity::Step s = a.step(c);
  EXPECT_EQ(s.ended, 1u);
  EXPECT_EQ(s.end, ActivityEnd::kInterrupted);
  EXPECT_EQ(s.started, 0u);  // one codel per step: the new start codel runs next
  s = a.step(c);
  EXPECT_EQ(s.started, 2u);
  EXPECT_EQ(a.instance(), 2u);
  EXPECT_EQ(c.log, "STS");  // start 1, stop 1, start 2
}

TEST(Activity, InterruptAlsoDropsAPendingRequest) {
  Activity a;
  ScriptedCodels c;
  c.activity = &a;
  a.request(3);
  a.interrupt();
  EXPECT_EQ(a.step(c).started, 0u);
  EXPECT_EQ(c.log, "");
}

// The component's logic on a scripted pipeline and a scripted clock: the Localize activity's
// codels, every named exception, preemption, cancel, reset, attributes, and the head pose
// handed to the filter.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "component_fixture.h"

using namespace binloc;
using namespace binloc::component;

TEST_F(ComponentTest, LocalizeSucceedsOnceTheEntropyFallsBelowTheThreshold) {
  for (int i = 0; i < 4; ++i) cycle();
  const std::uint32_t id = localize(2.45);
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event));
  EXPECT_EQ(event.instance, id);
  EXPECT_EQ(event.end, ActivityEnd::kSucceeded);
  EXPECT_FALSE(event.exception);
  EXPECT_LT(event.estimate.tracks[0].entropy, 2.45);
  // Exec at cycle 6 saw entropy 2.3 and yielded stop; the stop codel ran at cycle 8, and the
  // result carries the newest posterior then (filter step 9).
  EXPECT_NEAR(event.estimate.tracks[0].entropy, 2.1, 1e-12);
  // The stop codel leaves the zero command on the command port.
  ASSERT_TRUE(component->commandPort().fetch());
  EXPECT_FALSE(component->commandPort().front().moving);
  // No joint was commanded or measured: the zero command names none.
  EXPECT_EQ(component->commandPort().front().joints.count, 0u);
  ASSERT_TRUE(component->statePort().fetch());
  EXPECT_EQ(component->statePort().front().codel, CodelState::kEther);
}

TEST_F(ComponentTest, WithSeveralTracksLocalizeSucceedsOnlyOnceEveryTrackIsCertain) {
  // Track 1 falls below 2.45 at filter step 6 (2.4); track 2 is uninitialised until step 9 and
  // then 0.5 nats above track 1, so it falls below at step 11 (3.0 + 0.5 - 1.1 = 2.4).
  script.second_track_from = 9;
  script.second_track_lag = 0.5;
  for (int i = 0; i < 4; ++i) cycle();
  localize(2.45);
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event));
  EXPECT_EQ(event.end, ActivityEnd::kSucceeded);
  ASSERT_EQ(event.estimate.track_count, 2u);
  EXPECT_EQ(event.estimate.tracks[0].id, kSingleTrackId);
  EXPECT_EQ(event.estimate.tracks[1].id, kSingleTrackId + 1);
  EXPECT_TRUE(event.estimate.tracks[1].initialised);
  // Exec at cycle 10 saw step 11's posterior and yielded stop; the stop codel ran at cycle 12,
  // with step 13's posterior: 3.0 - 1.3 = 1.7 and 2.2.
  EXPECT_NEAR(event.estimate.tracks[0].entropy, 1.7, 1e-12);
  EXPECT_NEAR(event.estimate.tracks[1].entropy, 2.2, 1e-12);
}

TEST_F(ComponentTest, LocalizeDoesNotSucceedWhileATrackIsUninitialised) {
  script.second_track_from = 1000;  // never
  cycle();
  localize(2.45, 1.0);
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event));
  EXPECT_EQ(event.end, ActivityEnd::kFailed);
  EXPECT_EQ(event.exception.code, ExceptionCode::kTimeout);
  EXPECT_LT(event.estimate.tracks[0].entropy, 2.45 - 1.0) << "the first track alone was certain long before";
}

TEST_F(ComponentTest, WhileLocalizingTheCommandPortCarriesTheControllerOutput) {
  cycle();
  localize(0.1);
  for (int i = 0; i < 6; ++i) cycle();
  ASSERT_TRUE(component->commandPort().fetch());
  const CommandPort& cmd = component->commandPort().front();
  EXPECT_TRUE(cmd.moving);
  EXPECT_EQ(cmd.base_vx, 0.1);
  ASSERT_EQ(cmd.joints.count, 1u);
  EXPECT_STREQ(cmd.joints.nameOf(0), "neck_joint");
  EXPECT_EQ(cmd.joints.velocity[0], 0.2);
  EXPECT_STREQ(cmd.strategy, "info_gradient");
  EXPECT_GT(cmd.header.audio_arrival_ns, 0);
  ASSERT_TRUE(component->statePort().fetch());
  const StatePort& s = component->statePort().front();
  EXPECT_EQ(s.codel, CodelState::kExec);
  EXPECT_EQ(s.task_count, 2u);
  EXPECT_STREQ(s.tasks[0].name, "filter");
  EXPECT_STREQ(s.tasks[1].name, "control");
  // Stopped, the command is zero for the joint it moved, by name.
  component->interruptLocalize(0);
  for (int i = 0; i < 3; ++i) cycle();
  ASSERT_TRUE(component->commandPort().fetch());
  const CommandPort& stop = component->commandPort().front();
  EXPECT_FALSE(stop.moving);
  ASSERT_EQ(stop.joints.count, 1u);
  EXPECT_STREQ(stop.joints.nameOf(0), "neck_joint");
  EXPECT_EQ(stop.joints.velocity[0], 0.0);
}

TEST_F(ComponentTest, TheFilterIsGivenTheHeadPoseAtEachWindowCentre) {
  for (int i = 0; i < 6; ++i) cycle();
  ASSERT_EQ(script.heads.size(), 6u);
  for (std::size_t k = 0; k < script.heads.size(); ++k) {
    // Window k holds samples 50 k .. 50 k + 49; its centre sample is 50 k + 25.
    const double t = 0.05 * static_cast<double>(k) + 0.025;
    EXPECT_NEAR(script.times[k], t, 1e-12);
    // Poses are interpolated linearly between 10 ms samples of a curved path: 1e-4 close; the
    // yaw, linear in t, exactly so.
    EXPECT_NEAR(script.heads[k].x, head(t).x, 1e-4);
    EXPECT_NEAR(script.heads[k].y, head(t).y, 1e-4);
    EXPECT_NEAR(script.heads[k].yaw, head(t).yaw, 1e-12);
  }
  // Each window was the newest one: its first sample is index 50 k (encoded in the samples).
  ASSERT_TRUE(component->likelihoodPort().fetch());
  EXPECT_EQ(component->likelihoodPort().front().best_azimuth, 250.0f);
}

namespace {
template <class R, class = void>
struct CanPublish : std::false_type {};
template <class R>
struct CanPublish<R, std::void_t<decltype(std::declval<R&>().publish()), decltype(std::declval<R&>().back())>>
    : std::true_type {};
}  // namespace

TEST_F(ComponentTest, ReadersOfThePortsCanOnlyFetchAndLook) {
  static_assert(!CanPublish<PortReader<LikelihoodPort>>::value, "a reader must not write a port");
  static_assert(CanPublish<rt::LatestValue<LikelihoodPort>>::value, "the detector sees the writer's side");
  static_assert(std::is_same<decltype(component->posteriorPort().front()), const PosteriorPort&>::value,
                "front() is a read-only view");
  EXPECT_FALSE(component->posteriorPort().fetch()) << "nothing published before the first cycle";
  cycle();
  EXPECT_TRUE(component->statePort().fetch());
  EXPECT_FALSE(component->statePort().fetch()) << "taken once";
}

TEST_F(ComponentTest, StoppingTheAudioRaisesNoAudio) {
  for (int i = 0; i < 2; ++i) cycle();
  const std::uint32_t id = localize(0.1);
  cycle();
  cycle();
  audio = false;
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 30));
  EXPECT_EQ(event.instance, id);
  EXPECT_EQ(event.end, ActivityEnd::kFailed);
  EXPECT_EQ(event.exception.code, ExceptionCode::kNoAudio);
  EXPECT_NE(std::string(event.exception.detail).find("limit 0.500 s"), std::string::npos) << event.exception.detail;
  // Raised within one control period after the 0.5 s: 4 x 50 ms cycles fed, then silence.
  EXPECT_LE(cycles, 4 + 10 + 2 + 1);
}

TEST_F(ComponentTest, NoAudioAtAllAlsoRaisesNoAudio) {
  audio = false;
  localize(0.1);
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 30));
  EXPECT_EQ(event.exception.code, ExceptionCode::kNoAudio);
}

TEST_F(ComponentTest, ASampleGapRaisesAudioGap) {
  for (int i = 0; i < 2; ++i) cycle();
  localize(0.1);
  cycle();
  gap_next = true;
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 10));
  EXPECT_EQ(event.exception.code, ExceptionCode::kAudioGap);
  EXPECT_NE(std::string(event.exception.detail).find("10 samples lost"), std::string::npos) << event.exception.detail;
}

TEST_F(ComponentTest, AGapBeforeTheGoalDoesNotFailIt) {
  cycle();
  gap_next = true;
  cycle();
  cycle();
  localize(2.7);
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event));
  EXPECT_EQ(event.end, ActivityEnd::kSucceeded);
}

TEST_F(ComponentTest, AnUnknownHeadPoseRaisesNoTf) {
  tf = false;
  localize(0.1);
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 10));
  EXPECT_EQ(event.exception.code, ExceptionCode::kNoTf);
  EXPECT_NE(std::string(event.exception.detail).find("no odom -> head pose"), std::string::npos);
  EXPECT_TRUE(script.heads.empty());  // no filter step without the head pose
}

TEST_F(ComponentTest, ANeckFaultRaisesNeckFault) {
  cycle();
  localize(0.1);
  cycle();
  component->setJoints(neckJoint(0.3), true, "EMCY 0x8611 following error");
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 10));
  EXPECT_EQ(event.exception.code, ExceptionCode::kNeckFault);
  EXPECT_STREQ(event.exception.detail, "neck drive fault: EMCY 0x8611 following error");
  EXPECT_EQ(script.last_neck_angle, 0.0);  // no control step ran with the faulty neck
}

TEST_F(ComponentTest, TheGoalTimeoutRaisesTimeout) {
  cycle();
  localize(0.1, 0.3);
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 20));
  EXPECT_EQ(event.exception.code, ExceptionCode::kTimeout);
}

TEST_F(ComponentTest, BadGoalsAreRefusedWithAReason) {
  LocalizeGoal goal;
  std::string error;
  goal.entropy_threshold = std::nan("");
  EXPECT_EQ(component->localize(goal, &error), 0u);
  EXPECT_NE(error.find("e_bad_param: entropy_threshold must be a finite number of nats"), std::string::npos) << error;
  goal.entropy_threshold = 1.0;
  std::strcpy(goal.strategy, "spiral");
  EXPECT_EQ(component->localize(goal, &error), 0u);
  EXPECT_NE(error.find("strategy 'spiral' is unknown"), std::string::npos) << error;
  goal.strategy[0] = '\0';
  goal.timeout = -2.0;
  EXPECT_EQ(component->localize(goal, &error), 0u);
  EXPECT_NE(error.find("timeout must be >= 0 s"), std::string::npos) << error;
}

TEST_F(ComponentTest, ASecondGoalPreemptsTheFirst) {
  cycle();
  const std::uint32_t first = localize(0.1);
  cycle();
  cycle();
  const std::uint32_t second = localize(0.1, 0.0, "rotation");
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 4));
  EXPECT_EQ(event.instance, first);
  EXPECT_EQ(event.end, ActivityEnd::kInterrupted);
  for (int i = 0; i < 4; ++i) cycle();
  ASSERT_TRUE(component->statePort().fetch());
  EXPECT_EQ(component->statePort().front().activity_instance, second);
  EXPECT_EQ(component->statePort().front().codel, CodelState::kExec);
  EXPECT_EQ(script.strategy, "rotation");  // the goal's strategy became the current one
  EXPECT_STREQ(component->attributes().strategy, "rotation");
}

TEST_F(ComponentTest, TwoGoalsBeforeAStepEndTheFirstAsInterrupted) {
  const std::uint32_t first = localize(0.1);
  const std::uint32_t second = localize(0.1);
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 2));
  EXPECT_EQ(event.instance, first);
  EXPECT_EQ(event.end, ActivityEnd::kInterrupted);
  cycle();
  ASSERT_TRUE(component->statePort().fetch());
  EXPECT_EQ(component->statePort().front().activity_instance, second);
}

TEST_F(ComponentTest, CancelInterruptsAndStopsTheMotion) {
  cycle();
  const std::uint32_t id = localize(0.1);
  for (int i = 0; i < 4; ++i) cycle();
  component->interruptLocalize(id + 1);  // another instance: ignored
  component->interruptLocalize(id);
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 4));
  EXPECT_EQ(event.instance, id);
  EXPECT_EQ(event.end, ActivityEnd::kInterrupted);
  ASSERT_TRUE(component->commandPort().fetch());
  EXPECT_FALSE(component->commandPort().front().moving);
  EXPECT_EQ(component->commandPort().front().base_vx, 0.0);
}

TEST_F(ComponentTest, ResetForgetsThePosteriorBeforeTheNextWindow) {
  for (int i = 0; i < 3; ++i) cycle();
  component->reset();
  EXPECT_EQ(script.filter_resets, 0);  // a request, served by the filter task
  cycle();
  EXPECT_EQ(script.filter_resets, 1);
  EXPECT_EQ(script.heads.size(), 4u);  // and the filter goes on with the next window
}

TEST_F(ComponentTest, AttributesAreValidatedThenReachTheTasks) {
  Attributes a = component->attributes();
  a.no_audio_timeout = 0.0;
  EXPECT_NE(component->setAttributes(a).find("no_audio_timeout must be in (0, 10] s"), std::string::npos);
  a.no_audio_timeout = 0.2;
  std::strcpy(a.strategy, "static");
  EXPECT_EQ(component->setAttributes(a), "");
  cycle();
  EXPECT_EQ(script.strategy, "static");
  // The shorter no-audio time-out applies: silence fails the goal sooner.
  cycle();
  localize(0.1);
  audio = false;
  ActivityEvent event;
  ASSERT_TRUE(runUntilEvent(event, 10));
  EXPECT_EQ(event.exception.code, ExceptionCode::kNoAudio);
  EXPECT_NE(std::string(event.exception.detail).find("limit 0.200 s"), std::string::npos);
}

TEST_F(ComponentTest, ChunksBeyondTheSlotsAreDroppedAndCounted) {
  std::size_t accepted = 0;
  while (component->beginAudio()) {
    component->commitAudio();
    ++accepted;
  }
  EXPECT_EQ(accepted, ComponentOptions().audio_slots);
  component->cycleEnd(g_now);
  ASSERT_TRUE(component->statePort().fetch());
  EXPECT_EQ(component->statePort().front().audio_dropped_chunks, 1u);
}

TEST_F(ComponentTest, TheFilterReleasesLockOntoTheChunkArrivals) {
  Attributes a = component->attributes();
  a.phase_lock = true;
  ASSERT_EQ(component->setAttributes(a), "");
  // Chunks arrive every 10 ms at phase 3.3 ms; the grid starts at an arbitrary phase (7 ms).
  std::int64_t release = 1007 * kMs, next_arrival = 1000 * kMs + 3300000, newest = 0, lateness = 0;
  for (int i = 0; i < 80; ++i) {
    while (next_arrival <= release) {
      g_now = newest = next_arrival;
      feedChunk();
      next_arrival += 10 * kMs;
    }
    g_now = release;
    lateness = release - newest;
    release = component->executive().runCycle(release);
  }
  // phase_margin (2 ms) after an arrival, within the 0.25 ms dead band.
  EXPECT_NEAR(static_cast<double>(lateness), 2e6, 0.3e6);
  EXPECT_GT(script.heads.size(), 70u);  // the filter kept running while the grid moved
}

TEST_F(ComponentTest, AnOverdueChunkIsAwaitedUntilTheGraceHasPassedOnTheInjectedClock) {
  Attributes a = component->attributes();
  a.phase_lock = true;
  a.late_chunk_grace = 0.004;
  ASSERT_EQ(component->setAttributes(a), "");
  cycle();            // chunks up to now; the attributes apply
  g_now += 15 * kMs;  // the next chunk (due 10 ms after the last) is 5 ms overdue
  const std::int64_t release = g_now;
  g_tick = kMs;  // each reading of the clock (one per 0.1 ms sleep of the wait) moves it 1 ms on
  component->filterTask(release);
  g_tick = 0;
  // Given up at the first reading at or past release + grace, on the component's clock: the
  // readings at +1, +2, +3 ms found the chunk still overdue, the one at +4 ms ended the wait.
  // (Giving up on CLOCK_MONOTONIC instead, far past this scripted release, would not wait.)
  EXPECT_EQ(g_now - release, 4 * kMs);
  component->cycleEnd(g_now);
  ASSERT_TRUE(component->statePort().fetch());
  EXPECT_EQ(component->statePort().front().late_chunk_waits, 1u);
  // In time: one reading, no wait.
  cycle();
  const std::int64_t again = g_now;
  g_tick = kMs;
  component->filterTask(again);
  g_tick = 0;
  EXPECT_EQ(g_now - again, kMs);
  component->cycleEnd(g_now);
  ASSERT_TRUE(component->statePort().fetch());
  EXPECT_EQ(component->statePort().front().late_chunk_waits, 1u);
}

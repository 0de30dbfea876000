// The cyclic executive: task rates, the absolute release grid, phase shifts, and its deadline
// accounts (misses, release jitter, compute time), on a scripted timeline and on the real clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <thread>
#include <vector>

#include "binloc/rt/periodic_executive.h"

using namespace binloc::rt;

namespace {
constexpr std::int64_t kMs = 1000000;

// The scripted timeline: time stands still except when a sleep ends (at its target plus the
// next scripted wake-up latency, or at once when the target has passed) or a body computes.
std::int64_t g_t = 0;
std::deque<std::int64_t> g_wake_latency;
std::int64_t scriptedNow() { return g_t; }
void scriptedSleepUntil(std::int64_t ns) {
  const std::int64_t latency = g_wake_latency.empty() ? 0 : g_wake_latency.front();
  if (!g_wake_latency.empty()) g_wake_latency.pop_front();
  g_t = std::max(g_t, ns) + latency;
}
Timeline scripted() {
  Timeline t;
  t.now = scriptedNow;
  t.sleep_until = scriptedSleepUntil;
  return t;
}
}  // namespace

TEST(PeriodicExecutive, RunsEachTaskAtItsMultipleInOrder) {
  PeriodicExecutive ex(10000000);
  std::vector<int> order;
  ex.addTask("fast", 1, [&order](std::int64_t) { order.push_back(1); });
  ex.addTask("slow", 2, [&order](std::int64_t) { order.push_back(2); });
  int hooks = 0;
  ex.setCycleHook([&hooks](std::int64_t) { ++hooks; });
  std::int64_t release = 0;
  for (int i = 0; i < 4; ++i) release = ex.runCycle(release);
  EXPECT_EQ(order, (std::vector<int>{1, 2, 1, 1, 2, 1}));
  EXPECT_EQ(hooks, 4);
  EXPECT_EQ(release, 40000000);  // the grid advances by exactly the base period
  EXPECT_EQ(ex.stats()[0].cycles, 4u);
  EXPECT_EQ(ex.stats()[1].cycles, 2u);
  EXPECT_EQ(ex.stats()[1].period_ns, 20000000);
}

TEST(PeriodicExecutive, PhaseShiftsMoveTheNextReleaseAndAreClamped) {
  PeriodicExecutive ex(40000000);
  ex.addTask("t", 1, [&ex](std::int64_t release) {
    if (release == 0) ex.shiftPhase(3000000);
    if (release == 43000000) ex.shiftPhase(-50000000);  // clamped to a quarter period
  });
  std::int64_t r = ex.runCycle(0);
  EXPECT_EQ(r, 43000000);
  r = ex.runCycle(r);
  EXPECT_EQ(r, 43000000 + 40000000 - 10000000);
  r = ex.runCycle(r);
  EXPECT_EQ(r, 73000000 + 40000000);  // a shift applies once
}

TEST(PeriodicExecutive, CountsMissesJitterAndSkippedReleasesOnAScriptedTimeline) {
  // 10 ms grid from 100 ms. Per cycle: the wake-up latency after the sleep and the body's
  // compute time, chosen so that every account has a hand-computed value.
  g_t = 95 * kMs;
  g_wake_latency = {1 * kMs, 0, 0, 3 * kMs, 0};
  const std::vector<std::int64_t> compute = {2 * kMs, 12 * kMs, 1 * kMs, 25 * kMs, 0};
  PeriodicExecutive ex(10 * kMs, scripted());
  std::size_t run = 0;
  std::vector<std::int64_t> releases;
  ex.addTask("sync", 1, [&](std::int64_t release) {
    releases.push_back(release);
    g_t += compute[run++];
  });
  std::vector<std::int64_t> next;
  std::int64_t release = 100 * kMs;
  for (int i = 0; i < 5; ++i) next.push_back(release = ex.tick(release));
  const TaskStats& s = ex.stats()[0];
  // Run 1: woken at 101, ends 103 (deadline 110).  Run 2: woken at 110, ends 122: a miss.
  // Run 3 (release 120): starts at 122, 2 ms late, ends 123.  Run 4 (release 130): woken at
  // 133, ends 158, a miss, and past the deadline of release 140 too, which is skipped (a miss)
  // without a catch-up run.  Run 5 (release 150): starts at 158, 8 ms late, ends in time.
  EXPECT_EQ(releases, (std::vector<std::int64_t>{100 * kMs, 110 * kMs, 120 * kMs, 130 * kMs, 150 * kMs}));
  EXPECT_EQ(next, (std::vector<std::int64_t>{110 * kMs, 120 * kMs, 130 * kMs, 150 * kMs, 160 * kMs}));
  EXPECT_EQ(s.cycles, 5u);
  EXPECT_EQ(s.deadline_misses, 3u);
  EXPECT_EQ(s.jitter_last_ns, 8 * kMs);
  EXPECT_EQ(s.jitter_max_ns, 8 * kMs);
  EXPECT_EQ(s.compute_last_ns, 0);
  EXPECT_EQ(s.compute_max_ns, 25 * kMs);
  EXPECT_DOUBLE_EQ(s.compute_mean_ns, 40.0 * kMs / 5);
}

TEST(PeriodicExecutive, ASkippedReleaseIsAMissOnlyForTheTasksDueInIt) {
  // Base 10 ms; "slow" runs every other cycle (0, 2, 4 ...). Cycle 0 overruns to 35 ms, past the
  // releases of cycles 1 (10 ms) and 2 (20 ms): both are skipped; only cycle 2 had "slow" due.
  g_t = 0;
  g_wake_latency.clear();
  PeriodicExecutive ex(10 * kMs, scripted());
  int fast_runs = 0;
  ex.addTask("fast", 1, [&](std::int64_t) {
    if (fast_runs++ == 0) g_t += 35 * kMs;
  });
  ex.addTask("slow", 2, [](std::int64_t) {});
  EXPECT_EQ(ex.tick(0), 30 * kMs);               // the next run is cycle 3's, at 30 ms
  EXPECT_EQ(ex.stats()[0].deadline_misses, 3u);  // its own late end and cycles 1 and 2
  EXPECT_EQ(ex.stats()[1].deadline_misses, 2u);  // it ran in cycle 0 and ended late, skipped in 2
  EXPECT_EQ(ex.tick(30 * kMs), 40 * kMs);        // cycle 3: "fast" only (5 ms late)
  EXPECT_EQ(ex.stats()[0].cycles, 2u);
  EXPECT_EQ(ex.stats()[1].cycles, 1u);
  EXPECT_EQ(ex.stats()[0].jitter_last_ns, 5 * kMs);
  EXPECT_EQ(ex.tick(40 * kMs), 50 * kMs);  // cycle 4: "slow" is due again
  EXPECT_EQ(ex.stats()[1].cycles, 2u);
  EXPECT_EQ(ex.stats()[1].deadline_misses, 2u);
}

TEST(PeriodicExecutive, ABodyCanStartItsComputeTimeAfterAWait) {
  g_t = 0;
  PeriodicExecutive ex(50 * kMs, scripted());
  ex.addTask("t", 1, [&ex](std::int64_t) {
    g_t += 20 * kMs;  // waiting for input
    ex.markComputeStart(g_t);
    g_t += 2 * kMs;  // the work
  });
  ex.runCycle(0);
  const TaskStats& s = ex.stats()[0];
  EXPECT_EQ(s.compute_last_ns, 2 * kMs);  // the 20 ms wait is not compute
  EXPECT_EQ(s.deadline_misses, 0u);
}

TEST(PeriodicExecutive, TheThreadKeepsAnAbsoluteGridAndCountsSkippedReleases) {
  PeriodicExecutive ex(5000000);  // 5 ms, on CLOCK_MONOTONIC
  std::vector<std::int64_t> releases;
  releases.reserve(64);
  ex.addTask("t", 1, [&releases](std::int64_t release) {
    releases.push_back(release);
    if (releases.size() == 5) std::this_thread::sleep_for(std::chrono::milliseconds(12));  // overrun
  });
  bool reported = false;
  RealtimeOptions rt;
  rt.fifo_priority = 50;  // when permitted; the checks below hold either way
  rt.lock_memory = false;
  ex.start(rt, [&reported](const RealtimeStatus&) { reported = true; });
  while (releases.size() < 12) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ex.stop();
  EXPECT_TRUE(reported);
  // Every release lies on the grid of the first one: multiples of 5 ms, no accumulated drift.
  for (std::int64_t r : releases) EXPECT_EQ((r - releases[0]) % 5000000, 0);
  // The 12 ms overrun of release 4 covered the whole period of at least release 4 + 5 ms,
  // which is skipped (no catch-up burst); each skipped release and the late run are misses.
  EXPECT_GE(releases[5] - releases[4], 10000000);
  const std::int64_t skipped =
      (releases.back() - releases.front()) / 5000000 + 1 - static_cast<std::int64_t>(releases.size());
  EXPECT_GE(skipped, 1);
  EXPECT_GE(static_cast<std::int64_t>(ex.stats()[0].deadline_misses), skipped + 1);
}

// The publishing side's timing: audio-to-publish latency percentiles and the timing log's lines.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "binloc/component/publish_timing.h"

using namespace binloc::component;

namespace {
constexpr std::int64_t kMs = 1000000;

PortHeader header(std::uint64_t seq, std::int64_t arrival_ns, std::int64_t release_ns) {
  PortHeader h;
  h.seq = seq;
  h.audio_arrival_ns = arrival_ns;
  h.release_ns = release_ns;
  return h;
}
}  // namespace

TEST(PublishTiming, LatencyPercentilesAreOverTheArrivalToPublicationTimes) {
  PublishTiming timing;
  // Posterior k (1..100) published k ms after its audio arrived: p50 50 ms, p99 99 ms.
  for (int k = 100; k >= 1; --k) timing.posteriorPublished(header(k, 1000 * kMs * k, 0), 1000 * kMs * k + k * kMs);
  const PublishTiming::Latency p = timing.posteriorLatency();
  EXPECT_EQ(p.count, 100u);
  EXPECT_DOUBLE_EQ(p.p50, 0.050);
  EXPECT_DOUBLE_EQ(p.p99, 0.099);
  // The stop codel's zero command depends on no audio: not a latency.
  timing.commandPublished(header(1, 0, 5 * kMs), 9 * kMs);
  EXPECT_EQ(timing.commandLatency().count, 0u);
  EXPECT_TRUE(std::isnan(timing.commandLatency().p99));
  timing.commandPublished(header(2, 10 * kMs, 12 * kMs), 13 * kMs);
  EXPECT_DOUBLE_EQ(timing.commandLatency().p50, 0.003);
}

TEST(PublishTiming, TheLogHasOneLinePerPortAndPerStateOfBothTasks) {
  const std::string path = ::testing::TempDir() + "publish_timing_" + std::to_string(::getpid()) + ".csv";
  {
    PublishTiming timing;
    ASSERT_EQ(timing.openLog(path), "");
    timing.posteriorPublished(header(7, 100, 300), 450);
    timing.commandPublished(header(3, 100, 320), 500);
    timing.commandPublished(header(4, 0, 330), 510);  // no audio: no line
    StatePort state;
    state.header.seq = 9;
    state.task_count = 2;
    state.tasks[0].jitter_last_ns = 11;
    state.tasks[0].compute_last_ns = 12;
    state.tasks[1].compute_last_ns = 13;
    state.tasks[0].deadline_misses = 1;
    state.tasks[1].deadline_misses = 2;
    state.tasks[0].cycles = 40;
    timing.stateRead(state);
    state.task_count = 1;  // not both tasks: no line
    timing.stateRead(state);
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "posterior,7,100,450,300\ncommand,3,100,500,320\nstate,9,11,12,13,1,2,40\n");
  std::remove(path.c_str());
}

TEST(PublishTiming, ALogThatCannotBeWrittenIsNamed) {
  PublishTiming timing;
  const std::string error = timing.openLog("/nonexistent-dir/timing.csv");
  EXPECT_NE(error.find("/nonexistent-dir/timing.csv"), std::string::npos) << error;
  timing.posteriorPublished(header(1, 100, 0), 200);  // still counts latencies without a log
  EXPECT_EQ(timing.posteriorLatency().count, 1u);
}

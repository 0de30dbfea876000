// The latest-value hand-off (triple buffer): the reader gets the newest value once, never a torn one.
#include <gtest/gtest.h>

#include <thread>

#include "binloc/rt/latest_value.h"

using binloc::rt::LatestValue;

namespace {
struct Pair {
  long a = 0, b = 0;  // the writer keeps b == 2 a; a torn read would break it
};
}  // namespace

TEST(LatestValue, ReaderGetsTheNewestValueOnce) {
  LatestValue<Pair> port;
  EXPECT_FALSE(port.fetch());  // nothing published yet
  port.back() = {1, 2};
  port.publish();
  port.back() = {2, 4};
  port.publish();
  ASSERT_TRUE(port.fetch());
  EXPECT_EQ(port.front().a, 2);  // the newest; 1 was skipped
  EXPECT_EQ(port.lastPublished().a, 2);
  EXPECT_FALSE(port.fetch());    // nothing new since
  EXPECT_EQ(port.front().a, 2);  // and front() keeps it
}

TEST(LatestValue, WritingTheNextValueLeavesTheReadersValueAlone) {
  LatestValue<Pair> port;
  port.back() = {1, 2};
  port.publish();
  ASSERT_TRUE(port.fetch());
  const Pair* held = &port.front();
  for (long i = 2; i < 6; ++i) {  // the writer goes on through every buffer it owns
    port.back() = {i, 2 * i};
    EXPECT_NE(&port.back(), held);
    port.publish();
  }
  EXPECT_EQ(held->a, 1);  // untouched until the reader fetches again
  ASSERT_TRUE(port.fetch());
  EXPECT_EQ(port.front().a, 5);
}

TEST(LatestValue, ConcurrentReaderNeverSeesATornOrOlderValue) {
  LatestValue<Pair> port;
  constexpr long kCount = 200000;
  std::thread writer([&port] {
    for (long i = 1; i <= kCount; ++i) {
      port.back() = {i, 2 * i};
      port.publish();
    }
  });
  long last = 0;
  while (last < kCount) {
    if (!port.fetch()) continue;
    const Pair p = port.front();
    ASSERT_EQ(p.b, 2 * p.a);
    ASSERT_GT(p.a, last);  // values only move forward
    last = p.a;
  }
  writer.join();
}

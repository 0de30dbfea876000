// The monotonic wake-up: a post wakes the waiter (several posts once), and the time-out is kept.
#include <gtest/gtest.h>

#include <thread>

#include "binloc/rt/clock.h"
#include "binloc/rt/wakeup.h"

using namespace binloc::rt;

namespace {
constexpr std::int64_t kMs = 1000000;
}

TEST(Wakeup, WithoutAPostTheWaitLastsTheTimeOut) {
  Wakeup w;
  const std::int64_t t0 = monotonicNowNs();
  EXPECT_FALSE(w.waitFor(20 * kMs));
  const std::int64_t waited = monotonicNowNs() - t0;
  EXPECT_GE(waited, 20 * kMs);
  EXPECT_LT(waited, 200 * kMs);  // generous, for a loaded machine
}

TEST(Wakeup, SeveralPostsAreOneWakeUp) {
  Wakeup w;
  w.post();
  w.post();
  w.post();
  EXPECT_TRUE(w.waitFor(0));
  EXPECT_FALSE(w.waitFor(0));  // the three posts were consumed by one wait
}

TEST(Wakeup, APostFromAnotherThreadEndsTheWait) {
  Wakeup w;
  std::thread poster([&w] {
    sleepForNs(5 * kMs);
    w.post();
  });
  const std::int64_t t0 = monotonicNowNs();
  EXPECT_TRUE(w.waitFor(5000 * kMs));
  EXPECT_LT(monotonicNowNs() - t0, 2000 * kMs);  // woken by the post, long before the time-out
  poster.join();
}

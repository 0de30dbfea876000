// The single-producer single-consumer ring: FIFO order, bounded capacity, in-place slots, two threads.
#include <gtest/gtest.h>

#include <thread>

#include "binloc/rt/spsc_ring.h"

using binloc::rt::SpscRing;

TEST(SpscRing, FifoOrderAndBoundedCapacity) {
  SpscRing<int> ring(3);
  EXPECT_EQ(ring.capacity(), 3u);
  EXPECT_TRUE(ring.tryPush(1));
  EXPECT_TRUE(ring.tryPush(2));
  EXPECT_TRUE(ring.tryPush(3));
  EXPECT_FALSE(ring.tryPush(4));  // full: refused, nothing overwritten
  int v = 0;
  EXPECT_TRUE(ring.tryPop(&v));
  EXPECT_EQ(v, 1);
  EXPECT_TRUE(ring.tryPush(4));
  for (int expected : {2, 3, 4}) {
    ASSERT_TRUE(ring.tryPop(&v));
    EXPECT_EQ(v, expected);
  }
  EXPECT_FALSE(ring.tryPop(&v));
  EXPECT_EQ(ring.front(), nullptr);
}

TEST(SpscRing, ASlotFilledInPlaceIsInvisibleUntilCommitted) {
  SpscRing<int> ring(2);
  int* slot = ring.beginPush();
  ASSERT_NE(slot, nullptr);
  *slot = 7;
  EXPECT_EQ(ring.front(), nullptr);  // not yet committed
  ring.commitPush();
  ASSERT_NE(ring.front(), nullptr);
  EXPECT_EQ(*ring.front(), 7);
  EXPECT_EQ(*ring.front(), 7);  // front() does not consume
  ring.popFront();
  EXPECT_EQ(ring.front(), nullptr);
  // Wrapping around the end of the slot array keeps the order.
  for (int round = 0; round < 5; ++round) {
    ASSERT_TRUE(ring.tryPush(2 * round));
    ASSERT_TRUE(ring.tryPush(2 * round + 1));
    EXPECT_EQ(ring.beginPush(), nullptr);  // full
    int v = -1;
    ASSERT_TRUE(ring.tryPop(&v));
    EXPECT_EQ(v, 2 * round);
    ASSERT_TRUE(ring.tryPop(&v));
    EXPECT_EQ(v, 2 * round + 1);
  }
}

TEST(SpscRing, TwoThreadsPassEveryValueInOrder) {
  constexpr int kCount = 200000;
  SpscRing<long> ring(16);
  std::thread producer([&ring] {
    for (long i = 0; i < kCount;) {
      if (ring.tryPush(i)) ++i;
    }
  });
  long expected = 0, v = 0;
  while (expected < kCount) {
    if (ring.tryPop(&v)) {
      ASSERT_EQ(v, expected);
      ++expected;
    }
  }
  producer.join();
}

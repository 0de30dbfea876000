#include <gtest/gtest.h>

#include "binloc_drivers/audio/capture_clock.h"

using namespace binloc_drivers::audio;

TEST(CaptureClock, FirstSampleIsDelayPlusChunkOlderThanTheStatus) {
  // 44.1 kHz: 441 frames = 10 ms; 100 frames captured since the read = 2267573.7 ns.
  EXPECT_EQ(firstSampleTimeNs(1000000000, 0, 441, 44100.0), 990000000);
  EXPECT_EQ(firstSampleTimeNs(1000000000, 100, 441, 44100.0), 1000000000 - 12267574);
  EXPECT_EQ(firstSampleTimeNs(5000000, 480, 480, 48000.0), -15000000);  // may precede the epoch
}

TEST(CaptureClock, FramesLostRoundsTheTimeGap) {
  const double rate = 44100.0;
  const int64_t frame_ns = 22676;  // 1/44100 s is 22675.7 ns
  EXPECT_EQ(framesLost(0, 0, rate), 0u);
  EXPECT_EQ(framesLost(1000, 0, rate), 0u);            // never negative
  EXPECT_EQ(framesLost(0, 1000000000, rate), 44100u);  // one second
  EXPECT_EQ(framesLost(0, 1000 * frame_ns + frame_ns / 3, rate), 1000u);
  EXPECT_EQ(framesLost(0, 1000 * frame_ns + 2 * frame_ns / 3, rate), 1001u);
}

TEST(CaptureClock, OtherClockKeepsTheAge) {
  EXPECT_EQ(toOtherClockNs(900, 1000, 1700000000000000000), 1700000000000000000 - 100);
  EXPECT_EQ(toOtherClockNs(1000, 1000, 5), 5);
}

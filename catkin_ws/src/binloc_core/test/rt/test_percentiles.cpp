// Percentiles by the nearest rank, against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "binloc/rt/percentiles.h"

using binloc::rt::percentile;
using binloc::rt::RollingPercentiles;

TEST(Percentile, IsTheSampleAtTheNearestRank) {
  // Five samples (any order): sorted 15 20 35 40 50. Rank ceil(q * 5): q = 0.3 -> 2 (20),
  // 0.4 -> 2 (20), 0.5 -> 3 (35), 0.81 -> 5 (50), 1 -> 5 (50); q = 0 -> the smallest.
  const std::vector<double> v = {40, 15, 50, 35, 20};
  EXPECT_EQ(percentile(v, 0.0), 15.0);
  EXPECT_EQ(percentile(v, 0.05), 15.0);
  EXPECT_EQ(percentile(v, 0.2), 15.0);
  EXPECT_EQ(percentile(v, 0.3), 20.0);
  EXPECT_EQ(percentile(v, 0.4), 20.0);
  EXPECT_EQ(percentile(v, 0.5), 35.0);
  EXPECT_EQ(percentile(v, 0.79), 40.0);
  EXPECT_EQ(percentile(v, 0.81), 50.0);
  EXPECT_EQ(percentile(v, 1.0), 50.0);
  EXPECT_EQ(percentile(v, 1.5), 50.0);   // clamped to the largest
  EXPECT_EQ(percentile(v, -0.5), 15.0);  // clamped to the smallest
}

TEST(Percentile, P99OfAHundredIsTheSecondLargestAndOfTwoHundredTheThird) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);  // 1..100, reversed
  EXPECT_EQ(percentile(v, 0.99), 99.0);           // rank 99
  EXPECT_EQ(percentile(v, 0.5), 50.0);            // rank 50
  for (int i = 101; i <= 200; ++i) v.push_back(i);
  EXPECT_EQ(percentile(v, 0.99), 198.0);  // rank 198 of 200
}

TEST(Percentile, OfNothingIsNaN) {
  EXPECT_TRUE(std::isnan(percentile(std::vector<double>(), 0.5)));
  RollingPercentiles none(4);
  EXPECT_EQ(none.count(), 0u);
  EXPECT_TRUE(std::isnan(none.percentile(0.5)));
}

TEST(RollingPercentiles, KeepsOnlyTheLastSamples) {
  RollingPercentiles r(3);
  r.add(10);
  r.add(1);
  EXPECT_EQ(r.count(), 2u);
  EXPECT_EQ(r.percentile(1.0), 10.0);
  EXPECT_EQ(r.percentile(0.5), 1.0);  // rank ceil(0.5 * 2) = 1 of {1, 10}
  r.add(5);
  r.add(7);  // 10 drops out: {1, 5, 7}
  r.add(3);  // 1 drops out: {5, 7, 3}
  EXPECT_EQ(r.count(), 3u);
  EXPECT_EQ(r.percentile(1.0), 7.0);
  EXPECT_EQ(r.percentile(0.0), 3.0);
  EXPECT_EQ(r.percentile(0.5), 5.0);  // rank 2 of {3, 5, 7}
  EXPECT_EQ(r.percentile(0.5), 5.0);  // asking again does not disturb the window
}

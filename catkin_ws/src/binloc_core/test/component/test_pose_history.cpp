// Head poses at the window times: interpolation and the tolerance beyond the ends.
#include <gtest/gtest.h>

#include "binloc/rt/angles.h"
#include "binloc/component/pose_history.h"

using namespace binloc;
using namespace binloc::component;

TEST(PoseHistory, InterpolatesBetweenSamplesIncludingAcrossPi) {
  PoseHistory h(8);
  h.push({1.0, {0.0, 0.0, deg2rad(170)}});
  h.push({2.0, {1.0, -2.0, deg2rad(-170)}});
  Pose2 p;
  ASSERT_TRUE(h.at(1.25, 0.0, &p));
  EXPECT_NEAR(p.x, 0.25, 1e-12);
  EXPECT_NEAR(p.y, -0.5, 1e-12);
  EXPECT_NEAR(p.yaw, deg2rad(175), 1e-12);  // the short way round, not through 0
  ASSERT_TRUE(h.at(1.75, 0.0, &p));
  EXPECT_NEAR(p.yaw, deg2rad(-175), 1e-12);
}

TEST(PoseHistory, HoldsTheEndsWithinTheToleranceOnly) {
  PoseHistory h(8);
  Pose2 p;
  EXPECT_FALSE(h.at(0.0, 10.0, &p));  // empty: unknown
  h.push({1.0, {1.0, 0.0, 0.0}});
  h.push({2.0, {2.0, 0.0, 0.0}});
  ASSERT_TRUE(h.at(2.1, 0.2, &p));
  EXPECT_EQ(p.x, 2.0);
  EXPECT_FALSE(h.at(2.3, 0.2, &p));
  EXPECT_TRUE(h.at(0.9, 0.2, &p));
  EXPECT_FALSE(h.at(0.7, 0.2, &p));
}

TEST(PoseHistory, KeepsTheNewestCapacitySamplesInTimeOrder) {
  PoseHistory h(4);
  for (int i = 0; i < 10; ++i) h.push({static_cast<double>(i), {static_cast<double>(i), 0.0, 0.0}});
  h.push({5.0, {-1.0, 0.0, 0.0}});  // older than the newest: ignored
  EXPECT_EQ(h.size(), 4u);
  Pose2 p;
  EXPECT_FALSE(h.at(5.0, 0.0, &p));  // dropped from the front
  ASSERT_TRUE(h.at(8.5, 0.0, &p));
  EXPECT_NEAR(p.x, 8.5, 1e-12);
}

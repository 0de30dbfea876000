// Planar rigid motions: relative motion, head motion in the head frame, twist integration.
#include <gtest/gtest.h>

#include "binloc/common/pose2.h"

using namespace binloc;

TEST(Pose2, BetweenRecoversTheRelativeMotion) {
  const Pose2 a{1.0, 2.0, 0.3}, motion{0.5, -0.2, 0.7};
  const Pose2 b = a.compose(motion);
  const Pose2 m = Pose2::between(a, b);
  EXPECT_NEAR(m.x, motion.x, 1e-12);
  EXPECT_NEAR(m.y, motion.y, 1e-12);
  EXPECT_NEAR(m.yaw, motion.yaw, 1e-12);
}

TEST(Pose2, HeadMotionKeepsAWorldPointFixed) {
  // A source fixed in the world, seen from a head that moves: its head-frame coordinates
  // after the motion must equal the world point expressed in the new head pose.
  const Pose2 head0{0.2, -0.1, 0.4}, motion{0.3, 0.1, -0.9};
  const Eigen::Vector2d source_world(2.0, 1.5);
  const Eigen::Vector2d s0 = head0.inverseTransform(source_world);
  const Eigen::Vector2d s1 = applyHeadMotion(motion, s0);
  const Eigen::Vector2d expected = head0.compose(motion).inverseTransform(source_world);
  EXPECT_NEAR((s1 - expected).norm(), 0.0, 1e-12);
  // Pure rotation to the left by 90 degrees: a source ahead ends up on the right (-y).
  const Eigen::Vector2d r = applyHeadMotion({0, 0, kPi / 2}, {1.0, 0.0});
  EXPECT_NEAR(r.x(), 0.0, 1e-12);
  EXPECT_NEAR(r.y(), -1.0, 1e-12);
}

TEST(Pose2, IntegrateTwistIsTheExactArc) {
  // A quarter circle of radius 1: forward at 1 m/s while turning at pi/2 rad/s for 1 s ends at
  // (1, 1) facing +y, and the same twist in 1000 small steps lands on the same pose.
  const Pose2 arc = integrateTwist(1.0, 0.0, kPi / 2, 1.0);
  const double r = 1.0 / (kPi / 2);
  EXPECT_NEAR(arc.x, r, 1e-12);
  EXPECT_NEAR(arc.y, r, 1e-12);
  EXPECT_NEAR(arc.yaw, kPi / 2, 1e-12);
  Pose2 steps;
  for (int i = 0; i < 1000; ++i) steps = steps.compose(integrateTwist(1.0, 0.0, kPi / 2, 1e-3));
  EXPECT_NEAR(steps.x, arc.x, 1e-9);
  EXPECT_NEAR(steps.y, arc.y, 1e-9);
  const Pose2 straight = integrateTwist(0.2, -0.1, 0.0, 2.0);
  EXPECT_NEAR(straight.x, 0.4, 1e-12);
  EXPECT_NEAR(straight.y, -0.2, 1e-12);
}

namespace binloc {
namespace {

TEST(Pose2, InterpolationTurnsTheShortWayThroughPlusMinusPi) {
  // From 170 deg to -170 deg is a 20 deg turn through 180 deg, not 340 deg back through 0.
  const double from = 170.0 * kPi / 180.0, to = -170.0 * kPi / 180.0;
  const Pose2 mid = interpolatePose({0.0, 0.0, from}, {2.0, -4.0, to}, 0.5);
  EXPECT_DOUBLE_EQ(mid.x, 1.0);
  EXPECT_DOUBLE_EQ(mid.y, -2.0);
  EXPECT_NEAR(std::abs(mid.yaw), kPi, 1e-12);
  const Pose2 quarter = interpolatePose({0.0, 0.0, from}, {0.0, 0.0, to}, 0.25);
  EXPECT_NEAR(quarter.yaw, 175.0 * kPi / 180.0, 1e-12);
}

TEST(Pose2, InterpolationEndsAtTheTwoPoses) {
  const Pose2 a{1.0, 2.0, 0.3}, b{-1.0, 0.5, -2.9};
  const Pose2 at0 = interpolatePose(a, b, 0.0), at1 = interpolatePose(a, b, 1.0);
  EXPECT_DOUBLE_EQ(at0.x, a.x);
  EXPECT_DOUBLE_EQ(at0.yaw, a.yaw);
  EXPECT_DOUBLE_EQ(at1.y, b.y);
  EXPECT_NEAR(at1.yaw, b.yaw, 1e-15);
}

}  // namespace
}  // namespace binloc

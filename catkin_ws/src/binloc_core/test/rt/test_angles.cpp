// Angle helpers: wrapping to (-pi, pi], differences across the cut, the front/back mirror.
#include <gtest/gtest.h>

#include <cmath>

#include "binloc/rt/angles.h"

using namespace binloc;

TEST(Angles, WrapIsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
  EXPECT_NEAR(wrapAngle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.25), -0.25, 1e-15);
  EXPECT_NEAR(angleDiff(deg2rad(179), deg2rad(-179)), deg2rad(-2), 1e-12);
}

TEST(Angles, FrontBackMirrorKeepsTheInterauralProjection) {
  for (double deg : {0.0, 30.0, 90.0, 135.0, -60.0, 180.0}) {
    const double t = deg2rad(deg), m = frontBackMirror(t);
    EXPECT_NEAR(std::sin(m), std::sin(t), 1e-12) << deg;   // same lateral (ITD) coordinate
    EXPECT_NEAR(std::cos(m), -std::cos(t), 1e-12) << deg;  // opposite side of the interaural axis
  }
}

TEST(Angles, WrapAddsTheWholeTurnsThatBringAnAngleIntoTheInterval) {
  // a = w + 2 pi k with w in (-pi, pi] and k an integer, for angles many turns away.
  for (double a : {0.5, -0.5, 3.5, -3.5, 7.0, -7.0, 100.0, -100.0, 1e4, -1e4}) {
    const double w = wrapAngle(a);
    EXPECT_GT(w, -kPi) << a;
    EXPECT_LE(w, kPi) << a;
    const double turns = (a - w) / kTwoPi;
    EXPECT_NEAR(turns, std::round(turns), 1e-9) << a;
  }
  EXPECT_DOUBLE_EQ(kTwoPi, 2.0 * kPi);
  EXPECT_NEAR(wrapAngle(kTwoPi), 0.0, 1e-15);
}

TEST(Angles, DegreesAndRadiansConvertBothWays) {
  EXPECT_DOUBLE_EQ(deg2rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad2deg(kPi / 2), 90.0);
  EXPECT_NEAR(rad2deg(deg2rad(-37.5)), -37.5, 1e-12);
}

// Simulated neck drive, base and odometry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "binloc/sim/kinematics.h"

using namespace binloc;

TEST(JointDrives, FirstOrderResponseWithinLimits) {
  const JointSpec spec;  // the default neck_joint
  const double tau = 0.05, dt = 0.001;
  JointDrives drives({spec}, JointArray{}, tau);
  JointArray command;
  command.add("neck_joint", 0.0, 0.5);
  for (int k = 0; k < 50; ++k) drives.step(command, dt);  // t = tau
  EXPECT_NEAR(drives.state().velocity[0], 0.5 * (1 - std::exp(-1.0)), 1e-6);
  for (int k = 0; k < 500; ++k) drives.step(command, dt);
  EXPECT_NEAR(drives.state().velocity[0], 0.5 * (1 - std::exp(-11.0)), 1e-6);  // t = 11 tau
  // Commands beyond the speed limit are capped; the joint stops at its limit.
  command.velocity[0] = 10.0;
  for (int k = 0; k < 20000; ++k) {
    drives.step(command, dt);
    EXPECT_LE(drives.state().velocity[0], spec.max_speed + 1e-12);
    EXPECT_LE(drives.state().position[0], spec.max + 1e-12);
  }
  EXPECT_DOUBLE_EQ(drives.state().position[0], spec.max);
}

TEST(JointDrives, EachJointFollowsItsOwnCommandByName) {
  // Pan-tilt: the tilt starts at 0.2 and is commanded nothing (holds), the pan follows its
  // velocity; commands for joints the head does not have are ignored.
  const std::vector<JointSpec> pan_tilt{{"pan", JointAxis::kYaw, -2, 2, 1}, {"tilt", JointAxis::kPitch, -0.5, 0.5, 1}};
  JointArray initial;
  initial.add("tilt", 0.2);
  JointDrives drives(pan_tilt, initial, 0.0);
  JointArray command;
  command.add("wheel", 0.0, 3.0);
  command.add("pan", 0.0, 0.4);
  for (int k = 0; k < 10; ++k) drives.step(command, 0.1);
  ASSERT_EQ(drives.state().count, 2u);
  EXPECT_STREQ(drives.state().nameOf(0), "pan");
  EXPECT_NEAR(drives.state().position[0], 0.4, 1e-12);
  EXPECT_EQ(drives.state().position[1], 0.2);
  EXPECT_EQ(drives.state().velocity[1], 0.0);
}

TEST(MobileBase, HolonomicAndDifferentialKinematics) {
  KinematicsSpec spec;
  spec.actuation_noise = 0.0;
  spec.odometry_translation_std = spec.odometry_rotation_std = 0.0;
  std::mt19937_64 rng(1);
  MotionCommand c;
  c.base_vx = 0.2;
  c.base_vy = 0.1;
  MobileBase holo(Pose2{}, spec, rng);
  for (int k = 0; k < 100; ++k) holo.step(c, 0.01);
  EXPECT_NEAR(holo.pose().x, 0.2, 1e-12);
  EXPECT_NEAR(holo.pose().y, 0.1, 1e-12);
  EXPECT_NEAR(holo.odometry().x, 0.2, 1e-12);  // no odometry noise: odometry = truth
  spec.differential = true;
  MobileBase diff(Pose2{}, spec, rng);
  c.base_wz = kPi / 2;  // quarter turn in 1 s while driving: an arc of radius 0.2 / (pi/2)
  for (int k = 0; k < 100; ++k) diff.step(c, 0.01);
  const double r = 0.2 / (kPi / 2);
  EXPECT_NEAR(diff.pose().x, r, 1e-9);
  EXPECT_NEAR(diff.pose().y, r, 1e-9);  // vy ignored: the arc of vx alone
  EXPECT_NEAR(diff.pose().yaw, kPi / 2, 1e-9);
}

TEST(MobileBase, OdometryDriftsAsARandomWalk) {
  // After 1 m straight in 100 steps the odometry's lateral error has std odometry_translation_std.
  KinematicsSpec spec;
  spec.actuation_noise = 0.0;
  spec.odometry_translation_std = 0.02;
  spec.odometry_rotation_std = 0.0;
  std::mt19937_64 rng(3);
  double sum2 = 0.0;
  const int runs = 400;
  MotionCommand c;
  c.base_vx = 1.0;
  for (int i = 0; i < runs; ++i) {
    MobileBase b(Pose2{}, spec, rng);
    for (int k = 0; k < 100; ++k) b.step(c, 0.01);
    EXPECT_NEAR(b.pose().y, 0.0, 1e-12);  // the truth does not drift
    sum2 += b.odometry().y * b.odometry().y;
  }
  EXPECT_NEAR(std::sqrt(sum2 / runs), 0.02, 0.02 * 0.15);
}

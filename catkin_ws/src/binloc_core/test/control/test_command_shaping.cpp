// Command shaping: ascent scaling, speed and acceleration limits, keep-out, neck/base split.
#include <gtest/gtest.h>

#include <cmath>

#include "binloc/rt/angles.h"
#include "binloc/common/pose2.h"
#include "binloc/control/command_shaping.h"

using namespace binloc;

namespace {

Mixture single(const Eigen::Vector2d& mean, double weight = 1.0) {
  Hypothesis h;
  h.weight = weight;
  h.gaussian.mean = mean;
  h.gaussian.cov = 0.01 * Eigen::Matrix2d::Identity();
  return {h};
}

/// Advances the head pose (world) by a head-frame velocity over dt; exact for constant twist
/// up to O(dt^2) in rotation, like the simulator.
Pose2 advance(const Pose2& head, const HeadVelocity& v, double dt) {
  return head.compose(Pose2{v.linear.x() * dt, v.linear.y() * dt, v.yaw_rate * dt});
}

}  // namespace

TEST(CommandShaping, AscentIsFullSpeedAlongTheScaledGradient) {
  MotionLimits lim;
  const Eigen::Vector3d g(2.0, -1.0, 0.5);
  const HeadVelocity v = ascentVelocity(g, lim, BaseKind::kHolonomic, 0.0);
  // On the ellipsoid boundary...
  const double e = std::pow(v.linear.norm() / lim.max_linear_speed, 2) + std::pow(v.yaw_rate / lim.max_yaw_rate, 2);
  EXPECT_NEAR(e, 1.0, 1e-12);
  // ...and parallel to D^2 g.
  const Eigen::Vector3d d2g(lim.max_linear_speed * lim.max_linear_speed * g(0),
                            lim.max_linear_speed * lim.max_linear_speed * g(1),
                            lim.max_yaw_rate * lim.max_yaw_rate * g(2));
  const Eigen::Vector3d vv(v.linear.x(), v.linear.y(), v.yaw_rate);
  EXPECT_NEAR(vv.normalized().dot(d2g.normalized()), 1.0, 1e-12);
  // Maximises the first-order gain g . v on the ellipsoid: better than nearby boundary points.
  for (double t : {-0.1, 0.1}) {
    Eigen::Vector3d w(vv(0) / lim.max_linear_speed, vv(1) / lim.max_linear_speed, vv(2) / lim.max_yaw_rate);
    w(0) += t;
    w.normalize();
    const Eigen::Vector3d other(w(0) * lim.max_linear_speed, w(1) * lim.max_linear_speed, w(2) * lim.max_yaw_rate);
    EXPECT_LT(g.dot(other), g.dot(vv));
  }
  EXPECT_EQ(ascentVelocity(Eigen::Vector3d::Zero(), lim, BaseKind::kHolonomic, 0.0).linear.norm(), 0.0);
}

TEST(CommandShaping, DifferentialBaseTranslatesOnlyAlongItsAxis) {
  MotionLimits lim;
  const JointSpec neck;
  const double q = 0.7;  // neck turned left: the base's x axis points to -q in the head frame
  const HeadVelocity v = ascentVelocity({0.0, 1.0, 0.0}, lim, BaseKind::kDifferential, q);
  const Eigen::Vector2d base_x(std::cos(q), -std::sin(q));
  EXPECT_NEAR(std::abs(v.linear.normalized().dot(base_x)), 1.0, 1e-12);
  const BaseAndNeck cmd = splitRotation(v, q, neck, lim, BaseKind::kDifferential, 0.1);
  EXPECT_EQ(cmd.base_vy, 0.0);
  EXPECT_NEAR(cmd.base_vx, v.linear.dot(base_x), 1e-12);
}

TEST(CommandShaping, SpeedAndAccelerationLimits) {
  MotionLimits lim;
  const double dt = 0.1;
  HeadVelocity wish;
  wish.linear = {5.0, 0.0};
  wish.yaw_rate = -9.0;
  HeadVelocity v;
  for (int k = 0; k < 100; ++k) {
    const HeadVelocity next = limitVelocity(wish, v, lim, dt);
    EXPECT_LE((next.linear - v.linear).norm(), lim.max_linear_accel * dt + 1e-12);
    EXPECT_LE(std::abs(next.yaw_rate - v.yaw_rate), lim.max_yaw_accel * dt + 1e-12);
    EXPECT_LE(next.linear.norm(), lim.max_linear_speed + 1e-12);
    EXPECT_LE(std::abs(next.yaw_rate), lim.max_yaw_rate + 1e-12);
    v = next;
  }
  EXPECT_NEAR(v.linear.x(), lim.max_linear_speed, 1e-12);
  EXPECT_NEAR(v.yaw_rate, -lim.max_yaw_rate, 1e-12);
}

TEST(CommandShaping, KeepOutHoldsInClosedLoop) {
  // The head is ordered at full speed straight at a hypothesis 3 m away, and through a pair of
  // them; with acceleration limits in the loop it must stop outside the radius.
  MotionLimits lim;
  const double dt = 0.1, radius = 0.5;
  for (double start : {3.0, 0.9, 0.55}) {
    const Eigen::Vector2d source_world(start, 0.0);
    Mixture hyps = single(source_world);
    hyps.push_back(single({start + 0.2, 0.4}, 0.5)[0]);
    Pose2 head;
    HeadVelocity v;
    double closest = 1e9;
    for (int k = 0; k < 200; ++k) {
      Mixture in_head = hyps;  // hypotheses fixed in the world, seen from the head
      for (auto& h : in_head) h.gaussian.mean = head.inverseTransform(h.gaussian.mean);
      HeadVelocity wish;
      wish.linear = lim.max_linear_speed * in_head[0].gaussian.mean.normalized();
      v = limitVelocity(wish, v, lim, dt);
      v = applyKeepOut(v, in_head, radius, 0.02, lim, dt);
      head = advance(head, v, dt);
      for (const auto& h : hyps) closest = std::min(closest, (h.gaussian.mean - head.translation()).norm());
    }
    EXPECT_GE(closest, radius - 1e-9) << start;
    EXPECT_LT(closest, radius + 0.1) << start;  // and it did get close: the cut is not too eager
  }
}

TEST(CommandShaping, KeepOutIgnoresLightHypothesesAndAllowsLeaving) {
  MotionLimits lim;
  HeadVelocity v;
  v.linear = {0.3, 0.0};
  // A light hypothesis right ahead does not stop the head.
  Mixture m = single({0.3, 0.0}, 0.01);
  m.push_back(single({-5.0, 0.0}, 0.99)[0]);
  EXPECT_NEAR(applyKeepOut(v, m, 0.5, 0.02, lim, 0.1).linear.x(), 0.3, 1e-12);
  // Inside the radius of a heavy one: moving away is kept, approaching is removed.
  const Mixture inside = single({0.2, 0.0});
  EXPECT_NEAR(applyKeepOut(v, inside, 0.5, 0.02, lim, 0.1).linear.x(), 0.0, 1e-12);
  v.linear = {-0.3, 0.1};
  EXPECT_NEAR((applyKeepOut(v, inside, 0.5, 0.02, lim, 0.1).linear - v.linear).norm(), 0.0, 1e-12);
}

TEST(CommandShaping, SplitKeepsTheHeadMotionAndTheNeckInItsLimits) {
  MotionLimits lim;
  const JointSpec neck;
  const double dt = 0.1;
  // Within every limit the split reproduces the head velocity exactly.
  HeadVelocity v;
  v.linear = {0.1, -0.2};
  v.yaw_rate = 0.5;
  for (double q : {-1.0, 0.0, 0.4}) {
    const HeadVelocity back = headVelocityOf(splitRotation(v, q, neck, lim, BaseKind::kHolonomic, dt), q);
    EXPECT_NEAR((back.linear - v.linear).norm(), 0.0, 1e-12);
    EXPECT_NEAR(back.yaw_rate, v.yaw_rate, 1e-12);
  }
  // A long constant turn within the base's capacity: the neck never leaves its range, its speed
  // stays in its limit, and the base ends up carrying the whole turn, the neck settling at
  // rate / centring gain.
  double q = 0.0;
  v.linear.setZero();
  v.yaw_rate = 0.7;
  BaseAndNeck cmd;
  for (int k = 0; k < 300; ++k) {
    cmd = splitRotation(v, q, neck, lim, BaseKind::kHolonomic, dt);
    EXPECT_LE(std::abs(cmd.neck_velocity), neck.max_speed + 1e-12);
    EXPECT_LE(std::abs(cmd.base_wz), lim.max_base_yaw_rate + 1e-12);
    q += cmd.neck_velocity * dt;
    EXPECT_GE(q, neck.min - 1e-12);
    EXPECT_LE(q, neck.max + 1e-12);
  }
  EXPECT_NEAR(cmd.base_wz, 0.7, 1e-3);
  EXPECT_NEAR(q, 0.7 / lim.neck_centering_gain, 1e-3);
  EXPECT_NEAR(cmd.base_wz + cmd.neck_velocity, 0.7, 1e-9);  // still the commanded head rate
  // Faster than the base can turn: the neck makes up the rest until it reaches its limit.
  v.yaw_rate = 1.0;
  for (int k = 0; k < 300; ++k) {
    cmd = splitRotation(v, q, neck, lim, BaseKind::kHolonomic, dt);
    q += cmd.neck_velocity * dt;
    EXPECT_LE(q, neck.max + 1e-12);
  }
  EXPECT_NEAR(cmd.base_wz, lim.max_base_yaw_rate, 1e-9);
  // A head rate beyond base + neck capacity at the joint limit: the neck stops at the limit.
  v.yaw_rate = 5.0;
  q = neck.max - 0.01;
  cmd = splitRotation(v, q, neck, lim, BaseKind::kHolonomic, dt);
  EXPECT_LE(q + cmd.neck_velocity * dt, neck.max + 1e-12);
}

// The controller: strategy selection, parameter validation, and each strategy's behaviour in a
// small kinematic loop (posterior fixed in the world, seen from the moving head).
#include <gtest/gtest.h>

#include <cmath>

#include "binloc/rt/angles.h"
#include "binloc/common/pose2.h"
#include "binloc/control/controller.h"
#include "binloc/control/predicted_variance.h"

using namespace binloc;

namespace {

Hypothesis hyp(const Eigen::Vector2d& mean, double weight, double sx = 0.3, double sy = 0.3) {
  Hypothesis h;
  h.weight = weight;
  h.gaussian.mean = mean;
  h.gaussian.cov << sx * sx, 0, 0, sy * sy;
  return h;
}

/// The default head's joint state: `neck_joint` at q.
JointArray neckAt(double q) {
  JointArray a;
  a.add("neck_joint", q);
  return a;
}

ControllerParams paramsFor(const std::string& strategy) {
  ControllerParams p;
  p.strategy = strategy;
  return p;
}

/// Head pose and neck angle driven by commands, with the posterior fixed in the world.
struct Loop {
  Pose2 base;       // world
  double neck = 0;  // rad
  Pose2 head() const { return base.compose(Pose2{0, 0, neck}); }
  Mixture seen(const Mixture& world) const {
    Mixture m = world;
    for (auto& h : m) {
      h.gaussian.mean = head().inverseTransform(h.gaussian.mean);
      const Eigen::Matrix2d r = head().rotation().transpose();
      h.gaussian.cov = r * h.gaussian.cov * r.transpose();
    }
    return m;
  }
  void apply(const MotionCommand& c, double dt) {
    base = base.compose(Pose2{c.base_vx * dt, c.base_vy * dt, c.base_wz * dt});
    neck += c.joints.velocity[0] * dt;
  }
};

}  // namespace

TEST(Controller, StrategiesByName) {
  for (const char* name : {"static", "rotation", "circular", "info_gradient", "info_horizon"}) {
    EXPECT_STREQ(strategyName(parseStrategy(name)), name);
    EXPECT_NO_THROW((Controller{paramsFor(name), ItdModel()}));
  }
  try {
    parseStrategy("info-gradient");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'info-gradient'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("info_horizon"), std::string::npos) << msg;
  }
  Controller c(paramsFor("rotation"), ItdModel());
  EXPECT_THROW(c.setStrategy("spin"), std::invalid_argument);
  EXPECT_EQ(c.strategy(), Strategy::kRotation);  // unchanged by the failed switch
  c.setStrategy("circular");
  EXPECT_EQ(c.strategy(), Strategy::kCircular);
  EXPECT_THROW((Controller{paramsFor("nope"), ItdModel()}), std::invalid_argument);
}

TEST(Controller, ValidateNamesTheBadParameters) {
  ControllerParams p;
  EXPECT_EQ(p.validate(), "");
  p.limits.max_linear_speed = -1;
  p.horizon_steps = 0;
  const std::string msg = p.validate();
  EXPECT_NE(msg.find("controller.limits.max_linear_speed must be > 0 m/s (got -1)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("controller.horizon_steps must be in [1, 50] (got 0)"), std::string::npos) << msg;
  try {
    Controller c(p, ItdModel());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), msg);
  }
  ControllerParams q;
  q.joints[0].min = 0.5;
  EXPECT_NE(q.validate().find("neck_joint.min=0.5"), std::string::npos) << q.validate();
}

TEST(Controller, OneJointHeadIsCommandedByName) {
  Controller c(paramsFor("rotation"), ItdModel());
  const MotionCommand cmd = c.step({}, neckAt(0.3));
  ASSERT_EQ(cmd.joints.count, 1u);
  EXPECT_STREQ(cmd.joints.nameOf(0), "neck_joint");
  EXPECT_GT(cmd.joints.velocity[0], 0.0);  // rotation turns the head with the neck first
  // The measured angle is the neck_joint's, found by name among other joints.
  JointArray others;
  others.add("wheel", 5.0);
  others.add("neck_joint", 0.3);
  Controller d(paramsFor("rotation"), ItdModel());
  const MotionCommand same = d.step({}, others);
  EXPECT_EQ(same.joints.velocity[0], cmd.joints.velocity[0]);
  EXPECT_EQ(same.base_wz, cmd.base_wz);
}

TEST(Controller, PanTiltHeadTurnsWithItsYawJointAndHoldsTheTilt) {
  // A pan-tilt head is a configuration: the tilt listed first, the pan (yaw) second, with
  // the default neck's limits. The pan gets exactly what the one-joint neck gets, the tilt is
  // held (velocity 0) wherever it is, and the base command is unchanged.
  const Mixture m = {hyp({1.5, 0.8}, 0.6), hyp({-1.4, 0.9}, 0.4)};
  for (const char* strategy : {"rotation", "circular", "info_gradient", "info_horizon"}) {
    ControllerParams pan_tilt = paramsFor(strategy);
    pan_tilt.joints = {JointSpec{"tilt", JointAxis::kPitch, -0.5, 0.5, 1.0},
                       JointSpec{"pan", JointAxis::kYaw, -2.0, 2.0, 1.0}};
    ASSERT_EQ(pan_tilt.validate(), "");
    Controller one(paramsFor(strategy), ItdModel()), two(pan_tilt, ItdModel());
    double q = 0.2;
    for (int k = 0; k < 5; ++k) {
      JointArray state;  // in another order than the configuration
      state.add("pan", q);
      state.add("tilt", 0.4);
      const MotionCommand a = one.step(m, neckAt(q)), b = two.step(m, state);
      ASSERT_EQ(b.joints.count, 2u);
      EXPECT_STREQ(b.joints.nameOf(0), "tilt");
      EXPECT_STREQ(b.joints.nameOf(1), "pan");
      EXPECT_EQ(b.joints.velocity[0], 0.0) << strategy;
      EXPECT_EQ(b.joints.velocity[1], a.joints.velocity[0]) << strategy;
      EXPECT_EQ(b.base_vx, a.base_vx) << strategy;
      EXPECT_EQ(b.base_vy, a.base_vy) << strategy;
      EXPECT_EQ(b.base_wz, a.base_wz) << strategy;
      q += b.joints.velocity[1] * 0.1;
    }
  }
}

TEST(Controller, StaticAndRotation) {
  const Mixture m = {hyp({2.0, 0.5}, 1.0)};
  Controller still(paramsFor("static"), ItdModel());
  const MotionCommand z = still.step(m, neckAt(0.0));
  EXPECT_EQ(z.base_vx, 0.0);
  EXPECT_EQ(z.base_wz + z.joints.velocity[0], 0.0);
  // Rotation: accelerates at the yaw-acceleration limit to the set rate, then holds it, even
  // before the filter has a posterior.
  ControllerParams p = paramsFor("rotation");
  Controller spin(p, ItdModel());
  Loop loop;
  double rate = 0.0;
  for (int k = 0; k < 50; ++k) {
    const MotionCommand c = spin.step({}, neckAt(loop.neck));
    const double head_rate = c.base_wz + c.joints.velocity[0];
    EXPECT_LE(head_rate - rate, p.limits.max_yaw_accel * p.period + 1e-12);
    rate = head_rate;
    loop.apply(c, p.period);
  }
  EXPECT_NEAR(rate, p.rotation_rate, 1e-12);
}

TEST(Controller, CircularKeepsRangeAndFacesTheEstimate) {
  ControllerParams p = paramsFor("circular");
  Controller c(p, ItdModel());
  const Mixture world = {hyp({2.0, 1.0}, 1.0, 0.2, 0.2)};
  Loop loop;
  const double r0 = world[0].gaussian.mean.norm();
  for (int k = 0; k < 300; ++k) loop.apply(c.step(loop.seen(world), neckAt(loop.neck)), p.period);
  const Eigen::Vector2d s = loop.seen(world)[0].gaussian.mean;
  EXPECT_NEAR(s.norm(), r0, 0.1 * r0);                           // circled, not approached
  EXPECT_LT(std::abs(std::atan2(s.y(), s.x())), deg2rad(10.0));  // facing the estimate
  EXPECT_GT((loop.head().translation()).norm(), 1.0);            // and actually went round
}

TEST(Controller, InfoGradientClimbsF) {
  ControllerParams p = paramsFor("info_gradient");
  Controller c(p, ItdModel());
  const Mixture m = {hyp({1.5, 1.0}, 0.7, 0.4, 0.2), hyp({-1.4, 1.1}, 0.3, 0.4, 0.2)};
  const MotionCommand cmd = c.step(m, neckAt(0.0));
  const ControlDiagnostics& d = c.diagnostics();
  // The commanded head motion has a positive first-order gain in F, and F rises along it.
  const Eigen::Vector3d u(d.commanded.linear.x() * p.period, d.commanded.linear.y() * p.period,
                          d.commanded.yaw_rate * p.period);
  EXPECT_GT(d.gradient.dot(u), 0.0);
  const UnscentedWeights w = UnscentedWeights::make(1, 0, 1);
  const PredictedItdVariance f(ItdModel(), momentMatch(m), p.itd_noise_std * p.itd_noise_std, w);
  EXPECT_GT(f.value(u), f.value(Eigen::Vector3d::Zero()));
  EXPECT_NEAR(d.predicted_itd_variance, f.value(Eigen::Vector3d::Zero()), 1e-18);
  EXPECT_TRUE(cmd.base_vx != 0.0 || cmd.base_vy != 0.0 || cmd.base_wz != 0.0 || cmd.joints.velocity[0] != 0.0);
  // No posterior yet: no motion.
  Controller fresh(p, ItdModel());
  const MotionCommand none = fresh.step({}, neckAt(0.0));
  EXPECT_EQ(none.base_vx, 0.0);
  EXPECT_EQ(none.joints.velocity[0], 0.0);
}

TEST(Controller, BeliefIsMomentMatchedOrMostProbable) {
  const Mixture m = {hyp({1.5, 1.0}, 0.3, 0.4, 0.2), hyp({-1.4, 1.1}, 0.7, 0.3, 0.2)};
  const UnscentedWeights w = UnscentedWeights::make(1, 0, 1);
  for (bool most_probable : {false, true}) {
    ControllerParams p = paramsFor("info_gradient");
    p.use_most_probable = most_probable;
    Controller c(p, ItdModel());
    c.step(m, neckAt(0.0));
    const Gaussian2 belief = most_probable ? m[1].gaussian : momentMatch(m);
    const PredictedItdVariance f(ItdModel(), belief, p.itd_noise_std * p.itd_noise_std, w);
    EXPECT_NEAR(c.diagnostics().predicted_itd_variance, f.value(Eigen::Vector3d::Zero()), 1e-20) << most_probable;
    EXPECT_NEAR((c.diagnostics().gradient - f.gradientAtZero()).norm(), 0.0, 1e-9 * f.gradientAtZero().norm());
  }
  EXPECT_NEAR((controlBelief(m, true).mean - m[1].gaussian.mean).norm(), 0.0, 1e-15);
}

TEST(Controller, InfoHorizonPrefersMotionsThatSeparateFrontAndBack) {
  // A front/back pair of equal weight: at rest their ITDs are identical forever, so the
  // expected final entropy keeps the ambiguity; a turn separates them. The plan the planner
  // picks must beat standing still by a clear margin, and involve turning or moving.
  ControllerParams p = paramsFor("info_horizon");
  Controller c(p, ItdModel());
  const Mixture m = {hyp({1.5, 1.0}, 0.5, 0.2, 0.2), hyp({-1.5, 1.0}, 0.5, 0.2, 0.2)};
  const MotionCommand cmd = c.step(m, neckAt(0.0));
  HorizonPlanner planner(ItdModel(), p);
  planner.plan(m, 0.0, HeadVelocity{});
  const double still = planner.cost({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  EXPECT_LT(c.diagnostics().horizon_cost, still - 0.5);
  EXPECT_LE(c.diagnostics().horizon_cost, planner.lastCost() + 1e-12);
  EXPECT_GT(c.diagnostics().horizon_evaluations, 50);
  EXPECT_TRUE(std::abs(cmd.base_wz + cmd.joints.velocity[0]) > 0.0 ||
              std::abs(cmd.base_vx) + std::abs(cmd.base_vy) > 0.0);
}

TEST(Controller, InfoHorizonPredictsUnderAccelerationLimits) {
  // Ahead, uncertain in range: a sideways translation reveals range. Starting from rest the head
  // needs 0.6 s to reach full speed, so the same plan is worth less than when already moving.
  ControllerParams p = paramsFor("info_horizon");
  const Mixture m = {hyp({2.0, 0.0}, 1.0, 0.6, 0.02)};
  const HorizonPlanner::Plan sideways = {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 1, 0)};
  HorizonPlanner from_rest(ItdModel(), p), moving(ItdModel(), p);
  from_rest.plan(m, 0.0, HeadVelocity{});
  HeadVelocity full;
  full.linear = {0.0, p.limits.max_linear_speed};
  moving.plan(m, 0.0, full);
  EXPECT_LT(moving.cost(sideways), from_rest.cost(sideways) - 0.1);
  const HorizonPlanner::Plan still = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  EXPECT_LT(from_rest.cost(sideways), from_rest.cost(still));  // but moving still pays off
}

TEST(Controller, InfoHorizonRespectsKeepOut) {
  // One hypothesis 0.6 m ahead: approaching would gain information, but no plan may enter the
  // keep-out radius, and in closed loop the head stays out.
  ControllerParams p = paramsFor("info_horizon");
  Controller c(p, ItdModel());
  const Mixture world = {hyp({0.8, 0.1}, 1.0, 0.1, 0.1)};
  Loop loop;
  double closest = 1e9;
  for (int k = 0; k < 100; ++k) {
    loop.apply(c.step(loop.seen(world), neckAt(loop.neck)), p.period);
    closest = std::min(closest, loop.seen(world)[0].gaussian.mean.norm());
  }
  EXPECT_GE(closest, p.keep_out_radius - 1e-9);
}

TEST(Controller, InfoStrategiesLowerAnEkfEntropyFasterThanStanding) {
  // A miniature of the closed loop with the ITD model as the sensor (EKF covariance updates of
  // a belief whose mean is the truth): both information strategies must end with a lower
  // entropy than `static` after 5 s.
  auto run = [](const std::string& strategy) {
    ControllerParams p = paramsFor(strategy);
    Controller c(p, ItdModel());
    const ItdModel model;
    Hypothesis belief = hyp({1.0, 0.7}, 1.0, 0.8, 0.3);  // world frame
    Loop loop;
    const double r = p.itd_noise_std * p.itd_noise_std;
    for (int k = 0; k < 50; ++k) {
      Mixture seen = loop.seen({belief});
      // Two EKF updates of the head-frame belief at the true position's gradient.
      for (int u = 0; u < 2; ++u) {
        using Dual = Eigen::AutoDiffScalar<Eigen::Vector2d>;
        const Eigen::Vector2d m = seen[0].gaussian.mean;
        const Eigen::Vector2d h = model.itd(Dual(m.x(), 2, 0), Dual(m.y(), 2, 1)).derivatives();
        Eigen::Matrix2d& P = seen[0].gaussian.cov;
        const Eigen::Vector2d ph = P * h;
        P -= ph * ph.transpose() / (h.dot(ph) + r);
      }
      const Eigen::Matrix2d rw = loop.head().rotation();
      belief.gaussian.cov = rw * seen[0].gaussian.cov * rw.transpose();
      loop.apply(c.step(loop.seen({belief}), neckAt(loop.neck)), p.period);
    }
    return entropy(belief.gaussian.cov);
  };
  const double still = run("static");
  EXPECT_LT(run("info_gradient"), still - 0.3);
  EXPECT_LT(run("info_horizon"), still - 0.3);
}

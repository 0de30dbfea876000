#include "binloc/sim/kinematics.h"

#include <algorithm>
#include <cmath>

namespace binloc {

JointDrives::JointDrives(const std::vector<JointSpec>& joints, const JointArray& initial, double time_constant_s)
    : joints_(joints), state_(jointArrayOf(joints)), time_constant_(time_constant_s) {
  for (std::size_t i = 0; i < state_.count; ++i) {
    const int k = initial.find(state_.nameOf(i));
    if (k >= 0) state_.position[i] = initial.position[k];
  }
}

void JointDrives::step(const JointArray& command, double dt) {
  const double blend = time_constant_ > 0.0 ? 1.0 - std::exp(-dt / time_constant_) : 1.0;
  for (std::size_t i = 0; i < state_.count; ++i) {
    const JointSpec& j = joints_[i];
    const int k = command.find(state_.nameOf(i));
    const double target = std::clamp(k >= 0 ? command.velocity[k] : 0.0, -j.max_speed, j.max_speed);
    double& angle = state_.position[i];
    double& velocity = state_.velocity[i];
    velocity += (target - velocity) * blend;
    angle += velocity * dt;
    if (angle > j.max || angle < j.min) {  // mechanical stop
      angle = std::clamp(angle, j.min, j.max);
      velocity = 0.0;
    }
  }
}

MobileBase::MobileBase(const Pose2& pose, const KinematicsSpec& spec, std::mt19937_64& rng)
    : pose_(pose), odometry_(pose), spec_(spec), rng_(rng) {}

void MobileBase::step(const MotionCommand& c, double dt) {
  auto executed = [&](double v) { return v * (1.0 + spec_.actuation_noise * normal_(rng_)); };
  const Pose2 motion =
      integrateTwist(executed(c.base_vx), spec_.differential ? 0.0 : executed(c.base_vy), executed(c.base_wz), dt);
  pose_ = pose_.compose(motion);
  // Odometry: the true increment with a random-walk error growing with the path length.
  const double travelled = std::hypot(motion.x, motion.y), turned = std::abs(motion.yaw);
  const double st = spec_.odometry_translation_std * std::sqrt(travelled);
  const double sr = spec_.odometry_rotation_std * std::sqrt(turned);
  const Pose2 measured{motion.x + st * normal_(rng_), motion.y + st * normal_(rng_), motion.yaw + sr * normal_(rng_)};
  odometry_ = odometry_.compose(measured);
}

}  // namespace binloc

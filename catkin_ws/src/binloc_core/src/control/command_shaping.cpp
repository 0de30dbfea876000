#include "binloc/control/command_shaping.h"

#include <algorithm>
#include <cmath>

namespace binloc {
namespace {

Eigen::Vector2d rotate(double angle, const Eigen::Vector2d& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// The base's x axis seen from the head: R(-q) (1, 0).
Eigen::Vector2d baseForwardInHead(double neck_angle) { return {std::cos(neck_angle), -std::sin(neck_angle)}; }

double clampSym(double v, double limit) { return std::clamp(v, -limit, limit); }

}  // namespace

HeadVelocity projectFeasible(const HeadVelocity& v, BaseKind base, double neck_angle) {
  if (base == BaseKind::kHolonomic) return v;
  const Eigen::Vector2d e = baseForwardInHead(neck_angle);
  HeadVelocity out = v;
  out.linear = e.dot(v.linear) * e;
  return out;
}

HeadVelocity ascentVelocity(const Eigen::Vector3d& gradient, const MotionLimits& limits, BaseKind base,
                            double neck_angle) {
  // In scaled coordinates w = (vx / vmax, vy / vmax, wz / wmax) the limit set is the unit ball
  // and the gradient is D g with D = diag(vmax, vmax, wmax): the best w is D g / |D g|.
  HeadVelocity g;
  g.linear = gradient.head<2>();
  g.yaw_rate = gradient.z();
  g = projectFeasible(g, base, neck_angle);  // the gradient restricted to feasible motions
  const Eigen::Vector3d scaled(limits.max_linear_speed * g.linear.x(), limits.max_linear_speed * g.linear.y(),
                               limits.max_yaw_rate * g.yaw_rate);
  const double n = scaled.norm();
  HeadVelocity v;
  if (!(n > 0.0) || !std::isfinite(n)) return v;
  v.linear = limits.max_linear_speed * scaled.head<2>() / n;
  v.yaw_rate = limits.max_yaw_rate * scaled.z() / n;
  return v;
}

HeadVelocity limitVelocity(const HeadVelocity& desired, const HeadVelocity& previous, const MotionLimits& limits,
                           double dt) {
  HeadVelocity v = desired;
  const double speed = v.linear.norm();
  if (speed > limits.max_linear_speed) v.linear *= limits.max_linear_speed / speed;
  v.yaw_rate = clampSym(v.yaw_rate, limits.max_yaw_rate);
  const Eigen::Vector2d dv = v.linear - previous.linear;
  const double max_dv = limits.max_linear_accel * dt;
  if (dv.norm() > max_dv) v.linear = previous.linear + dv * (max_dv / dv.norm());
  v.yaw_rate = previous.yaw_rate + clampSym(v.yaw_rate - previous.yaw_rate, limits.max_yaw_accel * dt);
  return v;
}

HeadVelocity applyKeepOut(const HeadVelocity& v, const Mixture& hypotheses, double radius, double min_weight,
                          const MotionLimits& limits, double dt) {
  double total = 0.0;
  for (const auto& h : hypotheses) total += h.weight;
  if (!(total > 0.0)) return v;
  HeadVelocity out = v;
  // Each constraint removes only approach speed; two sweeps settle the rare case where fixing
  // one hypothesis makes the head approach another.
  for (int sweep = 0; sweep < 2; ++sweep) {
    for (const auto& h : hypotheses) {
      if (h.weight < min_weight * total) continue;
      const double d = h.gaussian.mean.norm();
      if (!(d > 1e-9)) continue;
      const Eigen::Vector2d towards = h.gaussian.mean / d;
      const double margin = std::max(0.0, d - radius);
      // Fastest approach that can still stop at the radius: braking curve, and not passing it
      // within one period.
      const double allowed = std::min(std::sqrt(2.0 * limits.max_linear_accel * margin), margin / dt);
      const double approach = out.linear.dot(towards);
      if (approach > allowed) out.linear -= (approach - allowed) * towards;
    }
  }
  return out;
}

BaseAndNeck splitRotation(const HeadVelocity& v, double neck_angle, const JointSpec& joint, const MotionLimits& limits,
                          BaseKind base, double dt) {
  BaseAndNeck cmd;
  double neck = v.yaw_rate - limits.neck_centering_gain * neck_angle;
  neck = clampSym(neck, joint.max_speed);
  neck = std::clamp(neck, (joint.min - neck_angle) / dt, (joint.max - neck_angle) / dt);
  cmd.neck_velocity = neck;
  cmd.base_wz = clampSym(v.yaw_rate - neck, limits.max_base_yaw_rate);
  const Eigen::Vector2d linear = rotate(neck_angle, v.linear);  // head frame -> base_link
  cmd.base_vx = linear.x();
  cmd.base_vy = base == BaseKind::kHolonomic ? linear.y() : 0.0;
  return cmd;
}

HeadVelocity headVelocityOf(const BaseAndNeck& command, double neck_angle) {
  HeadVelocity v;
  v.linear = rotate(-neck_angle, Eigen::Vector2d(command.base_vx, command.base_vy));
  v.yaw_rate = command.base_wz + command.neck_velocity;
  return v;
}

}  // namespace binloc

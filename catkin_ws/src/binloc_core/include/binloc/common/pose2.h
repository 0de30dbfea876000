#pragma once
// Planar rigid motions (SE(2)). A Pose2 maps coordinates of a child frame into its parent:
// p_parent = R(yaw) p_child + t.
#include <Eigen/Core>
#include <cmath>

#include "binloc/rt/angles.h"

namespace binloc {

struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;

  static Pose2 identity() { return {}; }

  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Matrix2d rotation() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    return r;
  }
  /// Maps a point from this pose's frame into the parent frame.
  Eigen::Vector2d transform(const Eigen::Vector2d& p_child) const { return rotation() * p_child + translation(); }
  /// Maps a point from the parent frame into this pose's frame.
  Eigen::Vector2d inverseTransform(const Eigen::Vector2d& p_parent) const {
    return rotation().transpose() * (p_parent - translation());
  }
  /// this * other: pose of other's frame in this pose's parent.
  Pose2 compose(const Pose2& other) const {
    const Eigen::Vector2d t = transform(other.translation());
    return {t.x(), t.y(), wrapAngle(yaw + other.yaw)};
  }
  Pose2 inverse() const {
    const Eigen::Vector2d t = -(rotation().transpose() * translation());
    return {t.x(), t.y(), wrapAngle(-yaw)};
  }
  /// The motion from `from` to `to` expressed in `from`'s frame: from^-1 * to.
  /// This is the head displacement (dx, dy, dphi) the filter's prediction uses.
  static Pose2 between(const Pose2& from, const Pose2& to) { return from.inverse().compose(to); }
};

/// The pose a fraction u in [0, 1] of the way from `a` to `b`: x, y linear, the yaw along the
/// shorter turn (less than half a turn between the two is assumed), wrapped to (-pi, pi].
/// The one pose interpolation of binloc: the component's pose history and the replay's
/// trajectory both use it, so the robot and the replay see the same pose between samples.
inline Pose2 interpolatePose(const Pose2& a, const Pose2& b, double u) {
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), wrapAngle(a.yaw + u * angleDiff(b.yaw, a.yaw))};
}

/// The motion of a body that holds the twist (vx, vy, wz), given in its own frame, for dt:
/// the exact SE(2) exponential (an arc, not a straight step), so integrating a constant twist
/// in many small steps or in one gives the same pose.
inline Pose2 integrateTwist(double vx, double vy, double wz, double dt) {
  const double th = wz * dt;
  double a, b;  // sin(th)/th and (1 - cos(th))/th, with their limits at th -> 0
  if (std::abs(th) < 1e-9) {
    a = 1.0 - th * th / 6.0;
    b = th / 2.0;
  } else {
    a = std::sin(th) / th;
    b = (1.0 - std::cos(th)) / th;
  }
  return {(a * vx - b * vy) * dt, (b * vx + a * vy) * dt, wrapAngle(th)};
}

/// Moves a point fixed in the world into the new head frame after the head moved by `motion`
/// (expressed in the previous head frame): s' = R(-dphi) (s - (dx, dy)).
inline Eigen::Vector2d applyHeadMotion(const Pose2& motion, const Eigen::Vector2d& s) {
  return motion.inverseTransform(s);
}

}  // namespace binloc

#pragma once
// From a desired head motion to safe actuator commands (design.md section 3): velocity and
// acceleration limits, the keep-out radius around the hypotheses, and the split of the head's
// rotation between the neck joint and the base. All functions are allocation-free.
// "The neck" here is the head's yaw joint (joints.h): its axis is vertical through the origins of
// base_link and head, so the head's translation in its frame is R(-q) times the base's, and head
// yaw rate = base yaw rate + q_dot. Other joints do not move the head in the plane.
#include <Eigen/Core>

#include "binloc/common/gaussian_mixture.h"
#include "binloc/common/joints.h"
#include "binloc/control/controller_params.h"

namespace binloc {

/// Velocity of the head in its own frame.
struct HeadVelocity {
  Eigen::Vector2d linear = Eigen::Vector2d::Zero();  ///< m/s
  double yaw_rate = 0.0;                             ///< rad/s
};

/// The split of a head velocity: base twist (base_link frame) and the yaw joint's velocity.
struct BaseAndNeck {
  double base_vx = 0.0, base_vy = 0.0, base_wz = 0.0;  ///< m/s, m/s, rad/s
  double neck_velocity = 0.0;                          ///< rad/s, the yaw joint
};

/// What the controller sends: base twist (base_link frame, cmd_vel) and a velocity command for
/// every joint of the head (`joints.velocity`, rad/s; `joints.position` unused).
struct MotionCommand {
  double base_vx = 0.0, base_vy = 0.0, base_wz = 0.0;  ///< m/s, m/s, rad/s
  JointArray joints;
};

/// Steepest ascent of a function with gradient `gradient` (w.r.t. (T_x, T_y, phi)) under the
/// velocity limits: the direction maximising gradient . v over the ellipsoid
/// (|v| / max_linear_speed)^2 + (yaw_rate / max_yaw_rate)^2 <= 1, at full speed. Translation
/// is restricted to the base's x axis for a differential base (neck angle `neck_angle`).
/// A zero gradient gives zero velocity.
HeadVelocity ascentVelocity(const Eigen::Vector3d& gradient, const MotionLimits& limits, BaseKind base,
                            double neck_angle);

/// Removes the translation a differential base cannot make (keeps the component along the
/// base's x axis seen from the head); identity for a holonomic base.
HeadVelocity projectFeasible(const HeadVelocity& v, BaseKind base, double neck_angle);

/// Clamps |linear| and |yaw_rate| to the speed limits, then the change from `previous` to the
/// acceleration limits over dt.
HeadVelocity limitVelocity(const HeadVelocity& desired, const HeadVelocity& previous, const MotionLimits& limits,
                           double dt);

/// Keep-out: for every hypothesis with weight >= min_weight (of the normalised weights), the
/// speed towards its mean is cut to what still lets the head stop, braking at max_linear_accel,
/// before `radius`; inside the radius only moving away is left. Rotation is unchanged (it keeps
/// distances).
HeadVelocity applyKeepOut(const HeadVelocity& v, const Mixture& hypotheses, double radius, double min_weight,
                          const MotionLimits& limits, double dt);

/// Splits the head velocity into neck and base commands: the neck (joint `neck`) takes the yaw
/// rate (minus a re-centring term the base makes up), within its speed limit and without passing
/// its joint limits in the next period; the base takes the remaining yaw (clamped to its limit)
/// and the translation rotated into base_link.
BaseAndNeck splitRotation(const HeadVelocity& v, double neck_angle, const JointSpec& neck, const MotionLimits& limits,
                          BaseKind base, double dt);

/// The head velocity that a command produces (inverse of splitRotation's kinematics).
HeadVelocity headVelocityOf(const BaseAndNeck& command, double neck_angle);

}  // namespace binloc

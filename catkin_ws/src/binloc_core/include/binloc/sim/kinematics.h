#pragma once
// Simulated actuators: the head's joints (each a velocity-controlled drive with a first-order
// response, speed and position limits) and the mobile base (holonomic or differential, executing its
// twist with a relative velocity error), plus the odometry that the filter is given, which
// drifts from the truth as a random walk in the distance travelled and the angle turned.
#include <random>
#include <vector>

#include "binloc/common/joints.h"

#include "binloc/common/pose2.h"
#include "binloc/control/command_shaping.h"
#include "binloc/sim/scenario.h"

namespace binloc {

class JointDrives {
 public:
  /// One drive per joint of `joints`, starting at `initial`'s positions (by name; absent: 0).
  JointDrives(const std::vector<JointSpec>& joints, const JointArray& initial, double time_constant_s);
  /// Each drive tracks its joint's velocity command in `command` (by name; absent: 0) over dt,
  /// capped at its speed limit; it stops at its joint limits.
  void step(const JointArray& command, double dt);
  /// Positions and velocities in the order of `joints`.
  const JointArray& state() const { return state_; }

 private:
  std::vector<JointSpec> joints_;
  JointArray state_;
  double time_constant_;
};

class MobileBase {
 public:
  MobileBase(const Pose2& pose, const KinematicsSpec& spec, std::mt19937_64& rng);
  /// Executes the twist (base frame) over dt: a differential base ignores vy; the executed
  /// speeds differ from the commanded ones by the actuation noise (drawn per call).
  void step(const MotionCommand& command, double dt);
  const Pose2& pose() const { return pose_; }          ///< truth, world
  const Pose2& odometry() const { return odometry_; }  ///< what the robot believes, odom frame

 private:
  Pose2 pose_, odometry_;
  KinematicsSpec spec_;
  std::mt19937_64& rng_;
  std::normal_distribution<double> normal_;
};

}  // namespace binloc

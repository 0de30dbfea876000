#pragma once
// The head's joints as data (ros_control's idea, sensor_msgs/JointState's layout): a joint
// state or command is a list of named joints, and the head's kinematics is a list of joints
// with their axes and limits, so that a pan-tilt head is a configuration, not a rewrite.
// One yaw joint, `neck_joint`, is the default head. In the plane only yaw joints move the head:
// pitch and roll axes pass through the head centre, so they leave its planar pose unchanged.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "binloc/common/pose2.h"

namespace binloc {

constexpr std::size_t kMaxJoints = 4;
constexpr std::size_t kJointNameSize = 32;  ///< bytes, with the terminating NUL

/// Named joints, each with a position (rad) and a velocity (rad/s): a joint state, or a joint
/// command (then `velocity` is the command). Fixed capacity and trivially copyable, so it goes
/// through the component's ports and hand-offs without allocating.
struct JointArray {
  std::size_t count = 0;
  std::array<std::array<char, kJointNameSize>, kMaxJoints> name{};
  std::array<double, kMaxJoints> position{}, velocity{};

  /// Index of the joint called `joint`, or -1 when absent.
  int find(const char* joint) const;
  /// Appends a joint; false (nothing changes) when the array is full or the name is empty,
  /// longer than kJointNameSize - 1 or already there.
  bool add(const char* joint, double position = 0.0, double velocity = 0.0);
  const char* nameOf(std::size_t i) const { return name[i].data(); }
};

/// Rotation axis of a joint, in its parent link: z (yaw), y (pitch), x (roll).
enum class JointAxis { kYaw, kPitch, kRoll };
/// "yaw", "pitch", "roll"; throws std::invalid_argument naming the valid ones otherwise.
JointAxis parseJointAxis(const std::string& name);
const char* jointAxisName(JointAxis axis);

/// One joint of the head's chain, base side first.
struct JointSpec {
  std::string name = "neck_joint";
  JointAxis axis = JointAxis::kYaw;
  double min = -2.0, max = 2.0;  ///< rad, joint limits
  double max_speed = 1.0;        ///< rad/s
};

/// Empty when `joints` is a head the controller can turn, else one line naming every problem:
/// 1 to kMaxJoints joints with unique names of 1 to kJointNameSize - 1 characters, min < max,
/// max_speed > 0, and exactly one yaw joint, with min < 0 < max (the controller turns the head
/// with it and re-centres it at 0).
std::string validateJoints(const std::vector<JointSpec>& joints);
/// Index of the (validated) chain's yaw joint.
std::size_t yawJoint(const std::vector<JointSpec>& joints);
/// The joints' names in chain order, positions and velocities 0 (a command's or a state's
/// template). The chain must be valid.
JointArray jointArrayOf(const std::vector<JointSpec>& joints);

/// The head's planar pose in the frame of `mount` (the neck axis on the base) from the joint
/// chain: the mount turned by every yaw joint's position in `state` (a joint absent from
/// `state` is at 0: not measured yet).
Pose2 headFromJoints(const Pose2& mount, const std::vector<JointSpec>& joints, const JointArray& state);

}  // namespace binloc

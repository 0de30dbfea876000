#include "binloc/common/joints.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

namespace binloc {

int JointArray::find(const char* joint) const {
  for (std::size_t i = 0; i < count; ++i)
    if (std::strncmp(name[i].data(), joint, kJointNameSize) == 0) return static_cast<int>(i);
  return -1;
}

bool JointArray::add(const char* joint, double p, double v) {
  const std::size_t length = strnlen(joint, kJointNameSize);
  if (count == kMaxJoints || length == 0 || length == kJointNameSize || find(joint) >= 0) return false;
  std::memcpy(name[count].data(), joint, length + 1);
  position[count] = p;
  velocity[count] = v;
  ++count;
  return true;
}

JointAxis parseJointAxis(const std::string& name) {
  for (JointAxis a : {JointAxis::kYaw, JointAxis::kPitch, JointAxis::kRoll})
    if (name == jointAxisName(a)) return a;
  throw std::invalid_argument("unknown joint axis '" + name + "' (yaw, pitch or roll)");
}

const char* jointAxisName(JointAxis axis) {
  switch (axis) {
    case JointAxis::kYaw:
      return "yaw";
    case JointAxis::kPitch:
      return "pitch";
    case JointAxis::kRoll:
      return "roll";
  }
  return "?";
}

std::string validateJoints(const std::vector<JointSpec>& joints) {
  std::ostringstream bad;
  if (joints.empty() || joints.size() > kMaxJoints)
    bad << " " << joints.size() << " joints (need 1 to " << kMaxJoints << ")";
  JointArray names;
  int yaw = 0;
  for (const JointSpec& j : joints) {
    if (j.name.empty() || j.name.size() >= kJointNameSize || !names.add(j.name.c_str()))
      bad << " joint name '" << j.name << "' (need unique names of 1 to " << kJointNameSize - 1 << " characters)";
    if (!(j.min < j.max))
      bad << " " << j.name << ".min=" << j.min << " " << j.name << ".max=" << j.max << " (need min < max)";
    if (!(j.max_speed > 0.0)) bad << " " << j.name << ".max_speed=" << j.max_speed << " (need > 0)";
    if (j.axis != JointAxis::kYaw) continue;
    ++yaw;
    if (!(j.min < 0.0 && j.max > 0.0))
      bad << " " << j.name << ".min=" << j.min << " " << j.name << ".max=" << j.max
          << " (the yaw joint needs min < 0 < max)";
  }
  if (yaw != 1) bad << " " << yaw << " yaw joints (need exactly one: the controller turns the head with it)";
  const std::string s = bad.str();
  return s.empty() ? s : "joints:" + s;
}

std::size_t yawJoint(const std::vector<JointSpec>& joints) {
  std::size_t i = 0;
  while (i < joints.size() && joints[i].axis != JointAxis::kYaw) ++i;
  return i;
}

JointArray jointArrayOf(const std::vector<JointSpec>& joints) {
  JointArray a;
  for (const JointSpec& j : joints) a.add(j.name.c_str());
  return a;
}

Pose2 headFromJoints(const Pose2& mount, const std::vector<JointSpec>& joints, const JointArray& state) {
  Pose2 head = mount;
  for (const JointSpec& j : joints) {
    const int i = state.find(j.name.c_str());
    if (j.axis == JointAxis::kYaw && i >= 0) head = head.compose(Pose2{0.0, 0.0, state.position[i]});
  }
  return head;
}

}  // namespace binloc

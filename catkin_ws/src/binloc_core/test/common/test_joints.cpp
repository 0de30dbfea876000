// Joints as data: the fixed-capacity joint array (lookup by name, refusals), the joint chain's
// validation, and the head pose from the chain (only yaw joints move it in the plane).
#include <gtest/gtest.h>

#include <string>

#include "binloc/common/joints.h"

using namespace binloc;

TEST(JointArray, FindsJointsByName) {
  JointArray a;
  EXPECT_EQ(a.find("neck_joint"), -1);
  ASSERT_TRUE(a.add("tilt", 0.1, -0.2));
  ASSERT_TRUE(a.add("pan", 0.3, 0.4));
  EXPECT_EQ(a.count, 2u);
  EXPECT_EQ(a.find("pan"), 1);
  EXPECT_EQ(a.find("tilt"), 0);
  EXPECT_EQ(a.find("pa"), -1);  // whole names only
  EXPECT_EQ(a.position[a.find("pan")], 0.3);
  EXPECT_EQ(a.velocity[a.find("pan")], 0.4);
  EXPECT_STREQ(a.nameOf(0), "tilt");
}

TEST(JointArray, RefusesBeyondItsCapacityAndBadNames) {
  JointArray a;
  for (std::size_t i = 0; i < kMaxJoints; ++i) ASSERT_TRUE(a.add(("j" + std::to_string(i)).c_str(), double(i)));
  const JointArray full = a;
  EXPECT_FALSE(a.add("one_more"));
  EXPECT_EQ(a.count, kMaxJoints);
  EXPECT_EQ(a.find("one_more"), -1);
  EXPECT_EQ(a.position, full.position);  // unchanged by the refusal

  JointArray b;
  EXPECT_FALSE(b.add(""));
  EXPECT_FALSE(b.add(std::string(kJointNameSize, 'x').c_str()));           // no room for the NUL
  EXPECT_TRUE(b.add(std::string(kJointNameSize - 1, 'x').c_str()));        // the longest name
  EXPECT_FALSE(b.add(std::string(kJointNameSize - 1, 'x').c_str(), 1.0));  // already there
  EXPECT_EQ(b.count, 1u);
  EXPECT_EQ(b.position[0], 0.0);
}

TEST(JointChain, DefaultIsOneYawJointCalledNeckJoint) {
  const std::vector<JointSpec> chain{JointSpec{}};
  EXPECT_EQ(validateJoints(chain), "");
  EXPECT_EQ(yawJoint(chain), 0u);
  const JointArray a = jointArrayOf(chain);
  EXPECT_EQ(a.count, 1u);
  EXPECT_STREQ(a.nameOf(0), "neck_joint");
}

TEST(JointChain, ValidationNamesEveryProblem) {
  std::vector<JointSpec> chain{JointSpec{}, JointSpec{}};
  std::string msg = validateJoints(chain);
  EXPECT_NE(msg.find("joint name 'neck_joint'"), std::string::npos) << msg;  // the duplicate
  EXPECT_NE(msg.find("2 yaw joints"), std::string::npos) << msg;
  chain[1].name = "tilt";
  chain[1].axis = JointAxis::kPitch;
  chain[1].min = 0.5;
  chain[1].max = 0.2;
  chain[1].max_speed = 0.0;
  msg = validateJoints(chain);
  EXPECT_NE(msg.find("tilt.min=0.5 tilt.max=0.2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tilt.max_speed=0"), std::string::npos) << msg;
  chain[1] = JointSpec{"tilt", JointAxis::kPitch, 0.0, 0.5, 1.0};  // a pitch joint may be one-sided
  EXPECT_EQ(validateJoints(chain), "");
  chain[0].min = 0.1;  // the yaw joint may not
  EXPECT_NE(validateJoints(chain).find("the yaw joint needs min < 0 < max"), std::string::npos);
  EXPECT_NE(validateJoints({}).find("0 joints"), std::string::npos);
  EXPECT_NE(validateJoints(std::vector<JointSpec>(kMaxJoints + 1)).find("5 joints"), std::string::npos);
  EXPECT_EQ(parseJointAxis("pitch"), JointAxis::kPitch);
  EXPECT_THROW(parseJointAxis("z"), std::invalid_argument);
}

TEST(JointChain, OnlyTheYawJointTurnsTheHeadInThePlane) {
  const std::vector<JointSpec> pan_tilt{{"tilt", JointAxis::kPitch, -0.5, 0.5, 1.0},
                                        {"pan", JointAxis::kYaw, -2, 2, 1}};
  EXPECT_EQ(yawJoint(pan_tilt), 1u);
  JointArray state;
  state.add("pan", 0.7);
  state.add("tilt", 0.4);
  const Pose2 mount{0.1, -0.2, 0.3};
  const Pose2 head = headFromJoints(mount, pan_tilt, state);
  const Pose2 expected = mount.compose(Pose2{0.0, 0.0, 0.7});
  EXPECT_DOUBLE_EQ(head.x, expected.x);
  EXPECT_DOUBLE_EQ(head.y, expected.y);
  EXPECT_DOUBLE_EQ(head.yaw, expected.yaw);
  // A joint not measured yet is at 0: the head faces the mount.
  const Pose2 unmeasured = headFromJoints(mount, pan_tilt, JointArray{});
  EXPECT_EQ(unmeasured.yaw, mount.yaw);
  EXPECT_EQ(unmeasured.x, mount.x);
}

// CanNeckNodelet's parameters: today's single-joint parameters still give the one neck joint,
// a ~joints list gives one drive per joint with the top-level values as defaults, and every
// refusal names the parameter (and the joint) and the remedy.
#include <gtest/gtest.h>

#include "can_neck_params.h"

using binloc_drivers::CanNeckParams;
using binloc_drivers::parseCanNeckParams;
using XmlRpc::XmlRpcValue;

namespace {
XmlRpcValue joint(const std::string& name, int node_id) {
  XmlRpcValue j;
  j["name"] = name;
  j["node_id"] = node_id;
  return j;
}
XmlRpcValue list(std::initializer_list<XmlRpcValue> entries) {
  XmlRpcValue l;
  l.setSize(static_cast<int>(entries.size()));
  int i = 0;
  for (const XmlRpcValue& e : entries) l[i++] = e;
  return l;
}
}  // namespace

TEST(CanNeckParams, NoParametersGiveTheOneNeckJointAtNode1) {
  CanNeckParams p;
  ASSERT_EQ(parseCanNeckParams(XmlRpcValue(), &p), "");
  ASSERT_EQ(p.joints.size(), 1u);
  EXPECT_EQ(p.joints[0].name, "neck_joint");
  EXPECT_EQ(p.joints[0].drive.node_id, 1);
  EXPECT_EQ(p.joints[0].parent_frame, "neck_link");
  EXPECT_EQ(p.joints[0].child_frame, "head");
  EXPECT_EQ(p.network.bus_url, "sim:/tmp/binloc_can.sock");
}

TEST(CanNeckParams, TodaysSingleJointParametersAreStillRead) {
  XmlRpcValue v;
  v["bus_url"] = "sim:/tmp/x.sock";
  v["node_id"] = 7;
  v["sync_period"] = 0.005;
  v["velocity_max"] = 1;  // an integer where a number is expected
  v["mode"] = "position";
  v["joint_name"] = "pan";
  v["retry_period"] = 0.5;
  CanNeckParams p;
  ASSERT_EQ(parseCanNeckParams(v, &p), "");
  ASSERT_EQ(p.joints.size(), 1u);
  EXPECT_EQ(p.joints[0].name, "pan");
  EXPECT_EQ(p.joints[0].drive.node_id, 7);
  EXPECT_EQ(p.joints[0].drive.limits.velocity_max, 1.0);
  EXPECT_TRUE(p.joints[0].drive.start_in_position_mode);
  EXPECT_EQ(p.joints[0].drive.retry_period_s, 0.5);
  EXPECT_EQ(p.network.reconnect_period_s, 0.5);  // one retry period for the bus and the drives
  EXPECT_EQ(p.network.sync_period_s, 0.005);
  EXPECT_EQ(p.network.bus_url, "sim:/tmp/x.sock");
}

TEST(CanNeckParams, AJointListGivesOneDrivePerJointOverTheTopLevelDefaults) {
  XmlRpcValue v;
  v["velocity_max"] = 1.5;
  XmlRpcValue tilt = joint("tilt", 2);
  tilt["velocity_max"] = 0.5;
  tilt["position_min"] = -0.4;
  tilt["child_frame"] = "head";
  tilt["axis"] = list({XmlRpcValue(0), XmlRpcValue(2.0), XmlRpcValue(0)});
  XmlRpcValue pan = joint("pan", 1);
  pan["child_frame"] = "neck_tilt_link";
  v["joints"] = list({pan, tilt});
  CanNeckParams p;
  ASSERT_EQ(parseCanNeckParams(v, &p), "");
  ASSERT_EQ(p.joints.size(), 2u);
  EXPECT_EQ(p.joints[0].name, "pan");
  EXPECT_EQ(p.joints[0].drive.node_id, 1);
  EXPECT_EQ(p.joints[0].drive.limits.velocity_max, 1.5);  // the top-level default
  EXPECT_EQ(p.joints[0].parent_frame, "neck_link");
  EXPECT_EQ(p.joints[0].child_frame, "neck_tilt_link");
  EXPECT_EQ(p.joints[1].name, "tilt");
  EXPECT_EQ(p.joints[1].drive.node_id, 2);
  EXPECT_EQ(p.joints[1].drive.limits.velocity_max, 0.5);  // its own
  EXPECT_EQ(p.joints[1].drive.limits.position_min, -0.4);
  EXPECT_EQ(p.joints[1].drive.limits.position_max, 2.6);
  EXPECT_EQ(p.joints[1].parent_frame, "neck_tilt_link");  // a chain: the previous joint's child
  EXPECT_EQ(p.joints[1].child_frame, "head");
  EXPECT_EQ(p.joints[1].axis[0], 0.0);
  EXPECT_EQ(p.joints[1].axis[1], 1.0);  // normalised
  EXPECT_EQ(p.joints[1].axis[2], 0.0);
}

TEST(CanNeckParams, RefusalsNameTheJointTheParameterAndTheRemedy) {
  struct Case {
    std::function<void(XmlRpcValue&)> spoil;
    std::string expected;
  };
  const Case cases[] = {
      {[](XmlRpcValue& v) {
         v["joints"] = list({joint("pan", 1), joint("tilt", 1)});
       },
       "joints[1] (tilt): node_id 1 is already joint pan's: give every joint its own node_id"},
      {[](XmlRpcValue& v) {
         v["joints"] = list({joint("pan", 1), joint("pan", 2)});
       },
       "joints[1] (pan): name used twice: give every joint its own name"},
      {[](XmlRpcValue& v) {
         XmlRpcValue j = joint("tilt", 2);
         j["velocity_mx"] = 1.0;
         v["joints"] = list({j});
       },
       "joints[0] (tilt): unknown parameter 'velocity_mx' (a typo?)"},
      {[](XmlRpcValue& v) {
         XmlRpcValue j = joint("tilt", 2);
         j["position_min"] = 3.0;
         v["joints"] = list({j});
       },
       "joints[0] (tilt): position_min must be below position_max"},
      {[](XmlRpcValue& v) { v["joints"] = list({joint("", 2)}); },
       "joints[0]: name is missing: give every joint its name (as in joint_states)"},
      {[](XmlRpcValue& v) { v["joints"] = list({joint("pan", 200)}); }, "joints[0] (pan): node_id must be 1..127"},
      {[](XmlRpcValue& v) { v["node_id"] = 0; }, "node_id must be 1..127"},
      {[](XmlRpcValue& v) { v["node_id"] = "one"; }, "node_id must be an integer"},
      {[](XmlRpcValue& v) { v["mode"] = "torque"; }, "mode must be velocity or position"},
      {[](XmlRpcValue& v) { v["sync_period"] = 1.0; }, "sync_period must be in [0.001, 0.1] s"},
      {[](XmlRpcValue& v) { v["joints"] = XmlRpcValue("pan"); }, "joints must be a non-empty list"},
  };
  for (const Case& k : cases) {
    XmlRpcValue v;
    v["bus_url"] = "sim:/tmp/x.sock";
    k.spoil(v);
    CanNeckParams p;
    const std::string why = parseCanNeckParams(v, &p);
    EXPECT_EQ(why.rfind(k.expected, 0), 0u) << "got: " << why << "\nexpected: " << k.expected;
  }
}

TEST(CanNeckParams, TheAutomaticRecoveryAfterAHeartbeatLossIsOnByDefaultAndTurnsOffPerJoint) {
  CanNeckParams p;
  ASSERT_EQ(parseCanNeckParams(XmlRpcValue(), &p), "");
  EXPECT_TRUE(p.joints[0].drive.resume_after_heartbeat_loss);
  XmlRpcValue v;
  v["resume_after_heartbeat_loss"] = false;
  XmlRpcValue tilt = joint("tilt", 2);
  tilt["resume_after_heartbeat_loss"] = true;
  v["joints"] = list({joint("pan", 1), tilt});
  ASSERT_EQ(parseCanNeckParams(v, &p), "");
  EXPECT_FALSE(p.joints[0].drive.resume_after_heartbeat_loss);  // the top level's
  EXPECT_TRUE(p.joints[1].drive.resume_after_heartbeat_loss);   // its own
  XmlRpcValue wrong;
  wrong["resume_after_heartbeat_loss"] = 0;
  EXPECT_NE(parseCanNeckParams(wrong, &p).find("resume_after_heartbeat_loss"), std::string::npos);
}

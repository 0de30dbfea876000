// The parameters of CanNeckNodelet: one CAN bus (CanopenNetworkConfig) and a list of joints,
// each a named CiA 402 drive with its own node id and drive settings, plus the tf it drives.
//
//   ~joints: [{name: pan, node_id: 1}, {name: tilt, node_id: 2, position_min: -0.5, ...}]
//
// Every drive parameter may be given at the top level (today's single-joint parameters) and is
// then the default of every joint; a joint's own entry overrides it. Without ~joints there is
// one joint, `joint_name` (neck_joint) at `node_id` (1): the single neck of before.
// Parsed from the private namespace as one XmlRpc struct, so that it is testable without a
// ROS master.
#pragma once

#include <binloc_drivers/can/canopen_network.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <array>
#include <string>
#include <vector>

namespace binloc_drivers {

struct CanNeckJoint {
  std::string name;
  canopen::NeckDriveConfig drive;
  // tf parent_frame -> child_frame, a rotation by the joint angle about `axis` (in the parent
  // frame, unit length). No tf when child_frame is empty. The first joint's frames default to
  // the top-level parent_frame / child_frame (neck_link -> head); a later joint's parent
  // defaults to the previous joint's child (a chain, as pan then tilt) and it has no tf unless
  // its child_frame is given.
  std::string parent_frame, child_frame;
  std::array<double, 3> axis{{0.0, 0.0, 1.0}};
};

struct CanNeckParams {
  canopen::CanopenNetworkConfig network;
  std::vector<CanNeckJoint> joints;
  int realtime_priority = 0;  // SYNC thread: 0 = normal scheduling, > 0 = SCHED_FIFO
  double service_timeout = 3.0;
};

// Reads `params` (the private namespace; a non-struct counts as empty) into *out, validated.
// "" if usable, else one line naming the parameter (joints[i] (name): ... for a joint's) and
// the remedy.
std::string parseCanNeckParams(const XmlRpc::XmlRpcValue& params, CanNeckParams* out);

}  // namespace binloc_drivers

#include "namespace_claim.h"

#include <ros/master.h>

#include <vector>

namespace binloc_core {

namespace {
const char* kClaim = "binloc_component";
}  // namespace

std::vector<std::string> publishersOf(const std::string& topic) {
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ros::this_node::getName();
  std::vector<std::string> out;
  if (!ros::master::execute("getSystemState", request, response, payload, false)) return out;
  XmlRpc::XmlRpcValue& publishers = payload[0];
  for (int i = 0; i < publishers.size(); ++i) {
    if (static_cast<std::string>(publishers[i][0]) != topic) continue;
    for (int j = 0; j < publishers[i][1].size(); ++j) out.push_back(publishers[i][1][j]);
  }
  return out;
}

std::string claimNamespace(ros::NodeHandle& nh, const std::string& me) {
  std::string holder;
  const std::string state = nh.resolveName("state");
  const std::vector<std::string> publishers = publishersOf(state);
  if (!publishers.empty() && !(nh.getParam(kClaim, holder) && holder == me)) {
    if (holder.empty()) holder = "a component";
    return "namespace " + nh.getNamespace() + " already has " + holder + " (node " + publishers.front() +
           " publishes " + state + "); unload it first, or start this one in another namespace (__ns:=...)";
  }
  nh.setParam(kClaim, me);
  return "";
}

void releaseNamespace(ros::NodeHandle& nh, const std::string& me) {
  std::string holder;
  if (nh.getParam(kClaim, holder) && holder == me) nh.deleteParam(kClaim);
}

}  // namespace binloc_core

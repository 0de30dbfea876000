#pragma once
// One component per namespace: two would both publish `state`, both command the neck and
// /cmd_vel, and each answer half the goals. A component claims its namespace in the parameter
// `binloc_component` (its nodelet name); a second one refuses to start while the holder is alive
// (the namespace's `state` topic has a publisher). A holder that died uncleanly (a killed
// manager) has none, so its respawn, or another component, takes the namespace over.
#include <ros/ros.h>

#include <string>
#include <vector>

namespace binloc_core {

/// The nodes publishing the resolved `topic`, as the master knows them (empty when it cannot be
/// asked).
std::vector<std::string> publishersOf(const std::string& topic);
/// Claims `nh`'s namespace for the nodelet `me`; "" when claimed, else a line naming the holder
/// and the remedy.
std::string claimNamespace(ros::NodeHandle& nh, const std::string& me);
/// Gives the claim up if `me` still holds it (a clean unload).
void releaseNamespace(ros::NodeHandle& nh, const std::string& me);

}  // namespace binloc_core

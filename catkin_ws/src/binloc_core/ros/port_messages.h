#pragma once
// Translation of the component's out ports (binloc/component/ports.h) into ROS and LCM
// messages. Pure functions, no state: the nodelet's publisher thread calls them.
#include <binloc_lcm/motion_command_t.hpp>
#include <binloc_lcm/posterior_t.hpp>
#include <binloc_msgs/AzimuthLikelihood.h>
#include <binloc_msgs/ComponentState.h>
#include <binloc_msgs/NeckCommand.h>
#include <binloc_msgs/Posterior.h>
#include <visualization_msgs/MarkerArray.h>

#include <deque>
#include <string>
#include <vector>

#include "binloc/component/ports.h"

namespace binloc_core {

struct Frames {
  std::string odom = "odom";
  std::string head = "head";
  std::string source = "binloc_source";
};

void toMsg(const binloc::component::LikelihoodPort& port, const std::string& head_frame,
           binloc_msgs::AzimuthLikelihood* msg);
void toMsg(const binloc::component::PosteriorPort& port, const std::string& head_frame, binloc_msgs::Posterior* msg);
void toMsg(const binloc::component::StatePort& port, binloc_msgs::ComponentState* msg);

void toLcm(const binloc::component::PosteriorPort& port, binloc_lcm::posterior_t* msg);
void toLcm(const binloc::component::CommandPort& port, binloc_lcm::motion_command_t* msg);
/// The command port's joints as a NeckCommand (VELOCITY for each); the header is the caller's.
void toMsg(const binloc::component::CommandPort& port, binloc_msgs::NeckCommand* msg);
/// The joints' names, in order.
std::vector<std::string> jointNames(const binloc::JointArray& joints);

/// The rviz picture of a posterior: the head; for each track, each hypothesis's 99% ellipse shaded
/// by its weight within the track, the moment-matched estimate and a line of text (id, entropy,
/// azimuth, range); the head's path (odom).
visualization_msgs::MarkerArray markers(const binloc::component::PosteriorPort& port, const Frames& frames,
                                        const std::deque<binloc::Pose2>& head_path);

}  // namespace binloc_core

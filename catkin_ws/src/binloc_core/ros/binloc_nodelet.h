#pragma once
// BinlocNodelet: the ROS 1 shell of the binloc component (binloc/component/component.h), in the
// manner of genom3's ROS template: the Localize activity is an actionlib action, the functions
// (Stop, Reset) and attributes (SetStrategy, SetParam) are services, the ports are topics and are
// mirrored on LCM. It only translates: audio and tf in, ports out; no maths here.
#include <actionlib/server/action_server.h>
#include <binloc_msgs/BinauralAudio.h>
#include <binloc_msgs/LocalizeAction.h>
#include <binloc_msgs/Reset.h>
#include <binloc_msgs/SetParam.h>
#include <binloc_msgs/SetStrategy.h>
#include <binloc_msgs/Stop.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <atomic>
#include <deque>
#include <lcm/lcm-cpp.hpp>
#include <memory>
#include <mutex>
#include <thread>

#include "binloc/component/component.h"
#include "binloc/component/diagnostics.h"
#include "binloc/component/goal_book.h"
#include "binloc/component/publish_timing.h"
#include "port_messages.h"

namespace binloc_core {

class BinlocNodelet : public nodelet::Nodelet {
 public:
  ~BinlocNodelet() override;

 private:
  using Server = actionlib::ActionServer<binloc_msgs::LocalizeAction>;

  void onInit() override;

  // in ports
  void audioCallback(const binloc_msgs::BinauralAudio::ConstPtr& msg);
  void pushHeadPose(const ros::Time& stamp);
  void jointStateCallback(const sensor_msgs::JointState::ConstPtr& msg);
  void diagnosticsCallback(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg);

  // services
  void goalCallback(Server::GoalHandle goal);
  void cancelCallback(Server::GoalHandle goal);
  bool stopService(binloc_msgs::Stop::Request&, binloc_msgs::Stop::Response& res);
  bool resetService(binloc_msgs::Reset::Request&, binloc_msgs::Reset::Response& res);
  bool setStrategyService(binloc_msgs::SetStrategy::Request& req, binloc_msgs::SetStrategy::Response& res);
  bool setParamService(binloc_msgs::SetParam::Request& req, binloc_msgs::SetParam::Response& res);

  // out ports (publisher thread)
  void publisherLoop();
  void publishPosterior(const binloc::component::PosteriorPort& port);
  void publishCommand(const binloc::component::CommandPort& port);
  void finishGoal(const binloc::component::ActivityEvent& event);
  void publishFeedback();
  void publishNeckLcm();

  // diagnostics (the others are the component's policy, diagnostics.h)
  void diagnoseLatency(diagnostic_updater::DiagnosticStatusWrapper& status);
  void checkCommandWriters(const ros::WallTimerEvent&);

  std::unique_ptr<binloc::component::Component> component_;
  Frames frames_;
  double sample_rate_ = 0.0;
  std::size_t max_path_ = 600;

  ros::Subscriber audio_sub_, joint_sub_, diagnostics_sub_;
  ros::Publisher likelihood_pub_, posterior_pub_, markers_pub_, source_pub_, neck_pub_, cmd_vel_pub_, state_pub_;
  ros::ServiceServer stop_srv_, reset_srv_, strategy_srv_, param_srv_;
  std::unique_ptr<Server> server_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  // Other writers of /cmd_vel and neck/command while a goal runs (checkCommandWriters, 1 Hz).
  ros::WallTimer writers_timer_;
  std::atomic<std::uint32_t> running_instance_{0};
  std::mutex writers_mutex_;
  std::string other_writers_;
  double last_pose_stamp_ = 0.0;
  std::uint64_t refused_chunks_ = 0;  // audio chunks refused (format) since the last accepted one
  bool claimed_ = false;              // this nodelet holds its namespace (namespace_claim.h)

  // goals (goal callbacks and the publisher thread; the mutex spans localize() and accept())
  std::mutex goals_mutex_;
  binloc::component::GoalBook<Server::GoalHandle> goals_;
  binloc_msgs::LocalizeFeedback feedback_;  // publisher thread

  // joint input (joint_states of the head's joints, controller.joints, and the drive's diagnostics)
  std::vector<std::string> joint_names_;
  std::string neck_diagnostic_;
  std::mutex neck_mutex_;
  binloc::JointArray joint_state_;
  bool neck_fault_ = false;
  std::string neck_state_ = "unknown";

  // LCM mirror
  std::unique_ptr<lcm::LCM> lcm_;
  std::mutex lcm_mutex_;

  // publisher thread
  std::thread publisher_;
  std::atomic<bool> running_{false};
  std::deque<binloc::Pose2> head_path_;
  binloc::component::StatePort last_state_;
  binloc::component::BadNumberReport bad_numbers_;
  binloc::component::PublishTiming timing_;
};

}  // namespace binloc_core

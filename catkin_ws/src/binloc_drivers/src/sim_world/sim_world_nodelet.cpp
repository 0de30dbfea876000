// SimWorldNodelet: the world around a simulated robot (sim.launch). It stands in for the floor,
// the wheels and the loudspeaker, nothing of ours:
// - moves the base from /cmd_vel with the offline simulator's own base model (binloc::MobileBase:
//   holonomic by default, differential as an option, seeded actuation noise; a command older
//   than cmd_timeout counts as zero, as a real base's watchdog would),
// - publishes ground truth as tf map -> odom -> base_link, where odom -> base_link is the
//   odometry (a seeded random walk in the distance travelled and the angle turned, like wheel
//   odometry) and map -> odom absorbs the drift, so that map -> base_link is the true pose,
// - holds the source (a fixed point in map) and publishes it, and its position in the TRUE head
//   frame (base truth * neck mount * the joint chain at the drives' true angles) for the fake
//   sound card.
//
// Parameters (private): rate (Hz, 100), base ("holonomic" | "differential"), x, y, yaw
// (initial base pose in map), source_x, source_y (m, map), neck_x, neck_y (m, neck axis in
// base_link), actuation_noise (relative std of the executed velocities, 0.02),
// odometry_translation_std (m per sqrt(m) travelled, 0.0158), odometry_rotation_std (rad per
// sqrt(rad) turned, 0.0158), seed (1), cmd_timeout (s, 0.5), tf_pause_s (s, 1.0), yaw_joint
// (neck_joint: the head's yaw joint; the head's other joints do not move it in the plane).
// Topics: in /cmd_vel (geometry_msgs/Twist), /sim/neck_truth (sensor_msgs/JointState, the drives'
// true angles by joint name; 0 until they arrive), /sim/place_source (PointStamped, frame map: moves the source
// there; other frames are refused with a warning); out /sim/source (PointStamped, map),
// /sim/source_in_head (PointStamped, frame head_truth), /sim/head_truth (PoseStamped, map), tf.
// Service ~pause_tf (std_srvs/Trigger): fault injection, no tf for tf_pause_s (the world goes on
// moving, the ground-truth topics go on), as when the odometry's publisher hangs.
#include <geometry_msgs/PointStamped.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <random>

#include "binloc/common/joints.h"
#include "binloc/common/pose2.h"
#include "binloc/sim/kinematics.h"

namespace binloc_drivers {
namespace {

geometry_msgs::TransformStamped toTransform(const binloc::Pose2& p, const std::string& parent, const std::string& child,
                                            const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  t.transform.rotation.z = std::sin(p.yaw / 2);
  t.transform.rotation.w = std::cos(p.yaw / 2);
  return t;
}

}  // namespace

class SimWorldNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    double rate = 100.0;
    std::string base = "holonomic";
    int seed = 1;
    binloc::Pose2 start;
    binloc::KinematicsSpec spec;
    pnh.param("rate", rate, 100.0);
    pnh.param("base", base, base);
    pnh.param("x", start.x, 0.0);
    pnh.param("y", start.y, 0.0);
    pnh.param("yaw", start.yaw, 0.0);
    pnh.param("source_x", source_.x(), 2.0);
    pnh.param("source_y", source_.y(), 0.0);
    pnh.param("neck_x", neck_mount_.x, 0.0);
    pnh.param("neck_y", neck_mount_.y, 0.0);
    pnh.param("actuation_noise", spec.actuation_noise, spec.actuation_noise);
    pnh.param("odometry_translation_std", spec.odometry_translation_std, spec.odometry_translation_std);
    pnh.param("odometry_rotation_std", spec.odometry_rotation_std, spec.odometry_rotation_std);
    pnh.param("cmd_timeout", cmd_timeout_, 0.5);
    pnh.param("seed", seed, 1);
    pnh.param("tf_pause_s", tf_pause_s_, 1.0);
    pnh.param("yaw_joint", chain_[0].name, chain_[0].name);
    if (!(rate > 0.0) || (base != "holonomic" && base != "differential") || spec.actuation_noise < 0.0 ||
        spec.odometry_translation_std < 0.0 || spec.odometry_rotation_std < 0.0 || !(cmd_timeout_ > 0.0) ||
        !(tf_pause_s_ >= 0.0)) {
      NODELET_FATAL(
          "SimWorld: bad parameters: rate must be > 0 (got %g), base holonomic or differential "
          "(got '%s'), noises >= 0, cmd_timeout > 0, tf_pause_s >= 0; the world does not run",
          rate, base.c_str());
      return;
    }
    spec.differential = base == "differential";
    rng_.seed(static_cast<uint64_t>(seed));
    // Odometry starts at the true pose: map -> odom starts as the identity.
    base_ = std::make_unique<binloc::MobileBase>(start, spec, rng_);
    dt_ = 1.0 / rate;

    source_pub_ = nh.advertise<geometry_msgs::PointStamped>("/sim/source", 1, true);
    source_in_head_pub_ = nh.advertise<geometry_msgs::PointStamped>("/sim/source_in_head", 10);
    head_pub_ = nh.advertise<geometry_msgs::PoseStamped>("/sim/head_truth", 10);
    cmd_sub_ = nh.subscribe("/cmd_vel", 10, &SimWorldNodelet::onCmdVel, this);
    neck_sub_ = nh.subscribe("/sim/neck_truth", 10, &SimWorldNodelet::onNeckTruth, this);
    place_sub_ = nh.subscribe("/sim/place_source", 1, &SimWorldNodelet::onPlaceSource, this);
    pause_srv_ = pnh.advertiseService("pause_tf", &SimWorldNodelet::onPauseTf, this);
    broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();

    publishSource(source_);
    timer_ = nh.createTimer(ros::Duration(dt_), &SimWorldNodelet::step, this);
  }

  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    cmd_ = *msg;
    cmd_stamp_ = ros::Time::now();
  }

  void publishSource(const Eigen::Vector2d& source) {
    geometry_msgs::PointStamped src;
    src.header.stamp = ros::Time::now();
    src.header.frame_id = "map";
    src.point.x = source.x();
    src.point.y = source.y();
    source_pub_.publish(src);
  }

  void onPlaceSource(const geometry_msgs::PointStamped::ConstPtr& msg) {
    if (msg->header.frame_id != "map" || !std::isfinite(msg->point.x) || !std::isfinite(msg->point.y)) {
      NODELET_WARN("SimWorld: /sim/place_source refused: frame '%s' (must be map), point (%g, %g) (must be finite)",
                   msg->header.frame_id.c_str(), msg->point.x, msg->point.y);
      return;
    }
    const Eigen::Vector2d source(msg->point.x, msg->point.y);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      source_ = source;
    }
    publishSource(source);
    NODELET_INFO("SimWorld: source placed at (%.2f, %.2f) in map", source.x(), source.y());
  }

  bool onPauseTf(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    tf_resume_ = ros::Time::now() + ros::Duration(tf_pause_s_);
    res.success = true;
    res.message = "no tf for " + std::to_string(tf_pause_s_) + " s";
    NODELET_WARN("SimWorld: tf paused for %.2f s (fault injection)", tf_pause_s_);
    return true;
  }

  void onNeckTruth(const sensor_msgs::JointState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < msg->name.size() && i < msg->position.size(); ++i) {
      int k = joints_.find(msg->name[i].c_str());
      if (k < 0 && joints_.add(msg->name[i].c_str())) k = static_cast<int>(joints_.count) - 1;
      if (k >= 0) joints_.position[k] = msg->position[i];  // else: more joints than a head has
    }
  }

  void step(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    binloc::MotionCommand command;  // zero unless a fresh /cmd_vel holds
    binloc::JointArray joints;
    bool tf_paused = false;
    Eigen::Vector2d source;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tf_paused = now < tf_resume_;
      source = source_;
      if (!cmd_stamp_.isZero() && (now - cmd_stamp_).toSec() < cmd_timeout_) {
        command.base_vx = cmd_.linear.x;
        command.base_vy = cmd_.linear.y;
        command.base_wz = cmd_.angular.z;
      }
      joints = joints_;
    }
    base_->step(command, dt_);
    const binloc::Pose2& truth = base_->pose();
    const binloc::Pose2& odom = base_->odometry();

    const binloc::Pose2 map_to_odom = truth.compose(odom.inverse());
    if (!tf_paused) {
      broadcaster_->sendTransform(toTransform(map_to_odom, "map", "odom", now));
      broadcaster_->sendTransform(toTransform(odom, "odom", "base_link", now));
    }

    const binloc::Pose2 head = binloc::headFromJoints(truth.compose(neck_mount_), chain_, joints);
    geometry_msgs::PoseStamped head_msg;
    head_msg.header.stamp = now;
    head_msg.header.frame_id = "map";
    head_msg.pose.position.x = head.x;
    head_msg.pose.position.y = head.y;
    head_msg.pose.orientation.z = std::sin(head.yaw / 2);
    head_msg.pose.orientation.w = std::cos(head.yaw / 2);
    head_pub_.publish(head_msg);

    const Eigen::Vector2d s = head.inverseTransform(source);
    geometry_msgs::PointStamped in_head;
    in_head.header.stamp = now;
    in_head.header.frame_id = "head_truth";
    in_head.point.x = s.x();
    in_head.point.y = s.y();
    source_in_head_pub_.publish(in_head);
  }

  std::mt19937_64 rng_;  // before base_, which draws from it
  std::unique_ptr<binloc::MobileBase> base_;
  binloc::Pose2 neck_mount_;
  double cmd_timeout_ = 0.5, dt_ = 0.01, tf_pause_s_ = 1.0;
  std::mutex mutex_;  // guards the callbacks' state below, read by the step timer
  Eigen::Vector2d source_{2.0, 0.0};
  binloc::JointArray joints_;                                  // the drives' true angles
  std::vector<binloc::JointSpec> chain_{binloc::JointSpec{}};  // the yaw joint moves the head
  geometry_msgs::Twist cmd_;
  ros::Time cmd_stamp_, tf_resume_;
  ros::Publisher source_pub_, source_in_head_pub_, head_pub_;
  ros::Subscriber cmd_sub_, neck_sub_, place_sub_;
  ros::ServiceServer pause_srv_;
  ros::Timer timer_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> broadcaster_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::SimWorldNodelet, nodelet::Nodelet)

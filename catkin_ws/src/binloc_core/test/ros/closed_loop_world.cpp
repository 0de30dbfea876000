// closed_loop_world: the smallest world that closes the loop around the component in rostests.
// A source fixed in odom is rendered for a moving KEMAR head with the library's stage-1
// renderer; the head moves by the component's own commands (/cmd_vel: holonomic base twist in
// base_link, neck/command: neck velocity; the neck axis passes through the head centre). Per
// chunk of audio, paced in real time, it publishes binloc_msgs/BinauralAudio (stamp = first
// sample), the exact odom -> head tf at the end of the chunk and the neck's joint state.
// Parameters (private): source_x, source_y (m, odom), sample_rate (44100), chunk_frames (441),
// snr_db (20), seed (1), audio (true: false publishes tf only), stop_audio_after (s, <= 0:
// never) for stop_audio_for (s, <= 0: for good; the sample indices run on, as when a card
// stalls), hrtf (SOFA path). Fault injection into the audio of chunk number k (0: never):
// nan_every_chunks n (one NaN sample when k % n == n - 1), inf_every_chunks n (+Inf and -Inf
// when k % n == n / 2), silence_every_chunks n with silence_chunks m (all zeros when
// k % n < m; silence wins over NaN and Inf), all only before faults_until s (<= 0: always);
// wait_for_subscribers n: nothing is published until the audio has n subscribers (a test
// then sees every chunk the component sees). tf_pause_after s, tf_pause_for d: no odom -> head
// tf for the chunks that start in [s, s + d) (s <= 0: never), as when its broadcaster stalls.
// bad_rate_after s / bad_channels_after s, for bad_format_for d: the chunks in [s, s + d) claim
// 48 kHz / one channel (a publisher of the wrong format mid-run; s <= 0: never).
#include <binloc_msgs/BinauralAudio.h>
#include <binloc_msgs/NeckCommand.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/Twist.h>
#include <sensor_msgs/JointState.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "binloc/common/joints.h"
#include "binloc/common/pose2.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/render/binaural_renderer.h"
#include "binloc/render/signal_source.h"

namespace {

class World {
 public:
  World(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    std::string hrtf_path = binloc::kDefaultSofaPath;
    int seed = 1;
    double snr_db = 20.0;
    pnh.param("source_x", source_.x(), 1.5);
    pnh.param("source_y", source_.y(), 1.0);
    pnh.param("sample_rate", rate_, 44100.0);
    pnh.param("chunk_frames", chunk_, 441);
    pnh.param("snr_db", snr_db, snr_db);
    pnh.param("seed", seed, seed);
    pnh.param("audio", audio_, true);
    pnh.param("stop_audio_after", stop_after_, 0.0);
    pnh.param("stop_audio_for", stop_for_, 0.0);
    pnh.param("hrtf", hrtf_path, hrtf_path);
    pnh.param("nan_every_chunks", nan_every_, 0);
    pnh.param("inf_every_chunks", inf_every_, 0);
    pnh.param("silence_every_chunks", silence_every_, 0);
    pnh.param("silence_chunks", silence_chunks_, 0);
    pnh.param("faults_until", faults_until_, 0.0);
    pnh.param("wait_for_subscribers", wait_for_subscribers_, 0);
    pnh.param("tf_pause_after", tf_pause_after_, 0.0);
    pnh.param("tf_pause_for", tf_pause_for_, 0.0);
    pnh.param("bad_rate_after", bad_rate_after_, 0.0);
    pnh.param("bad_channels_after", bad_channels_after_, 0.0);
    pnh.param("bad_format_for", bad_format_for_, 0.0);
    started_ = wait_for_subscribers_ <= 0;
    hrtf_ = std::make_unique<binloc::HrtfSet>(binloc::HrtfSet::load(hrtf_path, 1.0, rate_));
    binloc::RendererParams params;
    params.snr_db = snr_db;
    params.noise_seed = static_cast<uint64_t>(seed);
    renderer_ = std::make_unique<binloc::BinauralRenderer>(
        *hrtf_, rate_, std::make_unique<binloc::BandNoiseSource>(rate_, 1000.0, 1000.0, seed + 1), params);
    audio_pub_ = nh.advertise<binloc_msgs::BinauralAudio>("audio", 50);
    twist_sub_ = nh.subscribe("/cmd_vel", 10, &World::twist, this);
    neck_sub_ = nh.subscribe("neck/command", 10, &World::neck, this);
    joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    start_ = ros::Time::now();
    timer_ = nh.createWallTimer(ros::WallDuration(chunk_ / rate_), &World::tick, this);
  }

 private:
  void twist(const geometry_msgs::Twist::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    base_twist_ = *msg;
  }
  void neck(const binloc_msgs::NeckCommand::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    // The default head's one joint, by name (joints as data).
    const auto it = std::find(msg->name.begin(), msg->name.end(), "neck_joint");
    const std::size_t i = static_cast<std::size_t>(it - msg->name.begin());
    if (it == msg->name.end() || i >= msg->mode.size() || i >= msg->velocity.size()) return;
    neck_rate_ = msg->mode[i] == binloc_msgs::NeckCommand::VELOCITY ? msg->velocity[i] : 0.0;
  }

  binloc::Pose2 head() const {
    binloc::JointArray state;
    state.add("neck_joint", neck_angle_);
    return binloc::headFromJoints(base_, {binloc::JointSpec{}}, state);
  }

  void tick(const ros::WallTimerEvent&) {
    if (!started_) {
      if (static_cast<int>(audio_pub_.getNumSubscribers()) < wait_for_subscribers_) return;
      started_ = true;
      start_ = ros::Time::now();
    }
    const double dt = chunk_ / rate_;
    const ros::Time t0 = start_ + ros::Duration(static_cast<double>(index_) / rate_);
    const binloc::Pose2 head0 = head();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // Body-frame twist of the base over one chunk (first order is enough at 10 ms).
      base_ = base_.compose({base_twist_.linear.x * dt, base_twist_.linear.y * dt, base_twist_.angular.z * dt});
      neck_angle_ += neck_rate_ * dt;
    }
    const binloc::Pose2 head1 = head();
    sensor_msgs::JointState joint;
    joint.header.stamp = t0 + ros::Duration(dt);
    joint.name = {"neck_joint"};
    joint.position = {neck_angle_};
    joint.velocity = {neck_rate_};
    joint_pub_.publish(joint);
    const double since_start = (t0 - start_).toSec();
    const bool tf_paused =
        tf_pause_after_ > 0.0 && since_start >= tf_pause_after_ && since_start < tf_pause_after_ + tf_pause_for_;
    if (index_ == 0) broadcast(head0, t0);
    if (!tf_paused) broadcast(head1, t0 + ros::Duration(dt));  // the next chunk's first sample: no repeated stamp
    const bool stopped =
        stop_after_ > 0.0 && since_start > stop_after_ && (stop_for_ <= 0.0 || since_start <= stop_after_ + stop_for_);
    if (audio_ && !stopped) {
      binloc_msgs::BinauralAudioPtr msg(new binloc_msgs::BinauralAudio);
      msg->header.stamp = t0;
      msg->header.frame_id = "head";
      const auto within = [&](double after) {
        return after > 0.0 && since_start >= after && since_start < after + bad_format_for_;
      };
      msg->sample_rate = within(bad_rate_after_) ? 48000.0 : rate_;
      msg->channel_count = within(bad_channels_after_) ? 1 : 2;
      msg->channel_names = {"left", "right"};
      msg->first_sample_index = index_;
      msg->samples.resize(2 * static_cast<size_t>(chunk_));
      renderer_->render(head0.inverseTransform(source_), head1.inverseTransform(source_), msg->samples.data(),
                        static_cast<size_t>(chunk_));
      if (faults_until_ <= 0.0 || (t0 - start_).toSec() < faults_until_) injectFaults(index_ / chunk_, msg->samples);
      audio_pub_.publish(msg);
    }
    index_ += static_cast<uint64_t>(chunk_);
  }

  void injectFaults(uint64_t k, std::vector<float>& samples) const {
    if (silence_every_ > 0 && static_cast<int>(k % silence_every_) < silence_chunks_) {
      std::fill(samples.begin(), samples.end(), 0.0f);
      return;
    }
    if (nan_every_ > 0 && static_cast<int>(k % nan_every_) == nan_every_ - 1)
      samples[samples.size() / 3] = std::numeric_limits<float>::quiet_NaN();
    if (inf_every_ > 0 && static_cast<int>(k % inf_every_) == inf_every_ / 2) {
      samples[1] = std::numeric_limits<float>::infinity();
      samples[samples.size() - 2] = -std::numeric_limits<float>::infinity();
    }
  }

  void broadcast(const binloc::Pose2& p, const ros::Time& stamp) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = "odom";
    t.child_frame_id = "head";
    t.transform.translation.x = p.x;
    t.transform.translation.y = p.y;
    t.transform.rotation.z = std::sin(p.yaw / 2);
    t.transform.rotation.w = std::cos(p.yaw / 2);
    tf_.sendTransform(t);
  }

  Eigen::Vector2d source_;
  double rate_ = 44100.0, stop_after_ = 0.0, stop_for_ = 0.0, faults_until_ = 0.0, tf_pause_after_ = 0.0,
         tf_pause_for_ = 0.0;
  double bad_rate_after_ = 0.0, bad_channels_after_ = 0.0, bad_format_for_ = 0.0;
  int chunk_ = 441, nan_every_ = 0, inf_every_ = 0, silence_every_ = 0, silence_chunks_ = 0;
  int wait_for_subscribers_ = 0;
  bool started_ = false;
  bool audio_ = true;
  std::unique_ptr<binloc::HrtfSet> hrtf_;
  std::unique_ptr<binloc::BinauralRenderer> renderer_;
  std::mutex mutex_;
  geometry_msgs::Twist base_twist_;
  double neck_rate_ = 0.0, neck_angle_ = 0.0;
  binloc::Pose2 base_;
  uint64_t index_ = 0;
  ros::Time start_;
  ros::Publisher audio_pub_, joint_pub_;
  ros::Subscriber twist_sub_, neck_sub_;
  ros::WallTimer timer_;
  tf2_ros::TransformBroadcaster tf_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "closed_loop_world");
  ros::NodeHandle nh, pnh("~");
  try {
    World world(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("closed_loop_world: %s", e.what());
    return 1;
  }
  return 0;
}

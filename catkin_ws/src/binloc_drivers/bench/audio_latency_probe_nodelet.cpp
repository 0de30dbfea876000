// AudioLatencyProbeNodelet (benchmark only): subscribes to the audio in the SAME nodelet
// manager as the capture nodelet, i.e. on the zero-copy intra-process path the binloc component
// uses, and after `duration` seconds (private parameter, 30) prints the capture -> delivery
// latency of every chunk since its first one: arrival (CLOCK_MONOTONIC) minus the capture time
// of the chunk's last frame (header.stamp is the first frame's, mapped back to the monotonic
// clock by its age against ros::Time::now()).
#include <binloc_msgs/BinauralAudio.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <vector>

#include "binloc/rt/percentiles.h"

namespace binloc_drivers {

class AudioLatencyProbeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    getPrivateNodeHandle().param("duration", duration_, 30.0);
    latency_ms_.reserve(static_cast<size_t>(duration_ * 200) + 1000);
    sub_ = getNodeHandle().subscribe("audio", 100, &AudioLatencyProbeNodelet::onAudio, this);
  }

  void onAudio(const binloc_msgs::BinauralAudioConstPtr& msg) {
    const ros::Time now = ros::Time::now();
    const size_t frames = msg->samples.size() / std::max<uint32_t>(msg->channel_count, 1);
    const ros::Time last = msg->header.stamp + ros::Duration((frames - 1) / msg->sample_rate);
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    if (latency_ms_.empty()) start_ = ros::WallTime::now();
    latency_ms_.push_back((now - last).toSec() * 1e3);
    if ((ros::WallTime::now() - start_).toSec() < duration_) return;
    done_ = true;
    printf(
        "capture -> nodelet in the same manager (zero copy, all %zu chunks): p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
        latency_ms_.size(), binloc::rt::percentile(latency_ms_, 0.5), binloc::rt::percentile(latency_ms_, 0.99),
        binloc::rt::percentile(latency_ms_, 1.0));
    fflush(stdout);
  }

  double duration_ = 30.0;
  std::mutex mutex_;
  std::vector<double> latency_ms_;
  ros::WallTime start_;
  bool done_ = false;
  ros::Subscriber sub_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::AudioLatencyProbeNodelet, nodelet::Nodelet)

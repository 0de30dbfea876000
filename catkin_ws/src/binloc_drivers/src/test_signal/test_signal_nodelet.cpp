// TestSignalNodelet: a direct BinauralAudio source for tests of the consumers (no ALSA).
// Parameters (private): sample_rate (Hz, 44100), chunk_frames (441), delay_samples (right ear
// lags the left by this many samples, 0), amplitude (0.1), gap_every_chunks (0 = never; when
// > 0, every N-th chunk's frames are skipped in first_sample_index to mimic a lost chunk), seed.
#include <binloc_msgs/BinauralAudio.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <pluginlib/class_list_macros.hpp>
#include <random>
#include <vector>

namespace binloc_drivers {

class TestSignalNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    pnh.param("sample_rate", sample_rate_, 44100.0);
    pnh.param("chunk_frames", chunk_frames_, 441);
    pnh.param("delay_samples", delay_samples_, 0);
    pnh.param("amplitude", amplitude_, 0.1);
    pnh.param("gap_every_chunks", gap_every_chunks_, 0);
    int seed = 1;
    pnh.param("seed", seed, 1);
    if (sample_rate_ <= 0.0 || chunk_frames_ <= 0 || delay_samples_ < 0 || gap_every_chunks_ < 0) {
      NODELET_FATAL(
          "TestSignalNodelet: sample_rate and chunk_frames must be > 0, delay_samples and "
          "gap_every_chunks >= 0 (got %g, %d, %d, %d); not publishing",
          sample_rate_, chunk_frames_, delay_samples_, gap_every_chunks_);
      return;
    }
    rng_.seed(static_cast<unsigned>(seed));
    history_.assign(static_cast<size_t>(delay_samples_), 0.0f);
    pub_ = getNodeHandle().advertise<binloc_msgs::BinauralAudio>("audio", 10);
    start_ = ros::Time::now();
    timer_ = getNodeHandle().createWallTimer(ros::WallDuration(chunk_frames_ / sample_rate_),
                                             &TestSignalNodelet::publishChunk, this);
  }

  void publishChunk(const ros::WallTimerEvent&) {
    ++chunk_;
    if (gap_every_chunks_ > 0 && chunk_ % gap_every_chunks_ == 0) {
      next_index_ += static_cast<uint64_t>(chunk_frames_);  // these frames are "lost"
      return;
    }
    binloc_msgs::BinauralAudioPtr msg(new binloc_msgs::BinauralAudio);
    msg->header.frame_id = "head";
    msg->header.stamp = start_ + ros::Duration(static_cast<double>(next_index_) / sample_rate_);
    msg->sample_rate = sample_rate_;
    msg->channel_count = 2;
    msg->channel_names = {"left", "right"};
    msg->first_sample_index = next_index_;
    msg->xrun_count = 0;
    msg->samples.resize(2 * static_cast<size_t>(chunk_frames_));
    std::normal_distribution<float> noise(0.0f, static_cast<float>(amplitude_));
    for (int i = 0; i < chunk_frames_; ++i) {
      const float s = noise(rng_);
      msg->samples[2 * i] = s;
      // The right ear hears the sample emitted delay_samples earlier (a source on the left).
      if (history_.empty()) {
        msg->samples[2 * i + 1] = s;
      } else {
        msg->samples[2 * i + 1] = history_[pos_];
        history_[pos_] = s;
        pos_ = (pos_ + 1) % history_.size();
      }
    }
    next_index_ += static_cast<uint64_t>(chunk_frames_);
    pub_.publish(msg);  // shared pointer: zero-copy to nodelets in the same manager
  }

  double sample_rate_ = 44100.0, amplitude_ = 0.1;
  int chunk_frames_ = 441, delay_samples_ = 0, gap_every_chunks_ = 0;
  uint64_t next_index_ = 0, chunk_ = 0;
  std::vector<float> history_;
  size_t pos_ = 0;
  std::mt19937 rng_;
  ros::Publisher pub_;
  ros::WallTimer timer_;
  ros::Time start_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::TestSignalNodelet, nodelet::Nodelet)

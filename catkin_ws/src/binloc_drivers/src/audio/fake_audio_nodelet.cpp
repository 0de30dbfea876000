// FakeAudioNodelet: the loudspeaker and the KEMAR's ears of the simulation. It renders, in real
// time, what the two ears hear of the simulated source (binloc::BinauralRenderer on the KEMAR
// HRTFs) and writes it into the fake sound card (FakeAudioDevice), from which the
// AudioCaptureNodelet captures through ALSA exactly as it does on the robot.
//
// Ground truth: the source in the TRUE head frame, from the world simulator's
// /sim/source_in_head (geometry_msgs/PointStamped, remap `source_in_head`); until one arrives,
// a static head with the source at (source_x, source_y) in the head frame. The card runs ahead
// of its own clock by `lead_ms`; the position for each rendered block is extrapolated (linearly,
// from the last two ground-truth messages, at most 0.1 s ahead) to the capture time of the
// block's first and last frames, so a turning head is rendered where it is when the frames are
// captured, not where it was when they were computed.
//
// Parameters (private): shm ("/binloc_fake_audio"), format ("S16_LE"), sample_rate (44100),
// hrtf (the KEMAR SOFA file), signal ("band" | "white"), centre_hz (1000), bandwidth_hz (1000),
// rms (0.1), duty (1 = continuous; < 1 switches the source on and off with period_s), period_s
// (2), seed (1), snr_db (20), lead_ms (50: how far the renderer runs ahead of the card; more
// survives longer stalls of this thread, the ground truth is extrapolated over it), source_x,
// source_y (1, 1).
// Services (std_srvs/Trigger): ~stall freezes the card's clock for stall_s (0.3 s) -> one overrun;
// ~unplug removes the card for unplug_s (0.5 s), as a USB card pulled out and plugged back: the
// capture's open PCM reports -ENODEV, then a new card (a new clock) appears under the same name.
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PointStamped.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <thread>
#include <vector>

#include "binloc/hrtf/hrtf_set.h"
#include "binloc/render/binaural_renderer.h"
#include "binloc/render/signal_source.h"
#include "binloc/rt/clock.h"
#include "binloc_drivers/audio/capture_clock.h"
#include "binloc_drivers/audio/fake_audio_device.h"

namespace binloc_drivers {

using audio::FakeAudioConfig;
using audio::FakeAudioDevice;

class FakeAudioNodelet : public nodelet::Nodelet {
 public:
  ~FakeAudioNodelet() override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  struct Sample {
    double t = 0.0;  // ROS time, s
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
  };

  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    FakeAudioConfig config;
    int rate = 44100;
    std::string format = "S16_LE", hrtf_path = binloc::kDefaultSofaPath, signal = "band";
    double centre = 1000.0, bandwidth = 1000.0, rms = 0.1, duty = 1.0, period = 2.0, sx = 1.0, sy = 1.0;
    int seed = 1;
    binloc::RendererParams rp;
    pnh.param<std::string>("shm", config.shm_name, "/binloc_fake_audio");
    pnh.param<std::string>("format", format, "S16_LE");
    pnh.param("sample_rate", rate, 44100);
    pnh.param<std::string>("hrtf", hrtf_path, binloc::kDefaultSofaPath);
    pnh.param<std::string>("signal", signal, "band");
    pnh.param("centre_hz", centre, 1000.0);
    pnh.param("bandwidth_hz", bandwidth, 1000.0);
    pnh.param("rms", rms, 0.1);
    pnh.param("duty", duty, 1.0);
    pnh.param("period_s", period, 2.0);
    pnh.param("seed", seed, 1);
    pnh.param("snr_db", rp.snr_db, 20.0);
    pnh.param("lead_ms", lead_ms_, 50.0);
    pnh.param("stall_s", stall_s_, 0.3);
    pnh.param("unplug_s", unplug_s_, 0.5);
    pnh.param("source_x", sx, 1.0);
    pnh.param("source_y", sy, 1.0);
    static_source_ = Eigen::Vector2d(sx, sy);
    rp.noise_seed = static_cast<uint64_t>(seed) + 1;
    config.rate = static_cast<uint32_t>(std::max(rate, 0));
    try {
      if (!audio::parseFormat(format, &config.format)) {
        throw std::invalid_argument("format '" + format + "' is not one of " + audio::supportedFormatNames());
      }
      if (!(lead_ms_ >= 5.0 && lead_ms_ <= 500.0)) throw std::invalid_argument("lead_ms must be in [5, 500]");
      if (!(unplug_s_ >= 0.0 && unplug_s_ <= 60.0)) throw std::invalid_argument("unplug_s must be in [0, 60]");
      hrtf_ = std::make_unique<binloc::HrtfSet>(binloc::HrtfSet::load(hrtf_path, 1.0, rate));
      std::unique_ptr<binloc::SignalSource> source;
      if (signal == "band") {
        source = std::make_unique<binloc::BandNoiseSource>(rate, centre, bandwidth, seed, rms);
      } else if (signal == "white") {
        source = std::make_unique<binloc::WhiteNoiseSource>(rate, seed, rms);
      } else {
        throw std::invalid_argument("signal '" + signal + "' is not band or white");
      }
      if (duty < 1.0) source = std::make_unique<binloc::IntermittentSource>(std::move(source), rate, period, duty);
      renderer_ = std::make_unique<binloc::BinauralRenderer>(*hrtf_, rate, std::move(source), rp);
      config_ = config;
      device_ = std::make_unique<FakeAudioDevice>(config_);
    } catch (const std::exception& e) {
      NODELET_FATAL("FakeAudioNodelet: %s; no fake sound card", e.what());
      return;
    }
    // Room for the largest write the card accepts (half a ring), so the loop never allocates.
    rendered_.resize(device_->capacityFrames() * 2);
    converted_.resize(device_->capacityFrames() * device_->frameBytes());
    sub_ = getNodeHandle().subscribe("source_in_head", 10, &FakeAudioNodelet::onSource, this);
    stall_srv_ = pnh.advertiseService("stall", &FakeAudioNodelet::onStall, this);
    unplug_srv_ = pnh.advertiseService("unplug", &FakeAudioNodelet::onUnplug, this);
    updater_ = std::make_unique<diagnostic_updater::Updater>(getNodeHandle(), pnh, getName());
    updater_->setHardwareID("fake sound card " + config.shm_name);
    updater_->add("fake sound card", this, &FakeAudioNodelet::diagnose);
    diag_timer_ = getNodeHandle().createWallTimer(ros::WallDuration(1.0),
                                                  [this](const ros::WallTimerEvent&) { updater_->force_update(); });
    NODELET_INFO("FakeAudioNodelet: fake sound card %s, %s, %d Hz, stereo, %s source, SNR %.1f dB",
                 config.shm_name.c_str(), format.c_str(), rate, signal.c_str(), rp.snr_db);
    thread_ = std::thread(&FakeAudioNodelet::run, this);
  }

  void onSource(const geometry_msgs::PointStampedConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    Sample s;
    s.t = msg->header.stamp.toSec();
    s.p = Eigen::Vector2d(msg->point.x, msg->point.y);
    if (count_ == 0 || s.t > last_.t) {
      previous_ = last_;
      last_ = s;
      ++count_;
    }
  }

  bool onStall(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::lock_guard<std::mutex> lock(device_mutex_);
    if (!device_) {
      res.message = "the card is unplugged";
      return true;
    }
    device_->stall(stall_s_);
    res.success = true;
    res.message = "card clock frozen for " + std::to_string(stall_s_) + " s";
    return true;
  }

  // The render thread owns the card: it takes it away and brings it back (replug_pending_).
  bool onUnplug(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    bool expected = false;
    res.success = unplug_requested_.compare_exchange_strong(expected, true);
    res.message = res.success ? "card unplugged for " + std::to_string(unplug_s_) + " s" : "already unplugged";
    return true;
  }

  // Destroys the card (open PCMs see -ENODEV), waits unplug_s, creates it again.
  void unplugAndReplug() {
    {
      std::lock_guard<std::mutex> lock(device_mutex_);
      device_.reset();
    }
    NODELET_WARN("FakeAudioNodelet: card %s unplugged for %.2f s", config_.shm_name.c_str(), unplug_s_);
    binloc::rt::sleepForNs(static_cast<int64_t>(unplug_s_ * 1e9));
    try {
      auto card = std::make_unique<FakeAudioDevice>(config_);
      std::lock_guard<std::mutex> lock(device_mutex_);
      device_ = std::move(card);
      NODELET_INFO("FakeAudioNodelet: card %s plugged back", config_.shm_name.c_str());
    } catch (const std::exception& e) {
      NODELET_ERROR("FakeAudioNodelet: card %s not plugged back: %s", config_.shm_name.c_str(), e.what());
    }
    unplug_requested_ = false;
  }

  // The source in the head frame at ROS time t.
  Eigen::Vector2d sourceAt(double t) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (count_ == 0) return static_source_;
    if (count_ == 1 || last_.t <= previous_.t) return last_.p;
    const double ahead = std::min(std::max(t - last_.t, 0.0), 0.1);
    return last_.p + (last_.p - previous_.p) * (ahead / (last_.t - previous_.t));
  }

  void run() {
    const auto lead = static_cast<size_t>(lead_ms_ * 1e-3 * device_->config().rate);
    const double rate = device_->config().rate;
    const auto period_ns = static_cast<int64_t>(lead_ms_ * 1e6 / 4);  // four refills per lead
    while (!stop_) {
      if (unplug_requested_) unplugAndReplug();
      if (!device_) return;  // a card that could not be plugged back (logged)
      const size_t n = std::min(device_->framesDue(lead), static_cast<size_t>(device_->capacityFrames() / 2));
      if (n > 0) {
        // Capture times of the block's first and last frames, in ROS time.
        const uint64_t first = device_->writtenFrames();
        const int64_t mono_now = binloc::rt::monotonicNowNs();
        const double ros_now = ros::Time::now().toSec();
        auto rosTime = [&](uint64_t m) {
          const int64_t t = device_->epochNs() + static_cast<int64_t>(m * 1e9 / rate);
          return ros_now + (t - mono_now) * 1e-9;
        };
        renderer_->render(sourceAt(rosTime(first)), sourceAt(rosTime(first + n - 1)), rendered_.data(), n);
        clipped_ += audio::convertFromFloat(device_->config().format, rendered_.data(), 2 * n, converted_.data());
        device_->write(converted_.data(), n);
      }
      binloc::rt::sleepForNs(period_ns);
    }
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    std::lock_guard<std::mutex> device_lock(device_mutex_);
    if (!device_) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "card unplugged");
      return;
    }
    const uint64_t missed = device_->missedFrames();
    stat.summary(
        missed > reported_missed_ ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK,
        missed > reported_missed_ ? "the renderer fell behind the card (gap of silence)" : "rendering");
    reported_missed_ = missed;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stat.add("ground truth", count_ == 0 ? "none yet: static source in the head frame" : "source_in_head");
    }
    stat.add("frames delivered", device_->deliveredFrames());
    stat.add("frames missed by the renderer", missed);
    stat.add("frames the card lacked (underrun)", device_->underrunFrames());
    stat.add("samples clipped", clipped_.load());
  }

  std::unique_ptr<binloc::HrtfSet> hrtf_;
  std::unique_ptr<binloc::BinauralRenderer> renderer_;
  std::mutex device_mutex_;  // guards device_ against the render thread's unplug (services, diagnostics)
  std::unique_ptr<FakeAudioDevice> device_;
  std::atomic<bool> unplug_requested_{false};
  std::vector<float> rendered_;
  std::vector<unsigned char> converted_;
  FakeAudioConfig config_;
  double lead_ms_ = 50.0, stall_s_ = 0.3, unplug_s_ = 0.5;
  Eigen::Vector2d static_source_;
  std::mutex mutex_;  // guards the ground truth
  Sample previous_, last_;
  uint64_t count_ = 0;
  std::atomic<uint64_t> clipped_{0};
  uint64_t reported_missed_ = 0;
  ros::Subscriber sub_;
  ros::ServiceServer stall_srv_, unplug_srv_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::WallTimer diag_timer_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::FakeAudioNodelet, nodelet::Nodelet)

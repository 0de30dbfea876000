// AudioCaptureNodelet: ALSA capture -> binloc_msgs/BinauralAudio, one message per chunk.
// A thin ROS shell around AlsaCapture (alsa_capture.h), which does the snd_pcm_* work.
//
// Parameters (private): device ("default"), sample_rate (44100), channels (device channels, 2),
// format ("S16_LE" | "S32_LE" | "FLOAT_LE"), chunk_frames (10 ms of frames), period_frames (0 =
// one chunk), buffer_frames (0 = eight periods), channel_map (published channel i = device
// channel map[i]; default all), channel_names (default ["left", "right"] for two channels),
// frame_id ("head"), device_timeout (1 s without data = device lost), reopen_backoff_min/max
// (0.1 s / 5 s, doubling), realtime_priority (0 = normal; > 0 asks SCHED_FIFO for the thread).
// Publishes `audio`; reports on /diagnostics.
//
// Timestamps: header.stamp is the capture time of the chunk's first frame, computed in
// CLOCK_MONOTONIC from the ALSA status taken after the read (status htstamp minus the frames
// captured since, see capture_clock.h), then mapped into ROS time by keeping its age against a
// reading of both clocks taken together. That never mixes a realtime-clock step into the
// arithmetic, and it is right for simulated time too.
//
// Zero copy: each chunk is a new message, filled by the conversion, published as a shared
// pointer and never touched again; nodelets in the same manager receive that very object
// (roscpp's intra-process path). A pool would have to know when every subscriber has dropped
// its reference; at ~100 allocations of ~4 KB per second the allocator is not worth that risk.
#include <binloc_msgs/BinauralAudio.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <algorithm>
#include <boost/make_shared.hpp>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <thread>
#include <vector>

#include "binloc/rt/clock.h"
#include "binloc/rt/percentiles.h"
#include "binloc/rt/realtime.h"
#include "binloc_drivers/audio/alsa_capture.h"
#include "binloc_drivers/audio/capture_clock.h"

namespace binloc_drivers {

using audio::AlsaCapture;
using audio::CaptureConfig;
using audio::ChunkInfo;

class AudioCaptureNodelet : public nodelet::Nodelet {
 public:
  ~AudioCaptureNodelet() override {
    {
      std::lock_guard<std::mutex> lock(wake_mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    CaptureConfig c;
    int rate = 44100, channels = 2, chunk = 0, period = 0, buffer = 0;
    std::string format = "S16_LE";
    std::vector<int> map;
    pnh.param<std::string>("device", c.device, "default");
    pnh.param("sample_rate", rate, 44100);
    pnh.param("channels", channels, 2);
    pnh.param<std::string>("format", format, "S16_LE");
    pnh.param("chunk_frames", chunk, static_cast<int>(std::lround(0.01 * rate)));
    pnh.param("period_frames", period, 0);
    pnh.param("buffer_frames", buffer, 0);
    pnh.param("channel_map", map, std::vector<int>());
    pnh.param("device_timeout", c.device_timeout_s, 1.0);
    pnh.param<std::string>("frame_id", frame_id_, "head");
    pnh.param("reopen_backoff_min", backoff_min_, 0.1);
    pnh.param("reopen_backoff_max", backoff_max_, 5.0);
    pnh.param("realtime_priority", realtime_priority_, 0);

    std::string invalid;
    if (rate <= 0 || channels <= 0 || chunk <= 0 || period < 0 || buffer < 0) {
      invalid = "sample_rate, channels, chunk_frames must be > 0 and period_frames, buffer_frames >= 0";
    } else if (!audio::parseFormat(format, &c.format)) {
      invalid = "format '" + format + "' is not one of " + audio::supportedFormatNames();
    } else if (std::any_of(map.begin(), map.end(), [](int m) { return m < 0; })) {
      invalid = "channel_map entries must be >= 0";
    } else if (backoff_min_ <= 0.0 || backoff_max_ < backoff_min_) {
      invalid = "reopen_backoff_min must be > 0 and <= reopen_backoff_max";
    }
    c.rate = static_cast<unsigned>(std::max(rate, 0));
    c.channels = static_cast<unsigned>(std::max(channels, 0));
    c.chunk_frames = static_cast<unsigned>(std::max(chunk, 0));
    c.period_frames = static_cast<unsigned>(std::max(period, 0));
    c.buffer_frames = static_cast<unsigned>(std::max(buffer, 0));
    c.channel_map.assign(map.begin(), map.end());
    if (invalid.empty()) invalid = AlsaCapture::validate(c);
    const size_t out_channels = c.channel_map.empty() ? c.channels : c.channel_map.size();
    const std::vector<std::string> default_names =
        out_channels == 2 ? std::vector<std::string>{"left", "right"} : std::vector<std::string>();
    pnh.param("channel_names", channel_names_, default_names);
    if (channel_names_.empty()) {
      for (size_t i = 0; i < out_channels; ++i) channel_names_.push_back("ch" + std::to_string(i));
    }
    if (invalid.empty() && channel_names_.size() != out_channels) {
      invalid = "channel_names has " + std::to_string(channel_names_.size()) + " names for " +
                std::to_string(out_channels) + " published channels";
    }

    updater_.reset(new diagnostic_updater::Updater(getNodeHandle(), pnh, getName()));
    updater_->setHardwareID(c.device);
    updater_->add("audio capture", this, &AudioCaptureNodelet::diagnose);
    diag_timer_ = getNodeHandle().createWallTimer(ros::WallDuration(1.0),
                                                  [this](const ros::WallTimerEvent&) { updater_->force_update(); });
    capture_.reset(new AlsaCapture(c));
    if (!invalid.empty()) {
      setState("invalid parameters: " + invalid, true);
      NODELET_ERROR("AudioCaptureNodelet: %s; not capturing (fix the parameter and reload)", invalid.c_str());
      return;
    }
    pub_ = getNodeHandle().advertise<binloc_msgs::BinauralAudio>("audio", 20);
    thread_ = std::thread(&AudioCaptureNodelet::run, this);
  }

  // The capture thread: real-time set-up, then open (with back-off), read, stamp, publish.
  void run() {
    binloc::rt::RealtimeOptions rt;
    rt.fifo_priority = realtime_priority_;
    rt.lock_memory = false;  // process-wide: the component's lock_memory decides it for the manager
    const binloc::rt::RealtimeStatus granted = binloc::rt::applyRealtime(rt);
    if (!granted.warnings.empty()) NODELET_WARN("AudioCaptureNodelet: capture thread: %s", granted.warnings.c_str());
    const CaptureConfig& c = capture_->config();
    const size_t samples = static_cast<size_t>(c.chunk_frames) * capture_->outputChannels();
    double backoff = backoff_min_;
    while (!stop_) {
      if (!capture_->isOpen()) {
        std::string why;
        const AlsaCapture::OpenStatus status = capture_->open(&why);
        if (status != AlsaCapture::OpenStatus::kOk) {
          reportError(
              why + (status == AlsaCapture::OpenStatus::kUnsupported ? " (fix sample_rate/format/channels)" : ""),
              backoff);
          waitFor(backoff);
          backoff = std::min(2.0 * backoff, backoff_max_);
          continue;
        }
        backoff = backoff_min_;
        NODELET_INFO(
            "AudioCaptureNodelet: capturing from '%s': %s, %u Hz, %u channels, chunk %u, "
            "period %u, buffer %u frames",
            c.device.c_str(), audio::formatName(c.format), c.rate, c.channels, c.chunk_frames, capture_->periodFrames(),
            capture_->bufferFrames());
        setState("capturing", false);
        snapshotDevice();
      }
      binloc_msgs::BinauralAudioPtr msg = boost::make_shared<binloc_msgs::BinauralAudio>();
      msg->samples.resize(samples);
      ChunkInfo info;
      std::string why;
      const AlsaCapture::ReadStatus status = capture_->read(msg->samples.data(), &info, stop_, &why);
      if (status == AlsaCapture::ReadStatus::kStopped) break;
      if (status == AlsaCapture::ReadStatus::kDeviceLost) {
        capture_->close();
        reportError("device lost: " + why + "; reopening", 0.0);
        continue;
      }
      // The capture time in ROS time, from one reading of both clocks.
      const int64_t mono_before = binloc::rt::monotonicNowNs();
      const ros::Time ros_now = ros::Time::now();
      const int64_t mono_now = (mono_before + binloc::rt::monotonicNowNs()) / 2;
      if (ros_now.isZero()) {  // simulated time before the first /clock: no stamp to give
        NODELET_WARN_THROTTLE(5.0,
                              "AudioCaptureNodelet: ROS time is not running yet (use_sim_time without "
                              "/clock?); dropping audio");
        continue;
      }
      msg->header.stamp.fromNSec(
          static_cast<uint64_t>(audio::toOtherClockNs(info.first_sample_ns, mono_now, ros_now.toNSec())));
      msg->header.frame_id = frame_id_;
      msg->sample_rate = c.rate;
      msg->channel_count = static_cast<uint32_t>(capture_->outputChannels());
      msg->channel_names = channel_names_;
      msg->first_sample_index = info.first_index;
      msg->xrun_count = info.discontinuities;
      pub_.publish(msg);  // never modified after this line
      // Capture-to-publish latency: from the capture of the chunk's last frame to now.
      const int64_t last_frame_ns = info.first_sample_ns + std::llround((c.chunk_frames - 1) * 1e9 / c.rate);
      recordChunk((binloc::rt::monotonicNowNs() - last_frame_ns) * 1e-6, info.discontinuities);
    }
  }

  void waitFor(double seconds) {
    std::unique_lock<std::mutex> lock(wake_mutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stop_.load(); });
  }

  void setState(const std::string& state, bool error) {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    state_ = state;
    state_is_error_ = error;
  }

  // Logs an error once per distinct message (a device that stays missing does not flood the log).
  void reportError(const std::string& why, double retry_in) {
    std::string state = why;
    if (retry_in > 0.0) state += "; retrying in " + std::to_string(retry_in).substr(0, 4) + " s";
    {
      std::lock_guard<std::mutex> lock(stats_mutex_);
      state_ = state;
      state_is_error_ = true;
      last_error_ = why;
      if (why == logged_error_) return;
      logged_error_ = why;
    }
    NODELET_ERROR("AudioCaptureNodelet: %s", state.c_str());
  }

  // The capture thread's view of the device, copied for the diagnostics thread.
  void snapshotDevice() {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    device_.period_frames = capture_->periodFrames();
    device_.buffer_frames = capture_->bufferFrames();
    device_.overruns = capture_->overruns();
    device_.suspends = capture_->suspends();
    device_.reopens = capture_->reopens();
    device_.last_fault = capture_->lastFault();
  }

  void recordChunk(double latency_ms, uint32_t discontinuities) {
    if (discontinuities != device_.overruns + device_.suspends + device_.reopens) snapshotDevice();
    std::lock_guard<std::mutex> lock(stats_mutex_);
    ++chunks_;
    latencies_ms_.add(latency_ms);
    logged_error_.clear();
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    const CaptureConfig& c = capture_->config();
    const ros::WallTime now = ros::WallTime::now();
    const double dt = last_diag_.isZero() ? 0.0 : (now - last_diag_).toSec();
    const double rate = dt > 0.0 ? (chunks_ - last_chunks_) / dt : 0.0;
    const uint32_t faults = device_.overruns + device_.suspends + device_.reopens;
    if (state_is_error_) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, state_);
    } else if (faults != last_faults_) {
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "capturing; samples lost: " + device_.last_fault);
    } else {
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, state_);
    }
    stat.add("device", c.device);
    stat.add("format", audio::formatName(c.format));
    stat.add("sample rate (Hz)", c.rate);
    stat.add("device channels", c.channels);
    stat.add("chunk (frames)", c.chunk_frames);
    stat.add("period (frames)", device_.period_frames);
    stat.add("buffer (frames)", device_.buffer_frames);
    stat.add("publish rate (Hz)", rate);
    stat.add("expected rate (Hz)", static_cast<double>(c.rate) / c.chunk_frames);
    stat.add("chunks published", chunks_);
    stat.add("overruns", device_.overruns);
    stat.add("suspends", device_.suspends);
    stat.add("reopens", device_.reopens);
    stat.add("last fault", device_.last_fault);
    stat.add("last error", last_error_);
    if (latencies_ms_.count() > 0) {
      stat.add("capture-to-publish latency p50 (ms)", latencies_ms_.percentile(0.5));
      stat.add("capture-to-publish latency p99 (ms)", latencies_ms_.percentile(0.99));
    }
    last_diag_ = now;
    last_chunks_ = chunks_;
    last_faults_ = faults;
  }

  std::unique_ptr<AlsaCapture> capture_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::Publisher pub_;
  ros::WallTimer diag_timer_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  std::string frame_id_;
  std::vector<std::string> channel_names_;
  double backoff_min_ = 0.1, backoff_max_ = 5.0;
  int realtime_priority_ = 0;

  std::mutex stats_mutex_;  // guards what follows (capture thread vs. diagnostics)
  std::string state_ = "starting", last_error_, logged_error_;
  bool state_is_error_ = false;
  uint64_t chunks_ = 0, last_chunks_ = 0;
  uint32_t last_faults_ = 0;
  ros::WallTime last_diag_;
  binloc::rt::RollingPercentiles latencies_ms_{1000};  // the last 10 s of 10 ms chunks
  struct {
    unsigned period_frames = 0, buffer_frames = 0;
    uint32_t overruns = 0, suspends = 0, reopens = 0;
    std::string last_fault;
  } device_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::AudioCaptureNodelet, nodelet::Nodelet)

#include "binloc_drivers/audio/alsa_capture.h"

#include <cerrno>
#include <string>

#include "binloc/rt/clock.h"
#include "binloc_drivers/audio/alsa_format.h"
#include "binloc_drivers/audio/capture_clock.h"

namespace binloc_drivers {
namespace audio {
namespace {

using binloc::rt::monotonicNowNs;

constexpr int kWaitMs = 50;  // bound on how long a stop request waits

// The error a read would return in this state (snd_pcm_wait does not say it when it wakes).
int stateError(snd_pcm_t* pcm) {
  switch (snd_pcm_state(pcm)) {
    case SND_PCM_STATE_XRUN:
      return -EPIPE;
    case SND_PCM_STATE_SUSPENDED:
      return -ESTRPIPE;
    case SND_PCM_STATE_DISCONNECTED:
      return -ENODEV;
    default:
      return 0;
  }
}

}  // namespace

AlsaCapture::AlsaCapture(const CaptureConfig& config) : config_(config), map_(config.channel_map) {
  if (map_.empty()) {
    for (unsigned c = 0; c < config.channels; ++c) map_.push_back(c);
  }
  frame_bytes_ = config.channels * bytesPerSample(config.format);
  raw_.resize(static_cast<size_t>(config.chunk_frames) * frame_bytes_);
}

AlsaCapture::~AlsaCapture() { close(); }

std::string AlsaCapture::validate(const CaptureConfig& c) {
  if (c.rate == 0 || c.channels == 0 || c.chunk_frames == 0) {
    return "sample_rate, channels and chunk_frames must be > 0";
  }
  for (unsigned m : c.channel_map) {
    if (m >= c.channels) {
      return "channel_map entry " + std::to_string(m) + " is not a device channel (the device is opened with " +
             std::to_string(c.channels) + " channels: 0.." + std::to_string(c.channels - 1) + ")";
    }
  }
  if (c.device_timeout_s <= 0.0) return "device_timeout must be > 0";
  return "";
}

std::string AlsaCapture::capabilities(snd_pcm_hw_params_t* any) const {
  unsigned rate_min = 0, rate_max = 0, ch_min = 0, ch_max = 0;
  snd_pcm_hw_params_get_rate_min(any, &rate_min, nullptr);
  snd_pcm_hw_params_get_rate_max(any, &rate_max, nullptr);
  snd_pcm_hw_params_get_channels_min(any, &ch_min);
  snd_pcm_hw_params_get_channels_max(any, &ch_max);
  std::string formats;
  for (int f = 0; f <= SND_PCM_FORMAT_LAST; ++f) {
    const auto format = static_cast<snd_pcm_format_t>(f);
    if (snd_pcm_format_name(format) != nullptr && snd_pcm_hw_params_test_format(pcm_, any, format) == 0) {
      formats += (formats.empty() ? "" : " ") + std::string(snd_pcm_format_name(format));
    }
  }
  return "it supports rates " + std::to_string(rate_min) + "-" + std::to_string(rate_max) + " Hz, " +
         std::to_string(ch_min) + "-" + std::to_string(ch_max) + " channels, formats " +
         (formats.empty() ? "none" : formats) + "; binloc reads " + supportedFormatNames();
}

AlsaCapture::OpenStatus AlsaCapture::open(std::string* message) {
  close();
  int err = snd_pcm_open(&pcm_, config_.device.c_str(), SND_PCM_STREAM_CAPTURE, SND_PCM_NONBLOCK);
  if (err < 0) {
    pcm_ = nullptr;
    *message = "cannot open ALSA capture device '" + config_.device + "': " + snd_strerror(err) +
               " (is it plugged in? `arecord -L` lists devices; for the fake card: is its producer running, and "
               "ALSA_CONFIG_PATH=$BINLOC_ALSA_CONFIG_PATH set?)";
    return OpenStatus::kDeviceMissing;
  }
  OpenStatus status = OpenStatus::kOk;
  *message = configure(&status);
  if (status != OpenStatus::kOk) {
    close();
    return status;
  }
  if (started_once_) {
    ++reopens_;
    resync_ = true;
    last_fault_ = "device reopened";
  }
  started_once_ = true;
  return OpenStatus::kOk;
}

std::string AlsaCapture::configure(OpenStatus* status) {
  const std::string dev = "device '" + config_.device + "' ";
  snd_pcm_hw_params_t* hw = nullptr;
  snd_pcm_hw_params_alloca(&hw);
  int err = snd_pcm_hw_params_any(pcm_, hw);
  if (err < 0) {
    *status = OpenStatus::kDeviceMissing;
    return dev + "gives no hardware parameters: " + snd_strerror(err);
  }
  snd_pcm_hw_params_t* any = nullptr;
  snd_pcm_hw_params_alloca(&any);
  snd_pcm_hw_params_copy(any, hw);
  // Unsupported rate, format or channel count: say what the device can do.
  std::string refused;
  if (snd_pcm_hw_params_set_access(pcm_, hw, SND_PCM_ACCESS_RW_INTERLEAVED) < 0) {
    refused = "interleaved read access";
  } else if (snd_pcm_hw_params_set_format(pcm_, hw, alsaFormat(config_.format)) < 0) {
    refused = std::string("format ") + formatName(config_.format);
  } else if (snd_pcm_hw_params_set_channels(pcm_, hw, config_.channels) < 0) {
    refused = std::to_string(config_.channels) + " channels";
  } else if (snd_pcm_hw_params_set_rate_resample(pcm_, hw, 0) < 0 ||
             snd_pcm_hw_params_set_rate(pcm_, hw, config_.rate, 0) < 0) {
    // No resampling behind our back: the timestamps and the index assume the configured rate.
    refused = "a rate of " + std::to_string(config_.rate) + " Hz";
  }
  if (!refused.empty()) {
    *status = OpenStatus::kUnsupported;
    return dev + "cannot capture " + refused + ": " + capabilities(any);
  }
  snd_pcm_uframes_t period = config_.period_frames ? config_.period_frames : config_.chunk_frames;
  snd_pcm_uframes_t buffer = config_.buffer_frames ? config_.buffer_frames : 8 * period;
  int dir = 0;
  if (snd_pcm_hw_params_set_period_size_near(pcm_, hw, &period, &dir) < 0 ||
      snd_pcm_hw_params_set_buffer_size_near(pcm_, hw, &buffer) < 0 || (err = snd_pcm_hw_params(pcm_, hw)) < 0) {
    *status = OpenStatus::kUnsupported;
    return dev + "refuses a period of " + std::to_string(period) + " and a buffer of " + std::to_string(buffer) +
           " frames: " + snd_strerror(err);
  }
  period_frames_ = static_cast<unsigned>(period);
  buffer_frames_ = static_cast<unsigned>(buffer);
  if (buffer_frames_ < 2 * config_.chunk_frames) {
    *status = OpenStatus::kUnsupported;
    return dev + "gave a buffer of " + std::to_string(buffer_frames_) + " frames, less than two chunks of " +
           std::to_string(config_.chunk_frames) + ": raise buffer_frames or lower chunk_frames";
  }
  snd_pcm_sw_params_t* sw = nullptr;
  snd_pcm_sw_params_alloca(&sw);
  snd_pcm_sw_params_current(pcm_, sw);
  // Wake once per chunk; stamp the status in CLOCK_MONOTONIC; overrun when the buffer is full.
  if (snd_pcm_sw_params_set_avail_min(pcm_, sw, config_.chunk_frames) < 0 ||
      snd_pcm_sw_params_set_start_threshold(pcm_, sw, 1) < 0 ||
      snd_pcm_sw_params_set_stop_threshold(pcm_, sw, buffer) < 0 ||
      snd_pcm_sw_params_set_tstamp_mode(pcm_, sw, SND_PCM_TSTAMP_ENABLE) < 0 ||
      snd_pcm_sw_params_set_tstamp_type(pcm_, sw, SND_PCM_TSTAMP_TYPE_MONOTONIC) < 0 ||
      (err = snd_pcm_sw_params(pcm_, sw)) < 0) {
    *status = OpenStatus::kUnsupported;
    return dev + "refuses the software parameters (avail_min, monotonic timestamps): " + snd_strerror(err);
  }
  if ((err = snd_pcm_prepare(pcm_)) < 0 || (err = snd_pcm_start(pcm_)) < 0) {
    *status = OpenStatus::kDeviceMissing;
    return dev + "cannot start: " + snd_strerror(err);
  }
  *status = OpenStatus::kOk;
  return "";
}

void AlsaCapture::close() {
  if (pcm_ != nullptr) {
    snd_pcm_close(pcm_);
    pcm_ = nullptr;
  }
}

bool AlsaCapture::restart(std::string* error) {
  int err = snd_pcm_prepare(pcm_);
  if (err >= 0) err = snd_pcm_start(pcm_);
  if (err < 0) {
    *error = "cannot restart device '" + config_.device + "' after " + last_fault_ + ": " + snd_strerror(err);
    return false;
  }
  resync_ = true;
  return true;
}

AlsaCapture::ReadStatus AlsaCapture::read(float* out, ChunkInfo* info, const std::atomic<bool>& stop,
                                          std::string* error) {
  const size_t chunk = config_.chunk_frames;
  size_t got = 0;
  int64_t last_data_ns = monotonicNowNs();
  while (got < chunk) {
    if (stop.load(std::memory_order_relaxed)) return ReadStatus::kStopped;
    // Read whole chunks only: a partial read would leave the read position off the avail_min
    // grid, and every later wake-up would come that much late (the lag grows by what the
    // partial reads took, chunk after chunk).
    snd_pcm_sframes_t r = snd_pcm_avail_update(pcm_);
    if (r >= 0 && stateError(pcm_) < 0) r = stateError(pcm_);
    if (r >= 0 && static_cast<size_t>(r) < chunk - got) {
      const int w = snd_pcm_wait(pcm_, kWaitMs);
      if (w > 0) continue;
      if (w == 0) {
        if (monotonicNowNs() - last_data_ns > static_cast<int64_t>(config_.device_timeout_s * 1e9)) {
          *error =
              "no data from device '" + config_.device + "' for " + std::to_string(config_.device_timeout_s) + " s";
          return ReadStatus::kDeviceLost;
        }
        continue;
      }
      r = w;
    } else if (r >= 0) {
      r = snd_pcm_readi(pcm_, raw_.data() + got * frame_bytes_, chunk - got);
      if (r > 0) {
        got += static_cast<size_t>(r);
        last_data_ns = monotonicNowNs();
        in_suspend_ = false;
        continue;
      }
      if (r == 0 || r == -EAGAIN) continue;
    }
    if (r == -EPIPE) {
      // Overrun: the frames of this partial chunk and those the device dropped are lost alike.
      ++overruns_;
      last_fault_ = "overrun (-EPIPE)";
      got = 0;
      if (!restart(error)) return ReadStatus::kDeviceLost;
      last_data_ns = monotonicNowNs();
      continue;
    }
    if (r == -ESTRPIPE) {
      if (!in_suspend_) {
        ++suspends_;
        in_suspend_ = true;
        last_fault_ = "suspend (-ESTRPIPE)";
      }
      got = 0;
      const int err = snd_pcm_resume(pcm_);
      if (err == -EAGAIN || (err == 0 && snd_pcm_state(pcm_) == SND_PCM_STATE_SUSPENDED)) {
        binloc::rt::sleepForNs(10000000);  // still suspended: try again
        continue;
      }
      // Back (or unable to resume): restart the stream, so that frames buffered before the
      // suspension do not end up in a chunk stamped as if it were contiguous.
      if (!restart(error)) return ReadStatus::kDeviceLost;
      last_data_ns = monotonicNowNs();
      continue;
    }
    *error = "reading device '" + config_.device + "' failed: " + snd_strerror(static_cast<int>(r));
    return ReadStatus::kDeviceLost;
  }

  // Stamp: the status taken right after the read sees `delay` more frames captured since.
  snd_pcm_status_t* status = nullptr;
  snd_pcm_status_alloca(&status);
  int64_t first_ns = 0;
  if (snd_pcm_status(pcm_, status) == 0) {
    snd_htimestamp_t ts{};
    snd_pcm_status_get_htstamp(status, &ts);
    const int64_t status_ns = static_cast<int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
    first_ns = firstSampleTimeNs(status_ns, snd_pcm_status_get_delay(status), chunk, config_.rate);
  } else {  // no status: the chunk ended about now
    first_ns = firstSampleTimeNs(monotonicNowNs(), 0, chunk, config_.rate);
  }
  if (resync_ && next_time_ns_ != 0) next_index_ += framesLost(next_time_ns_, first_ns, config_.rate);
  resync_ = false;
  info->first_index = next_index_;
  info->first_sample_ns = first_ns;
  info->discontinuities = overruns_ + suspends_ + reopens_;
  next_index_ += chunk;
  next_time_ns_ = first_ns + static_cast<int64_t>(chunk * 1e9 / config_.rate);
  convertToFloat(config_.format, raw_.data(), chunk, config_.channels, map_, out);
  return ReadStatus::kChunk;
}

}  // namespace audio
}  // namespace binloc_drivers

// AlsaCapture: reads fixed-length chunks from an ALSA capture device through snd_pcm_* (RW
// interleaved, non-blocking reads with snd_pcm_wait), converts them to float32, stamps them with
// the capture time of their first frame and keeps a running frame index. ROS-free: the
// AudioCaptureNodelet is a thin shell around it.
//
// Faults it handles itself:
//  - overrun (-EPIPE): snd_pcm_prepare + snd_pcm_start, counted;
//  - suspend (-ESTRPIPE): snd_pcm_resume until the device is back (prepare if it cannot
//    resume), counted;
//  - no data for device_timeout_s, or any other read error (ENODEV, EBADFD, EIO): reported as
//    a lost device; the caller closes and reopens (with back-off).
// Frame index: first_index counts device frames since the first open, and jumps over the frames
// lost in a discontinuity (overrun, suspend, reopen), estimated from the capture timestamps
// (framesLost): a consumer sees a gap in first_sample_index and a larger discontinuity count.
#pragma once

#include <alsa/asoundlib.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "binloc_drivers/audio/sample_format.h"

namespace binloc_drivers {
namespace audio {

struct CaptureConfig {
  std::string device = "default";
  unsigned rate = 44100;
  unsigned channels = 2;  // channels opened on the device
  SampleFormat format = SampleFormat::kS16LE;
  unsigned chunk_frames = 441;        // the published block
  unsigned period_frames = 0;         // 0: one chunk
  unsigned buffer_frames = 0;         // 0: eight periods
  std::vector<unsigned> channel_map;  // published channel i = device channel map[i]; empty: all
  double device_timeout_s = 1.0;      // no data for this long = device lost
};

struct ChunkInfo {
  uint64_t first_index = 0;      // device frame index of the chunk's first frame
  int64_t first_sample_ns = 0;   // its capture time, CLOCK_MONOTONIC
  uint32_t discontinuities = 0;  // overruns + suspends + reopens since the first open
};

class AlsaCapture {
 public:
  enum class OpenStatus { kOk, kDeviceMissing, kUnsupported };
  enum class ReadStatus { kChunk, kStopped, kDeviceLost };

  explicit AlsaCapture(const CaptureConfig& config);
  ~AlsaCapture();
  AlsaCapture(const AlsaCapture&) = delete;
  AlsaCapture& operator=(const AlsaCapture&) = delete;

  // Checks the configuration itself (no device): returns "" or a one-line reason.
  static std::string validate(const CaptureConfig& config);

  // Opens, configures and starts the device. kUnsupported: the device cannot do the configured
  // rate, format or channel count (the message lists what it supports); kDeviceMissing: it
  // cannot be opened. *message gets a one-line reason.
  OpenStatus open(std::string* message);
  void close();
  bool isOpen() const { return pcm_ != nullptr; }

  // Reads one chunk of chunk_frames x channel_map.size() floats into `out`. Returns kStopped
  // as soon as `stop` is set (within ~50 ms), kDeviceLost with *error on failure.
  ReadStatus read(float* out, ChunkInfo* info, const std::atomic<bool>& stop, std::string* error);

  const CaptureConfig& config() const { return config_; }
  size_t outputChannels() const { return map_.size(); }
  unsigned periodFrames() const { return period_frames_; }
  unsigned bufferFrames() const { return buffer_frames_; }
  uint32_t overruns() const { return overruns_; }
  uint32_t suspends() const { return suspends_; }
  uint32_t reopens() const { return reopens_; }
  const std::string& lastFault() const { return last_fault_; }

 private:
  std::string configure(OpenStatus* status);
  std::string capabilities(snd_pcm_hw_params_t* any) const;
  bool restart(std::string* error);

  CaptureConfig config_;
  std::vector<unsigned> map_;
  snd_pcm_t* pcm_ = nullptr;
  size_t frame_bytes_ = 0;
  std::vector<unsigned char> raw_;
  unsigned period_frames_ = 0, buffer_frames_ = 0;
  // Frame accounting across discontinuities.
  bool started_once_ = false;
  bool resync_ = false;  // a discontinuity happened: re-estimate the index
  bool in_suspend_ = false;
  uint64_t next_index_ = 0;
  int64_t next_time_ns_ = 0;  // capture time of next_index_ had nothing been lost
  uint32_t overruns_ = 0, suspends_ = 0, reopens_ = 0;
  std::string last_fault_;
};

}  // namespace audio
}  // namespace binloc_drivers

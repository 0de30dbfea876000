// The shared-memory ring between the fake sound card (the ALSA ioplug plugin, reader) and its
// producer (FakeAudioDevice, writer). ROS-free, no allocation after open.
//
// Model: the segment is one sound card whose ADC started at `epoch_ns` (CLOCK_MONOTONIC). Device
// frame m is captured at epoch_ns + m / rate; the producer writes frames ahead of that clock
// (ring frame index = device frame index), the plugin hands frame m to the application once the
// clock has passed it. So the card, not the producer, keeps time, exactly as a real ADC does; a
// producer that is late does not slow the card down, its missing frames come out as silence
// (counted in underrun_frames). Samples are stored in the card's format and copied byte for byte:
// the capture path is bit exact.
//
// Concurrency: one writer process, one reader process. Plain fields are written once before
// `magic` is published (release) and never change; the rest are lock-free atomics (static_assert
// below), which is what makes them valid across processes.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>

#include "binloc_drivers/audio/sample_format.h"

namespace binloc_drivers {
namespace audio {

constexpr uint32_t kFakeAudioMagic = 0x41464c42;  // "BLFA"
constexpr uint32_t kFakeAudioVersion = 1;
// Samples start one page into the segment.
constexpr size_t kFakeAudioDataOffset = 4096;

struct FakeAudioHeader {
  std::atomic<uint32_t> magic;  // published last by the writer
  uint32_t version;
  uint32_t format;  // SampleFormat
  uint32_t rate;
  uint32_t channels;
  uint32_t capacity_frames;
  int64_t epoch_ns;      // CLOCK_MONOTONIC time of device frame 0
  int32_t producer_pid;  // the process feeding the card (for tools and benchmarks)
  // Device frames [written_frames - capacity_frames, written_frames) hold valid samples.
  std::atomic<uint64_t> written_frames;
  // The card's clock stands still in [stall_begin_ns, stall_end_ns) and then jumps to the true
  // time: the application sees no data, then more than its buffer holds, i.e. an overrun.
  std::atomic<int64_t> stall_begin_ns;
  std::atomic<int64_t> stall_end_ns;
  // The card is suspended (power management) in [suspend_begin_ns, suspend_end_ns): -ESTRPIPE.
  std::atomic<int64_t> suspend_begin_ns;
  std::atomic<int64_t> suspend_end_ns;
  // Frames the card delivered as silence because the producer had not written them in time.
  std::atomic<uint64_t> underrun_frames;
  // One past the last device frame the card handed to an application (for the producer's logs).
  std::atomic<uint64_t> delivered_frames;
  // 1 while the producer runs; 0 once it has gone (the card is unplugged).
  std::atomic<uint32_t> alive;
};
static_assert(sizeof(FakeAudioHeader) <= kFakeAudioDataOffset, "header must fit in one page");
static_assert(std::atomic<uint64_t>::is_always_lock_free && std::atomic<int64_t>::is_always_lock_free,
              "cross-process atomics must be lock free");

// Number of device frames whose capture time is <= t_ns (0 before the epoch).
uint64_t framesAt(int64_t epoch_ns, uint32_t rate, int64_t t_ns);
// Bytes of the whole segment for a ring of this many frames.
size_t segmentBytes(SampleFormat format, uint32_t channels, uint32_t capacity_frames);

// The reader side, used by the ALSA plugin: maps an existing segment.
class FakeAudioRingReader {
 public:
  FakeAudioRingReader() = default;
  ~FakeAudioRingReader();
  FakeAudioRingReader(const FakeAudioRingReader&) = delete;
  FakeAudioRingReader& operator=(const FakeAudioRingReader&) = delete;

  // Maps the segment `name` (POSIX shm name, "/..."). Returns 0, or a negative errno with a
  // one-line reason in *why (-ENODEV when no producer has created it).
  int open(const std::string& name, std::string* why);
  bool isOpen() const { return header_ != nullptr; }
  const FakeAudioHeader& header() const { return *header_; }
  FakeAudioHeader& header() { return *header_; }
  SampleFormat format() const { return static_cast<SampleFormat>(header_->format); }
  size_t frameBytes() const { return frame_bytes_; }

  // Copies device frames [first, first + frames) into dst (interleaved, card format). Frames the
  // producer has not written yet, or has already overwritten, come out as zeros and are
  // counted in underrun_frames. Returns the number of such frames.
  size_t copyFrames(uint64_t first, size_t frames, void* dst);

 private:
  FakeAudioHeader* header_ = nullptr;
  unsigned char* data_ = nullptr;
  size_t map_bytes_ = 0;
  size_t frame_bytes_ = 0;
};

}  // namespace audio
}  // namespace binloc_drivers

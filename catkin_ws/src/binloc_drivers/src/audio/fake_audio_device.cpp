#include "binloc_drivers/audio/fake_audio_device.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <new>

#include "binloc/rt/clock.h"

namespace binloc_drivers {
namespace audio {

using binloc::rt::monotonicNowNs;

FakeAudioDevice::FakeAudioDevice(const FakeAudioConfig& config) : config_(config) {
  if (config.shm_name.size() < 2 || config.shm_name[0] != '/' || config.shm_name.find('/', 1) != std::string::npos) {
    throw std::runtime_error("fake audio device: shm name '" + config.shm_name +
                             "' must be '/' followed by a name without '/'");
  }
  if (config.rate < 8000 || config.rate > 384000 || config.channels < 1 || config.channels > 64) {
    throw std::runtime_error("fake audio device: rate " + std::to_string(config.rate) + " Hz and channels " +
                             std::to_string(config.channels) + " must be in [8000, 384000] and [1, 64]");
  }
  const double capacity = std::ceil(config.ring_seconds * config.rate);
  if (!(capacity >= 1024 && capacity <= (1u << 26))) {
    throw std::runtime_error("fake audio device: ring_seconds gives a ring of " + std::to_string(capacity) +
                             " frames; use 1024 to 2^26");
  }
  frame_bytes_ = config.channels * bytesPerSample(config.format);
  const auto capacity_frames = static_cast<uint32_t>(capacity);
  map_bytes_ = segmentBytes(config.format, config.channels, capacity_frames);

  shm_unlink(config.shm_name.c_str());  // a stale segment of a producer that crashed
  const int fd = shm_open(config.shm_name.c_str(), O_CREAT | O_EXCL | O_RDWR, 0600);
  if (fd < 0) {
    throw std::runtime_error("fake audio device: cannot create shared memory '" + config.shm_name +
                             "': " + strerror(errno));
  }
  if (ftruncate(fd, static_cast<off_t>(map_bytes_)) < 0) {
    const int err = errno;
    close(fd);
    shm_unlink(config.shm_name.c_str());
    throw std::runtime_error("fake audio device: cannot size shared memory '" + config.shm_name + "' to " +
                             std::to_string(map_bytes_) + " bytes: " + strerror(err));
  }
  void* map = mmap(nullptr, map_bytes_, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (map == MAP_FAILED) {
    const int err = errno;
    shm_unlink(config.shm_name.c_str());
    throw std::runtime_error("fake audio device: cannot map shared memory: " + std::string(strerror(err)));
  }
  // ftruncate zero-fills: every atomic starts at 0, the ring holds silence.
  header_ = new (map) FakeAudioHeader;
  data_ = static_cast<unsigned char*>(map) + kFakeAudioDataOffset;
  header_->version = kFakeAudioVersion;
  header_->format = static_cast<uint32_t>(config.format);
  header_->rate = config.rate;
  header_->channels = config.channels;
  header_->capacity_frames = capacity_frames;
  header_->epoch_ns = monotonicNowNs();
  header_->producer_pid = static_cast<int32_t>(getpid());
  header_->alive.store(1, std::memory_order_relaxed);
  header_->magic.store(kFakeAudioMagic, std::memory_order_release);
}

FakeAudioDevice::~FakeAudioDevice() {
  header_->alive.store(0, std::memory_order_release);
  munmap(header_, map_bytes_);
  shm_unlink(config_.shm_name.c_str());
}

uint64_t FakeAudioDevice::deviceFrame() const { return framesAt(header_->epoch_ns, header_->rate, monotonicNowNs()); }

size_t FakeAudioDevice::framesDue(size_t lead_frames) {
  const uint64_t now = deviceFrame();
  const uint64_t written = writtenFrames();
  if (written < now) {
    missed_frames_ += now - written;
    writeBytes(nullptr, static_cast<size_t>(now - written));
  }
  const uint64_t target = now + lead_frames;
  return static_cast<size_t>(target - std::min(target, writtenFrames()));
}

size_t FakeAudioDevice::write(const void* interleaved, size_t frames) { return writeBytes(interleaved, frames); }

size_t FakeAudioDevice::writeSilence(size_t frames) { return writeBytes(nullptr, frames); }

size_t FakeAudioDevice::writeBytes(const void* interleaved, size_t frames) {
  const uint64_t capacity = header_->capacity_frames;
  const uint64_t written = writtenFrames();
  // The card may still deliver frames up to half a ring behind its clock (the plugin limits an
  // application's buffer to a quarter of the ring), so never write past clock + capacity / 2.
  const uint64_t limit = deviceFrame() + capacity / 2;
  const uint64_t n = std::min<uint64_t>(frames, limit > written ? limit - written : 0);
  const auto* in = static_cast<const unsigned char*>(interleaved);
  for (uint64_t done = 0; done < n;) {
    const uint64_t slot = (written + done) % capacity;
    const uint64_t part = std::min(n - done, capacity - slot);
    unsigned char* dst = data_ + slot * frame_bytes_;
    if (in != nullptr) {
      memcpy(dst, in + done * frame_bytes_, part * frame_bytes_);
    } else {
      memset(dst, 0, part * frame_bytes_);
    }
    done += part;
  }
  header_->written_frames.store(written + n, std::memory_order_release);
  return static_cast<size_t>(n);
}

void FakeAudioDevice::stall(double seconds) {
  const int64_t now = monotonicNowNs();
  header_->stall_begin_ns.store(now, std::memory_order_relaxed);
  header_->stall_end_ns.store(now + static_cast<int64_t>(seconds * 1e9), std::memory_order_release);
}

void FakeAudioDevice::suspend(double seconds) {
  const int64_t now = monotonicNowNs();
  header_->suspend_begin_ns.store(now, std::memory_order_relaxed);
  header_->suspend_end_ns.store(now + static_cast<int64_t>(seconds * 1e9), std::memory_order_release);
}

}  // namespace audio
}  // namespace binloc_drivers

#include "binloc_drivers/audio/fake_audio_ring.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace binloc_drivers {
namespace audio {

uint64_t framesAt(int64_t epoch_ns, uint32_t rate, int64_t t_ns) {
  if (t_ns <= epoch_ns) return 0;
  // 128-bit product: (t - epoch) * rate overflows 64 bits after about 6 days at 48 kHz.
  const unsigned __int128 product = static_cast<unsigned __int128>(t_ns - epoch_ns) * rate;
  return static_cast<uint64_t>(product / 1000000000u);
}

size_t segmentBytes(SampleFormat format, uint32_t channels, uint32_t capacity_frames) {
  return kFakeAudioDataOffset + static_cast<size_t>(capacity_frames) * channels * bytesPerSample(format);
}

FakeAudioRingReader::~FakeAudioRingReader() {
  if (header_ != nullptr) munmap(header_, map_bytes_);
}

int FakeAudioRingReader::open(const std::string& name, std::string* why) {
  const int fd = shm_open(name.c_str(), O_RDWR, 0);
  if (fd < 0) {
    const int err = errno;
    *why = "no fake audio producer: shared memory '" + name + "' " +
           (err == ENOENT ? std::string("does not exist (start the fake audio device first)")
                          : std::string("cannot be opened: ") + strerror(err));
    return err == ENOENT ? -ENODEV : -err;
  }
  struct stat st {};
  if (fstat(fd, &st) < 0 || static_cast<size_t>(st.st_size) < kFakeAudioDataOffset) {
    close(fd);
    *why = "shared memory '" + name + "' is too small to be a fake audio device";
    return -ENODEV;
  }
  void* map = mmap(nullptr, static_cast<size_t>(st.st_size), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (map == MAP_FAILED) {
    *why = "cannot map shared memory '" + name + "': " + strerror(errno);
    return -ENODEV;
  }
  auto* header = static_cast<FakeAudioHeader*>(map);
  SampleFormat format{};
  const bool valid = header->magic.load(std::memory_order_acquire) == kFakeAudioMagic &&
                     header->version == kFakeAudioVersion && header->channels > 0 && header->rate > 0 &&
                     header->capacity_frames > 0 && formatFromCode(header->format, &format) &&
                     segmentBytes(format, header->channels, header->capacity_frames) <= static_cast<size_t>(st.st_size);
  if (!valid) {
    munmap(map, static_cast<size_t>(st.st_size));
    *why = "shared memory '" + name + "' is not a fake audio device of version " + std::to_string(kFakeAudioVersion) +
           " (or is still being created)";
    return -ENODEV;
  }
  header_ = header;
  map_bytes_ = static_cast<size_t>(st.st_size);
  data_ = static_cast<unsigned char*>(map) + kFakeAudioDataOffset;
  frame_bytes_ = header->channels * bytesPerSample(format);
  return 0;
}

size_t FakeAudioRingReader::copyFrames(uint64_t first, size_t frames, void* dst) {
  auto* out = static_cast<unsigned char*>(dst);
  const uint64_t capacity = header_->capacity_frames;
  const uint64_t written = header_->written_frames.load(std::memory_order_acquire);
  // Available: [written - capacity, written). Everything else is silence.
  const uint64_t valid_begin = written > capacity ? written - capacity : 0;
  const uint64_t end = first + frames;
  // The part we can copy, [copy_begin, copy_end), within [first, end).
  const uint64_t copy_begin = std::min(std::max(first, valid_begin), end);
  const uint64_t copy_end = std::max(copy_begin, std::min(end, written));
  for (uint64_t m = copy_begin; m < copy_end;) {
    const uint64_t slot = m % capacity;
    const uint64_t n = std::min(copy_end - m, capacity - slot);
    memcpy(out + (m - first) * frame_bytes_, data_ + slot * frame_bytes_, n * frame_bytes_);
    m += n;
  }
  // The writer may have lapped us while we copied (only if we read a whole ring late).
  const uint64_t written_after = header_->written_frames.load(std::memory_order_acquire);
  const uint64_t safe_begin = std::clamp(written_after > capacity ? written_after - capacity : 0, copy_begin, copy_end);
  // Zero what is not valid: [first, copy_begin) read too late or too early, [copy_begin,
  // safe_begin) lapped during the copy, [copy_end, end) not yet written.
  memset(out, 0, (safe_begin - first) * frame_bytes_);
  memset(out + (copy_end - first) * frame_bytes_, 0, (end - copy_end) * frame_bytes_);
  const size_t silent = static_cast<size_t>((safe_begin - first) + (end - copy_end));
  if (silent > 0) header_->underrun_frames.fetch_add(silent, std::memory_order_relaxed);
  header_->delivered_frames.store(end, std::memory_order_relaxed);
  return silent;
}

}  // namespace audio
}  // namespace binloc_drivers

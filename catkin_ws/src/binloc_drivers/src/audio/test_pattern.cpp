#include "binloc_drivers/audio/test_pattern.h"

#include <cstring>

namespace binloc_drivers {
namespace audio {
namespace {

// splitmix64: a well-mixed 64-bit hash of the sample's position.
uint64_t hash(uint64_t frame, uint32_t channel) {
  uint64_t z = frame * 64 + channel + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

int16_t s16(uint64_t h) { return static_cast<int16_t>(h >> 48); }
int32_t s32(uint64_t h) { return static_cast<int32_t>(h >> 32); }
// 24 random bits on [-1, 1): exactly representable in float32.
float f32(uint64_t h) { return static_cast<float>(static_cast<int32_t>(h >> 40) - (1 << 23)) / (1 << 23); }

}  // namespace

void writePattern(SampleFormat format, uint32_t channels, uint64_t first_frame, size_t frames, void* out) {
  auto* bytes = static_cast<unsigned char*>(out);
  const size_t sample_bytes = bytesPerSample(format);
  for (size_t f = 0; f < frames; ++f) {
    for (uint32_t c = 0; c < channels; ++c) {
      const uint64_t h = hash(first_frame + f, c);
      unsigned char* dst = bytes + (f * channels + c) * sample_bytes;
      switch (format) {
        case SampleFormat::kS16LE: {
          const int16_t v = s16(h);
          memcpy(dst, &v, 2);
          break;
        }
        case SampleFormat::kS32LE: {
          const int32_t v = s32(h);
          memcpy(dst, &v, 4);
          break;
        }
        case SampleFormat::kFloatLE: {
          const float v = f32(h);
          memcpy(dst, &v, 4);
          break;
        }
      }
    }
  }
}

float patternValue(SampleFormat format, uint64_t frame, uint32_t channel) {
  const uint64_t h = hash(frame, channel);
  switch (format) {
    case SampleFormat::kS16LE:
      return static_cast<float>(s16(h)) / 32768.0f;
    case SampleFormat::kS32LE:
      return static_cast<float>(static_cast<double>(s32(h)) / 2147483648.0);
    case SampleFormat::kFloatLE:
      return f32(h);
  }
  return 0.0f;
}

bool findPatternFrame(SampleFormat format, uint32_t channels, const float* samples, size_t frames, uint64_t lo,
                      uint64_t hi, uint64_t* m) {
  for (uint64_t candidate = lo; candidate <= hi; ++candidate) {
    bool match = true;
    for (size_t f = 0; f < frames && match; ++f) {
      for (uint32_t c = 0; c < channels && match; ++c) {
        match = samples[f * channels + c] == patternValue(format, candidate + f, c);
      }
    }
    if (match) {
      *m = candidate;
      return true;
    }
  }
  return false;
}

}  // namespace audio
}  // namespace binloc_drivers

#include "binloc_drivers/audio/sample_format.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace binloc_drivers {
namespace audio {
namespace {

struct FormatInfo {
  SampleFormat format;
  const char* name;
  size_t bytes;
};
constexpr FormatInfo kFormats[] = {
    {SampleFormat::kS16LE, "S16_LE", 2},
    {SampleFormat::kS32LE, "S32_LE", 4},
    {SampleFormat::kFloatLE, "FLOAT_LE", 4},
};

const FormatInfo& info(SampleFormat format) {
  for (const FormatInfo& f : kFormats) {
    if (f.format == format) return f;
  }
  return kFormats[0];  // unreachable for valid enum values
}

// One conversion loop per source type, so that the per-sample work is a load and a multiply.
template <typename T>
void convert(const T* in, size_t frames, unsigned device_channels, const std::vector<unsigned>& channel_map,
             float scale, float* out) {
  const size_t out_channels = channel_map.size();
  for (size_t f = 0; f < frames; ++f) {
    const T* frame = in + f * device_channels;
    for (size_t c = 0; c < out_channels; ++c) {
      *out++ = static_cast<float>(frame[channel_map[c]]) * scale;
    }
  }
}

template <typename T>
size_t quantise(const float* in, size_t samples, T* out) {
  constexpr double kScale = -static_cast<double>(std::numeric_limits<T>::min());
  constexpr double kMax = static_cast<double>(std::numeric_limits<T>::max());
  size_t clipped = 0;
  for (size_t i = 0; i < samples; ++i) {
    double v = std::nearbyint(static_cast<double>(in[i]) * kScale);
    if (v > kMax || v < -kScale) {
      v = v > kMax ? kMax : -kScale;
      ++clipped;
    }
    out[i] = static_cast<T>(v);
  }
  return clipped;
}

}  // namespace

const char* formatName(SampleFormat format) { return info(format).name; }

bool parseFormat(const std::string& name, SampleFormat* format) {
  for (const FormatInfo& f : kFormats) {
    if (name == f.name) {
      *format = f.format;
      return true;
    }
  }
  return false;
}

std::string supportedFormatNames() {
  std::string names;
  for (const FormatInfo& f : kFormats) {
    if (!names.empty()) names += ", ";
    names += f.name;
  }
  return names;
}

bool formatFromCode(uint32_t code, SampleFormat* format) {
  for (const FormatInfo& f : kFormats) {
    if (static_cast<uint32_t>(f.format) == code) {
      *format = f.format;
      return true;
    }
  }
  return false;
}

size_t bytesPerSample(SampleFormat format) { return info(format).bytes; }

void convertToFloat(SampleFormat format, const void* in, size_t frames, unsigned device_channels,
                    const std::vector<unsigned>& channel_map, float* out) {
  switch (format) {
    case SampleFormat::kS16LE:
      convert(static_cast<const int16_t*>(in), frames, device_channels, channel_map, 1.0f / 32768.0f, out);
      break;
    case SampleFormat::kS32LE:
      // int32 -> float rounds once to the 24-bit mantissa; the power-of-two scale is exact.
      convert(static_cast<const int32_t*>(in), frames, device_channels, channel_map, 1.0f / 2147483648.0f, out);
      break;
    case SampleFormat::kFloatLE:
      convert(static_cast<const float*>(in), frames, device_channels, channel_map, 1.0f, out);
      break;
  }
}

size_t convertFromFloat(SampleFormat format, const float* in, size_t samples, void* out) {
  switch (format) {
    case SampleFormat::kS16LE:
      return quantise(in, samples, static_cast<int16_t*>(out));
    case SampleFormat::kS32LE:
      return quantise(in, samples, static_cast<int32_t*>(out));
    case SampleFormat::kFloatLE:
      memcpy(out, in, samples * sizeof(float));
      return 0;
  }
  return 0;
}

}  // namespace audio
}  // namespace binloc_drivers

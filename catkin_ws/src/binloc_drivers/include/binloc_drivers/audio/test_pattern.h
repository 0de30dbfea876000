// A deterministic test signal for the fake sound card: every sample is a pseudo-random function
// of (device frame, channel), so a consumer that knows which device frame a published sample
// is can check it bit for bit, and a lost, repeated or swapped frame or channel shows. ROS-free.
#pragma once

#include <cstddef>
#include <cstdint>

#include "binloc_drivers/audio/sample_format.h"

namespace binloc_drivers {
namespace audio {

// Writes frames [first_frame, first_frame + frames) of the pattern, interleaved, in `format`.
void writePattern(SampleFormat format, uint32_t channels, uint64_t first_frame, size_t frames, void* out);

// The float32 that binloc_msgs/BinauralAudio must carry for sample (frame, channel) of the
// pattern in `format`, computed directly from the integer (independent of convertToFloat):
// S16 x/32768 and FLOAT are exact; S32 is x/2^31 rounded once to float.
float patternValue(SampleFormat format, uint64_t frame, uint32_t channel);

// Finds the device frame m in [lo, hi] at which `frames` interleaved float frames of
// `channels` channels equal the pattern (exact comparison); returns false if none does.
bool findPatternFrame(SampleFormat format, uint32_t channels, const float* samples, size_t frames, uint64_t lo,
                      uint64_t hi, uint64_t* m);

}  // namespace audio
}  // namespace binloc_drivers

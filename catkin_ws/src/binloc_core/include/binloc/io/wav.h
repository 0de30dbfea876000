#pragma once
// Multi-channel audio buffers and WAV file reading/writing (libsndfile).
#include <cstddef>
#include <string>
#include <vector>

namespace binloc {

/// Interleaved float32 audio in [-1, 1]; for binaural audio channel 0 is the left ear.
struct AudioBuffer {
  double sample_rate = 0.0;
  int channels = 0;
  std::vector<float> samples;  ///< interleaved: frame i, channel c at samples[i * channels + c]

  size_t frames() const { return channels > 0 ? samples.size() / static_cast<size_t>(channels) : 0; }
};

/// Sample encodings that writeWav can produce.
enum class WavFormat { kInt16, kInt32, kFloat32 };

/// Reads a WAV file (int16, int32 or float32 samples; any rate and channel count) into float
/// samples. Throws std::runtime_error with one line naming the file and the problem when the
/// file is missing or unreadable, is not a WAV file, or holds no samples.
AudioBuffer readWav(const std::string& path);

/// Writes `audio` as a WAV file with the given sample encoding (floats are clipped to [-1, 1]
/// for the integer encodings). Throws std::runtime_error naming the file on failure.
void writeWav(const std::string& path, const AudioBuffer& audio, WavFormat format = WavFormat::kFloat32);

}  // namespace binloc

#include "binloc/io/wav.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <sndfile.h>

namespace binloc {
namespace {

std::runtime_error wavError(const std::string& path, const std::string& problem) {
  return std::runtime_error(path + ": " + problem);
}

bool isWavContainer(int format) {
  const int type = format & SF_FORMAT_TYPEMASK;
  return type == SF_FORMAT_WAV || type == SF_FORMAT_WAVEX || type == SF_FORMAT_RF64;
}

}  // namespace

AudioBuffer readWav(const std::string& path) {
  {
    // libsndfile reports a missing file and a foreign format alike; tell them apart first.
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw wavError(path, std::string("cannot open WAV file: ") + std::strerror(errno));
  }
  SF_INFO info{};
  SNDFILE* file = sf_open(path.c_str(), SFM_READ, &info);
  if (!file) throw wavError(path, std::string("not a readable WAV file (") + sf_strerror(nullptr) + ")");
  if (!isWavContainer(info.format)) {
    sf_close(file);
    throw wavError(path, "not a WAV file (another audio container)");
  }
  if (info.frames <= 0 || info.channels <= 0) {
    sf_close(file);
    throw wavError(path, "WAV file holds no samples");
  }
  AudioBuffer audio;
  audio.sample_rate = info.samplerate;
  audio.channels = info.channels;
  audio.samples.resize(static_cast<size_t>(info.frames) * static_cast<size_t>(info.channels));
  // sf_readf_float scales integer encodings to [-1, 1).
  const sf_count_t got = sf_readf_float(file, audio.samples.data(), info.frames);
  sf_close(file);
  if (got != info.frames)
    throw wavError(
        path, "truncated WAV file: read " + std::to_string(got) + " of " + std::to_string(info.frames) + " frames");
  return audio;
}

void writeWav(const std::string& path, const AudioBuffer& audio, WavFormat format) {
  if (audio.channels <= 0 || audio.sample_rate <= 0.0)
    throw wavError(path, "cannot write WAV: buffer has no channels or no sample rate");
  SF_INFO info{};
  info.samplerate = static_cast<int>(audio.sample_rate + 0.5);
  info.channels = audio.channels;
  switch (format) {
    case WavFormat::kInt16:
      info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
      break;
    case WavFormat::kInt32:
      info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_32;
      break;
    case WavFormat::kFloat32:
      info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
      break;
  }
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (!file) throw wavError(path, std::string("cannot create WAV file (") + sf_strerror(nullptr) + ")");
  // Integer encodings: clip instead of wrapping around on out-of-range floats.
  sf_command(file, SFC_SET_CLIPPING, nullptr, SF_TRUE);
  const sf_count_t frames = static_cast<sf_count_t>(audio.frames());
  const sf_count_t written = sf_writef_float(file, audio.samples.data(), frames);
  sf_close(file);
  if (written != frames) throw wavError(path, "short write while writing WAV file");
}

}  // namespace binloc

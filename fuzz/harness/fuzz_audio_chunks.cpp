// BinauralAudio as the component receives it, with inconsistent fields: any frame count, an
// index that jumps back or forward, xrun counts that fall, NaN/Inf samples, silence. The
// accumulator must report gaps, never overrun its buffers, and the stage-1 estimator must flag
// bad windows instead of returning non-finite numbers.
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "binloc/component/audio_input.h"
#include "binloc/hrtf/hrtf_set.h"
#include "binloc/likelihood/azimuth_estimator.h"

namespace {

struct Chunk {
  uint64_t index;
  uint32_t xruns;
  uint16_t frames;
  uint8_t fill;  // how samples are made: 0 copy bytes, 1 NaN, 2 Inf, 3 zeros
};

// Built once, before the first input: the estimator calibrates its detector on simulated noise
// at construction, which would otherwise count against the first input's time-out.
const binloc::HrtfSet* hrtf = nullptr;
binloc::AzimuthEstimator* estimator = nullptr;
binloc::component::AudioChunk* chunk = nullptr;
std::vector<float>* window = nullptr;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  hrtf = new binloc::HrtfSet(binloc::HrtfSet::load(binloc::kDefaultSofaPath, 5.0));
  estimator = new binloc::AzimuthEstimator(*hrtf, hrtf->sampleRate());
  chunk = new binloc::component::AudioChunk();
  window = new std::vector<float>(2 * estimator->windowFrames());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  binloc::component::AudioAccumulator accumulator(hrtf->sampleRate(), estimator->windowFrames());
  size_t pos = 0;
  while (pos + sizeof(Chunk) <= size) {
    Chunk c;
    std::memcpy(&c, data + pos, sizeof c);
    pos += sizeof c;
    chunk->first_sample_index = c.index;
    chunk->xrun_count = c.xruns;
    chunk->frames = c.frames % (binloc::component::AudioChunk::kMaxFrames + 1);
    chunk->stamp = static_cast<double>(c.index) / hrtf->sampleRate();
    for (uint32_t i = 0; i < 2 * chunk->frames; ++i) {
      const uint8_t b = pos < size ? data[pos++] : 0;
      switch (c.fill % 4) {
        case 0:
          chunk->samples[i] = (static_cast<int>(b) - 128) / 128.0f;
          break;
        case 1:
          chunk->samples[i] = b % 7 == 0 ? NAN : 0.1f;
          break;
        case 2:
          chunk->samples[i] = b % 5 == 0 ? INFINITY : -0.2f;
          break;
        default:
          chunk->samples[i] = 0.0f;
      }
    }
    binloc::component::Exception gap;
    accumulator.ingest(*chunk, gap);
    if (accumulator.windowReady()) {
      accumulator.takeWindow(window->data());
      const binloc::WindowResult r = estimator->process(window->data(), estimator->windowFrames());
      if (r.valid) {
        for (double l : r.log_likelihood)
          if (!std::isfinite(l)) std::abort();  // a window judged valid must be finite
        if (!std::isfinite(r.best_azimuth) || !std::isfinite(r.noise_variance)) std::abort();
      }
    }
  }
  return 0;
}

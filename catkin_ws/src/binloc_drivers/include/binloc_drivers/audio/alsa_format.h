#pragma once
// Our sample formats as ALSA's: one mapping for the capture driver and the fake card's plugin.
#include <alsa/asoundlib.h>

#include "binloc_drivers/audio/sample_format.h"

namespace binloc_drivers {
namespace audio {

inline snd_pcm_format_t alsaFormat(SampleFormat format) {
  switch (format) {
    case SampleFormat::kS16LE:
      return SND_PCM_FORMAT_S16_LE;
    case SampleFormat::kS32LE:
      return SND_PCM_FORMAT_S32_LE;
    case SampleFormat::kFloatLE:
      return SND_PCM_FORMAT_FLOAT_LE;
  }
  return SND_PCM_FORMAT_UNKNOWN;
}

}  // namespace audio
}  // namespace binloc_drivers

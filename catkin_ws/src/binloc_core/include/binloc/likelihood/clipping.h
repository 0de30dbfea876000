#pragma once
// Clipped samples: at or beyond full scale. Audio reaches binloc as floats in [-1, 1] (the
// drivers and the WAV reader divide integer samples by 2^(bits-1)), so a sample the converter or
// an integer format clipped sits at 32767/32768 or beyond for 16 bits (closer to 1 for 24 and
// 32). A clipped ear signal is no longer H S: its interaural level and phase are those of the
// clipping, not of the direction. One rule for the component's audio input, stage 1 and the
// replay's summary.
#include <cmath>

namespace binloc {

/// The level from which a sample counts as clipped: the largest positive 16-bit sample.
constexpr float kClipLevel = 32767.0f / 32768.0f;

/// True for a finite sample at or beyond full scale (NaN and Inf are counted as non-finite).
inline bool isClipped(float x) { return std::abs(x) >= kClipLevel && std::isfinite(x); }

}  // namespace binloc

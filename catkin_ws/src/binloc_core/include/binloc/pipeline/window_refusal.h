#pragma once
// Why stage 1 refused a window (WindowResult::valid false), decided once by the chain of stages
// and carried to every front end's counts (the component's state port, the replay's summary).
#include <cstddef>

namespace binloc {

enum class WindowRefusal : unsigned char {
  kNone,       ///< analysed
  kNonFinite,  ///< holding a NaN or Inf sample
  kClipped,    ///< more than LikelihoodParams::max_clipped_fraction of its samples clipped
  kSilent,     ///< digital silence, or no energy in the analysis band (a DC offset alone)
};

/// Refused windows by cause: the filter only predicted through them.
struct RefusedWindows {
  size_t nonfinite = 0;
  size_t clipped = 0;
  size_t silent = 0;
  void count(WindowRefusal refusal) {
    if (refusal == WindowRefusal::kNonFinite) ++nonfinite;
    if (refusal == WindowRefusal::kClipped) ++clipped;
    if (refusal == WindowRefusal::kSilent) ++silent;
  }
};

}  // namespace binloc

#pragma once
// Stage 3's ITD model fitted to the head that is loaded, so that the three stages reason on one
// head: stage 1 matches the HRTF set itself, stage 3 predicts ITDs with the Woodworth model
// (itd_model.h) whose radius and band corrections come from that same set, not from KEMAR
// constants. Loading another head's SOFA file therefore changes all of them together.
#include <vector>

#include "binloc/control/itd_model.h"
#include "binloc/hrtf/hrtf_set.h"

namespace binloc {

/// Interaural phase delay t_R - t_L (s) of an HRIR pair over [lo_hz, hi_hz]: the unwrapped
/// phase delay of the cross-spectrum on a 10 Hz grid, averaged with the cross-spectrum's
/// magnitude as weight. It is the ITD stage 1 sees in that band.
double bandPhaseDelay(const std::vector<float>& left, const std::vector<float>& right, double sample_rate, double lo_hz,
                      double hi_hz);

struct ItdFit {
  ItdModelParams params;
  double broadband_rms = 0.0;  ///< s, plain Woodworth at params.head_radius against the broadband ITDs
  double band_rms = 0.0;       ///< s, the fitted model against the band ITDs
  double band_max = 0.0;       ///< s, largest absolute band residual
};

/// The model of `hrtf`'s head, sources at the ring's measured range, in two steps (the way
/// Aaronson & Hartmann separate the ray model from its frequency dependence):
///  1. head_radius: least squares of the plain finite-distance Woodworth model (factor 1, one
///     path) against the ring's broadband ITDs (HrtfSet::measuredItd), golden-section search;
///  2. at that radius, two_path_length on a 1 mm grid over [0, 0.1] m and, for each, the
///     frequency_factor in closed form (the model is linear in it), clamped to its physical
///     range [1, 1.5], against the ring's band ITDs (bandPhaseDelay over [band_lo_hz,
///     band_hi_hz], stage 1's band); the pair with the smaller rms wins.
/// speed_of_sound is kept from `base`. 70 to 100 ms for the 72-point KEMAR ring (16 and 44.1 kHz),
/// once at start-up. Throws
/// std::invalid_argument naming the parameter when the fit is not a head (validate() fails).
ItdFit fitItdModel(const HrtfSet& hrtf, double band_lo_hz, double band_hi_hz, const ItdModelParams& base = {});

}  // namespace binloc

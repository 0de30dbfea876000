#pragma once
// The filter's posterior as a track of the posterior port: the one place where a GmSrUkf's
// mixture becomes a TrackValue (hypotheses heaviest first, the moment-matched Gaussian, its
// entropy, azimuth and range, front/back). No allocation: the sort uses the caller's storage.
#include <array>

#include "binloc/component/ports.h"
#include "binloc/filter/gm_sr_ukf.h"

namespace binloc {
namespace component {

/// Writes `filter`'s posterior into `out`, all but its id. Front/back counts as resolved when
/// the weight on the far side of the interaural axis (x = 0) from the heaviest hypothesis is
/// under `front_back_resolved_weight`. An uninitialised filter gives an uninitialised track
/// with no hypotheses and zeros (the port's buffer would still hold an older step's numbers).
void writeTrack(const GmSrUkf& filter, double front_back_resolved_weight, std::array<int, kMaxHypotheses>& order,
                TrackValue* out);

}  // namespace component
}  // namespace binloc

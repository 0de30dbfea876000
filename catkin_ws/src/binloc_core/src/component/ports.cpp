#include "binloc/component/ports.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace binloc {
namespace component {

namespace {
bool finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

bool allFinite(const TrackValue& track) {
  for (std::size_t i = 0; i < track.count && i < track.hypotheses.size(); ++i) {
    const HypothesisValue& h = track.hypotheses[i];
    if (!std::isfinite(h.weight) || !finite(h.mean, 2) || !finite(h.cov, 4)) return false;
  }
  const double scalars[] = {track.entropy, track.azimuth, track.range};
  return finite(track.mean, 2) && finite(track.cov, 4) && finite(scalars, 3);
}
}  // namespace

bool allFinite(const PosteriorPort& port) {
  for (std::size_t i = 0; i < port.track_count && i < port.tracks.size(); ++i)
    if (!allFinite(port.tracks[i])) return false;
  const double pose[] = {port.head_in_odom.x, port.head_in_odom.y, port.head_in_odom.yaw};
  return finite(pose, 3);
}

double goalEntropy(const PosteriorPort& port) {
  constexpr double kUnknown = std::numeric_limits<double>::infinity();
  if (port.track_count == 0) return kUnknown;
  double largest = -kUnknown;
  for (std::size_t i = 0; i < port.track_count && i < port.tracks.size(); ++i) {
    const TrackValue& t = port.tracks[i];
    largest = std::max(largest, t.initialised && !std::isnan(t.entropy) ? t.entropy : kUnknown);
  }
  return largest;
}

}  // namespace component
}  // namespace binloc

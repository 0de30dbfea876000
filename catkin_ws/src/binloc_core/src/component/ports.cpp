#include "binloc/component/ports.h"

#include <cmath>

namespace binloc {
namespace component {

namespace {
bool finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}
}  // namespace

bool allFinite(const PosteriorPort& port) {
  for (std::size_t i = 0; i < port.count && i < port.hypotheses.size(); ++i) {
    const HypothesisValue& h = port.hypotheses[i];
    if (!std::isfinite(h.weight) || !finite(h.mean, 2) || !finite(h.cov, 4)) return false;
  }
  const double scalars[] = {port.entropy, port.azimuth, port.range,
                            port.head_in_odom.x, port.head_in_odom.y, port.head_in_odom.yaw};
  return finite(port.mean, 2) && finite(port.cov, 4) && finite(scalars, 6);
}

}  // namespace component
}  // namespace binloc

#include "binloc/component/outage_pause.h"

#include <cstdio>

namespace binloc {
namespace component {

OutagePause::Verdict OutagePause::step(const Exception& outage, std::int64_t now_ns, double grace_s, Exception* end) {
  const bool was_paused = paused();
  if (!outage) {
    cause_.clear();
    return Verdict::kRun;
  }
  const double lasted = was_paused ? static_cast<double>(now_ns - since_ns_) * 1e-9 : 0.0;
  if (lasted < grace_s) {
    if (!was_paused) {
      since_ns_ = now_ns;
      ++pauses_;
    }
    cause_ = outage;  // the newest detail: what the inputs say now
    return Verdict::kPause;
  }
  *end = outage;
  if (was_paused) {
    std::snprintf(end->detail, sizeof(end->detail), "%.120s (an outage of %.2f s, beyond outage_grace %.2f s)",
                  outage.detail, lasted, grace_s);
  }
  cause_.clear();
  return Verdict::kEnd;
}

void OutagePause::clear() { cause_.clear(); }

double OutagePause::pausedFor(std::int64_t now_ns) const {
  return paused() ? static_cast<double>(now_ns - since_ns_) * 1e-9 : 0.0;
}

}  // namespace component
}  // namespace binloc

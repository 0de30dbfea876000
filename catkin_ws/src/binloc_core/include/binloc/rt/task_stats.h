#pragma once
// Timing accounts of one periodic task, in the manner of genom_state: compute time (last, max,
// average), release jitter (how late the task started after its absolute release time) and
// deadline misses (the task ended after its deadline, or a release was skipped entirely).
#include <cstdint>

namespace binloc {
namespace rt {

struct TaskStats {
  const char* name = "";
  std::int64_t period_ns = 0;
  std::uint64_t cycles = 0;
  std::uint64_t deadline_misses = 0;
  std::int64_t compute_last_ns = 0, compute_max_ns = 0;
  double compute_mean_ns = 0.0;  // running mean over all cycles
  std::int64_t jitter_last_ns = 0, jitter_max_ns = 0;

  /// Accounts one run released at `release` whose thread woke at `wake`, that started at
  /// `start` and ended at `end` (ns on the executive's timeline); its deadline is release + period.
  void record(std::int64_t release, std::int64_t wake, std::int64_t start, std::int64_t end) {
    ++cycles;
    compute_last_ns = end - start;
    if (compute_last_ns > compute_max_ns) compute_max_ns = compute_last_ns;
    compute_mean_ns += (static_cast<double>(compute_last_ns) - compute_mean_ns) / static_cast<double>(cycles);
    jitter_last_ns = wake - release;
    if (jitter_last_ns > jitter_max_ns) jitter_max_ns = jitter_last_ns;
    if (end > release + period_ns) ++deadline_misses;
  }
};

}  // namespace rt
}  // namespace binloc

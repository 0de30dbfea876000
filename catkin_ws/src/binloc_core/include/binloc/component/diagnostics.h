#pragma once
// The diagnostics policy of the component: which level and which text each state of the
// component-state port gets, as ROS-free status lists that the ROS shell copies into
// diagnostic_updater (the levels are diagnostic_msgs' OK, WARN, ERROR, STALE, in that order).
// Built on the publisher thread, never on the periodic path.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "binloc/component/ports.h"

namespace binloc {
namespace component {

enum class Level : unsigned char { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };

struct Status {
  Level level = Level::kOk;
  std::string message;
  std::vector<std::pair<std::string, std::string>> values;  ///< key, value as diagnostic_updater prints it

  void add(const std::string& key, const std::string& value) { values.emplace_back(key, value); }
  void add(const std::string& key, bool value) { add(key, std::string(value ? "True" : "False")); }
  void add(const std::string& key, double value);
  void add(const std::string& key, std::uint64_t value);
};

/// Task `task` of the state (0 filter, 1 control): STALE before it runs, WARN once it missed a
/// deadline, else OK; with its period, runs, misses, compute times and jitter.
Status taskStatus(const StatePort& state, std::size_t task);

/// The inputs: WARN before the first audio; ERROR for audio older than 0.5 s, an unknown head
/// pose or a neck fault (in that order); else OK.
Status inputStatus(const StatePort& state);

/// The bad numbers (non-finite, clipped or silent audio, non-finite poses, the filter's faults and the
/// rejected posteriors): the counts are the record, the level says what arrived since the last
/// report: ERROR when a posterior had to be thrown away (filter reset), WARN when bad numbers
/// were skipped, else OK.
class BadNumberReport {
 public:
  /// The status of `state` against the previous report; remembers `state`'s sums.
  Status report(const StatePort& state);
  /// Every bad number counted in `state`.
  static std::uint64_t total(const StatePort& state);

 private:
  std::uint64_t reported_ = 0, rejections_reported_ = 0;  // at the last report
};

}  // namespace component
}  // namespace binloc

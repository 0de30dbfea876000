#pragma once
// The Localize goals a client front end (the ROS action server) has handed to the component:
// instance id -> the client's handle, and why each one that was interrupted ended, so that its
// result names who ended it (a cancel, Stop, or the newer goal that interrupts it). Not
// thread-safe: the caller holds one lock across localize() and accept(), so that the goal's end
// cannot be reported before it is booked.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "binloc/component/component.h"

namespace binloc {
namespace component {

/// How an ended instance is reported to its client.
struct GoalOutcome {
  enum class Verdict : unsigned char { kSucceeded, kAborted, kCanceled };
  Verdict verdict = Verdict::kCanceled;
  std::string text;    ///< the status text
  std::string detail;  ///< the result's detail: the exception's, or why it was interrupted
};

/// `event`'s outcome; `interrupt_reason` is what interrupted it ("" when not known).
GoalOutcome goalOutcome(const ActivityEvent& event, const std::string& interrupt_reason);

template <class Handle>
class GoalBook {
 public:
  /// Books the goal of accepted instance `instance`; the goals still running are interrupted
  /// by it (GenoM "interrupts Localize").
  void accept(std::uint32_t instance, const Handle& handle) {
    for (const auto& entry : goals_) reasons_.emplace(entry.first, "interrupted by goal " + std::to_string(instance));
    goals_[instance] = handle;
  }
  /// The instances held by `handle`, marked cancelled: the ones to interrupt.
  std::vector<std::uint32_t> cancel(const Handle& handle) {
    std::vector<std::uint32_t> out;
    for (const auto& entry : goals_) {
      if (entry.second == handle) {
        reasons_[entry.first] = "cancelled";
        out.push_back(entry.first);
      }
    }
    return out;
  }
  /// Every booked goal marked interrupted by Stop.
  void stopAll() {
    for (const auto& entry : goals_) reasons_[entry.first] = "interrupted by Stop";
  }
  /// The handle of booked instance `instance`, or nullptr.
  Handle* find(std::uint32_t instance) {
    const auto it = goals_.find(instance);
    return it == goals_.end() ? nullptr : &it->second;
  }
  /// Unbooks the instance `event` ended and says how to report it; false when not booked
  /// (a goal of another front end, or one already reported).
  bool finish(const ActivityEvent& event, Handle& handle, GoalOutcome& outcome) {
    const auto it = goals_.find(event.instance);
    if (it == goals_.end()) return false;
    handle = it->second;
    const auto reason = reasons_.find(event.instance);
    outcome = goalOutcome(event, reason != reasons_.end() ? reason->second : std::string());
    reasons_.erase(event.instance);
    goals_.erase(it);
    return true;
  }

 private:
  std::map<std::uint32_t, Handle> goals_;
  std::map<std::uint32_t, std::string> reasons_;
};

}  // namespace component
}  // namespace binloc

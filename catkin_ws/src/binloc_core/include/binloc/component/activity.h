#pragma once
// A GenoM activity as a state machine of codels: ether -> start -> exec -> ... -> stop -> ether.
// Each step() of the owning task runs exactly one codel, so each step is bounded by the longest
// codel. A codel ends the instance by calling succeed() or fail() and yielding stop; interrupt()
// (the Stop function, a cancel) sends the running instance to its stop codel, and a new request
// while an instance runs interrupts it first (GenoM's "interrupts Localize"): its stop codel
// runs in this step, the new instance's start codel in the next.
#include <cstdint>

#include "binloc/component/exception.h"
#include "binloc/component/ports.h"

namespace binloc {
namespace component {

enum class ActivityEnd : unsigned char { kNone, kSucceeded, kFailed, kInterrupted };
const char* activityEndName(ActivityEnd end);

/// The codels of one activity. start and exec return the next state (exec, or stop after
/// succeed()/fail()); stop returns nothing (it always yields ether).
class ActivityCodels {
 public:
  virtual ~ActivityCodels() = default;
  virtual CodelState startCodel() = 0;
  virtual CodelState execCodel() = 0;
  virtual void stopCodel() = 0;
};

class Activity {
 public:
  /// What happened in one step.
  struct Step {
    std::uint32_t started = 0;  // instance whose start codel ran (0: none)
    std::uint32_t ended = 0;    // instance whose stop codel ran (0: none)
    ActivityEnd end = ActivityEnd::kNone;
    Exception exception;  // for end == failed
  };

  /// Asks for a new instance (ids > 0); interrupts the running one.
  void request(std::uint32_t instance);
  /// Sends the running instance (if any) to its stop codel; a pending request is dropped too.
  void interrupt();
  Step step(ActivityCodels& codels);

  /// For codels: the instance ends successfully / with an exception when stop has run.
  void succeed() { end_ = ActivityEnd::kSucceeded; }
  void fail(const Exception& e) {
    end_ = ActivityEnd::kFailed;
    exception_ = e;
  }

  CodelState state() const { return state_; }
  std::uint32_t instance() const { return instance_; }
  /// The requested instance that has not started yet (0: none).
  std::uint32_t pending() const { return pending_; }
  /// Drops the pending request (it will never start).
  void dropPending() { pending_ = 0; }
  bool running() const { return state_ != CodelState::kEther; }

 private:
  CodelState state_ = CodelState::kEther;
  std::uint32_t instance_ = 0, pending_ = 0;
  bool interrupt_ = false;
  ActivityEnd end_ = ActivityEnd::kNone;
  Exception exception_;
};

}  // namespace component
}  // namespace binloc

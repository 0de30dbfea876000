#pragma once
// Periodic tasks on one dedicated real-time thread, as a cyclic executive: a base period (the
// greatest common divisor of the task periods) on an absolute grid (sleeps with TIMER_ABSTIME,
// so lateness never accumulates into drift); each task runs every `multiple` base periods, in
// registration order, and gets the deadline accounts of task_stats.h. The thread applies the
// real-time set-up (realtime.h) first and carries on when it is refused. The component's tasks
// and the CAN SYNC loops run on it, so all of them count misses and jitter the same way.
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

#include "binloc/rt/clock.h"
#include "binloc/rt/realtime.h"
#include "binloc/rt/task_stats.h"

namespace binloc {
namespace rt {

/// The clock an executive reads and the absolute sleep on that clock: CLOCK_MONOTONIC unless a
/// test scripts it (plain function pointers, like ComponentOptions::clock).
struct Timeline {
  std::int64_t (*now)() = monotonicNowNs;
  void (*sleep_until)(std::int64_t ns) = sleepUntilNs;
};

class PeriodicExecutive {
 public:
  /// A task body receives its absolute release time (ns on the timeline).
  using Body = std::function<void(std::int64_t release_ns)>;
  /// Called on the task thread after each cycle's tasks (e.g. to publish the state port).
  using CycleHook = std::function<void(std::int64_t release_ns)>;

  explicit PeriodicExecutive(std::int64_t base_period_ns, Timeline timeline = Timeline());
  ~PeriodicExecutive();
  PeriodicExecutive(const PeriodicExecutive&) = delete;
  PeriodicExecutive& operator=(const PeriodicExecutive&) = delete;

  /// Registers a task of period multiple * base period (before start()).
  void addTask(const char* name, int multiple, Body body);
  void setCycleHook(CycleHook hook) { hook_ = std::move(hook); }

  /// Starts the thread; `on_realtime` is called once on it with what applyRealtime obtained.
  void start(const RealtimeOptions& options, std::function<void(const RealtimeStatus&)> on_realtime);
  void stop();
  bool running() const { return thread_.joinable(); }

  /// From a task body only: moves the release grid by `delta_ns` from the next release on
  /// (phase locking to an external clock). Clamped to a quarter of the base period per call.
  void shiftPhase(std::int64_t delta_ns);
  /// From a task body only: its compute time starts at `start_ns` (after a bounded wait for its
  /// input, which is then not counted as compute; the deadline still counts from the release).
  void markComputeStart(std::int64_t start_ns) { task_start_ns_ = start_ns; }

  /// Runs one cycle at `release_ns` on the calling thread, without sleeping (tests step the
  /// component with it). Returns the release of the next cycle.
  std::int64_t runCycle(std::int64_t release_ns);
  /// One turn of the thread's loop: sleeps until `release_ns`, runs the cycle, and skips (and
  /// counts as missed) the releases an overrun went past. Returns the next release.
  std::int64_t tick(std::int64_t release_ns);

  /// From the task thread (task bodies, cycle hook): the accounts of every task.
  const std::vector<TaskStats>& stats() const { return stats_; }
  std::int64_t basePeriodNs() const { return base_period_ns_; }

 private:
  struct Task {
    int multiple;
    Body body;
  };
  void loop();

  const std::int64_t base_period_ns_;
  const Timeline timeline_;
  std::vector<Task> tasks_;
  std::vector<TaskStats> stats_;
  CycleHook hook_;
  std::uint64_t cycle_ = 0;
  std::int64_t phase_shift_ns_ = 0;
  std::int64_t task_start_ns_ = 0;
  std::atomic<bool> stop_{false};
  RealtimeOptions options_;
  std::function<void(const RealtimeStatus&)> on_realtime_;
  std::thread thread_;
};

}  // namespace rt
}  // namespace binloc

#include "binloc/rt/periodic_executive.h"

#include <algorithm>

namespace binloc {
namespace rt {

PeriodicExecutive::PeriodicExecutive(std::int64_t base_period_ns, Timeline timeline)
    : base_period_ns_(base_period_ns), timeline_(timeline) {}

PeriodicExecutive::~PeriodicExecutive() { stop(); }

void PeriodicExecutive::addTask(const char* name, int multiple, Body body) {
  tasks_.push_back({multiple, std::move(body)});
  TaskStats stats;
  stats.name = name;
  stats.period_ns = base_period_ns_ * multiple;
  stats_.push_back(stats);
}

void PeriodicExecutive::start(const RealtimeOptions& options, std::function<void(const RealtimeStatus&)> on_realtime) {
  if (thread_.joinable()) return;
  options_ = options;
  on_realtime_ = std::move(on_realtime);
  stop_.store(false);
  thread_ = std::thread(&PeriodicExecutive::loop, this);
}

void PeriodicExecutive::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void PeriodicExecutive::shiftPhase(std::int64_t delta_ns) {
  const std::int64_t limit = base_period_ns_ / 4;
  phase_shift_ns_ += std::max(-limit, std::min(limit, delta_ns));
}

std::int64_t PeriodicExecutive::runCycle(std::int64_t release_ns) {
  const std::int64_t wake = timeline_.now();
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    if (cycle_ % static_cast<std::uint64_t>(tasks_[i].multiple) != 0) continue;
    task_start_ns_ = timeline_.now();
    tasks_[i].body(release_ns);
    stats_[i].record(release_ns, wake, task_start_ns_, timeline_.now());
  }
  if (hook_) hook_(release_ns);
  ++cycle_;
  const std::int64_t next = release_ns + base_period_ns_ + phase_shift_ns_;
  phase_shift_ns_ = 0;
  return next;
}

std::int64_t PeriodicExecutive::tick(std::int64_t release_ns) {
  timeline_.sleep_until(release_ns);
  std::int64_t next = runCycle(release_ns);
  // A cycle that overran past whole periods skips those releases (no burst of catch-up runs);
  // each task that was due in a skipped cycle missed its deadline.
  const std::int64_t now = timeline_.now();
  while (next + base_period_ns_ <= now) {
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
      if (cycle_ % static_cast<std::uint64_t>(tasks_[i].multiple) == 0) ++stats_[i].deadline_misses;
    }
    ++cycle_;
    next += base_period_ns_;
  }
  return next;
}

void PeriodicExecutive::loop() {
  const RealtimeStatus status = applyRealtime(options_);
  if (on_realtime_) on_realtime_(status);
  // A stop asked during a sleep ends the loop after that cycle: at most one period later.
  std::int64_t release = timeline_.now() + base_period_ns_;
  while (!stop_.load(std::memory_order_relaxed)) release = tick(release);
}

}  // namespace rt
}  // namespace binloc

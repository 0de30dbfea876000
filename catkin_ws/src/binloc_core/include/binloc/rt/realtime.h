#pragma once
// The real-time set-up of a thread, written once for every real-time thread of both packages
// (the component's tasks, the CAN master's SYNC loop, the simulated drive, the audio capture):
// SCHED_FIFO at a priority, mlockall, optional CPU pinning, and a pre-faulted stack. Never
// fatal: what was refused is reported with its reason and the remedy, and the thread carries on
// under normal scheduling (a robot's non-root user may lack the permission).
#include <string>

namespace binloc {
namespace rt {

struct RealtimeOptions {
  int fifo_priority = 80;   // SCHED_FIFO priority of the calling thread; <= 0: leave SCHED_OTHER
  bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE) for the whole process
  int cpu = -1;             // pin the calling thread to this CPU; < 0: no pinning
};

/// What the thread obtained. `warnings` has one sentence per refused request (what, why, what to
/// do), and is empty when everything asked for was granted.
struct RealtimeStatus {
  bool fifo = false;
  int priority = 0;  // the SCHED_FIFO priority obtained (0 under SCHED_OTHER)
  bool memory_locked = false;
  int cpu = -1;  // the CPU it is pinned to (-1: none)
  std::string warnings;

  /// What succeeded, e.g. "SCHED_FIFO 80, memory locked, on CPU 1" or "SCHED_OTHER".
  std::string granted() const;
};

/// Applies `options` to the calling thread (mlockall to the process) and touches 256 KiB of its
/// stack so that those pages do not fault later in a periodic task.
RealtimeStatus applyRealtime(const RealtimeOptions& options);

}  // namespace rt
}  // namespace binloc

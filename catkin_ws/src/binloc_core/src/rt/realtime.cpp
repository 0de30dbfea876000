#include "binloc/rt/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstring>

namespace binloc {
namespace rt {

namespace {
// Touches a stack area now so that page faults on it do not happen later in a task.
void prefaultStack() {
  constexpr std::size_t kBytes = 256 * 1024;
  volatile unsigned char area[kBytes];
  unsigned char sum = 0;
  for (std::size_t i = 0; i < kBytes; i += 4096) {
    area[i] = static_cast<unsigned char>(i);
    sum = static_cast<unsigned char>(sum + area[i]);
  }
  (void)sum;
}
}  // namespace

std::string RealtimeStatus::granted() const {
  std::string s = fifo ? "SCHED_FIFO " + std::to_string(priority) : std::string("SCHED_OTHER");
  if (memory_locked) s += ", memory locked";
  if (cpu >= 0) s += ", on CPU " + std::to_string(cpu);
  return s;
}

RealtimeStatus applyRealtime(const RealtimeOptions& options) {
  RealtimeStatus status;
  if (options.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      status.memory_locked = true;
    } else {
      status.warnings += std::string("mlockall refused (") + std::strerror(errno) +
                         "): pages of the real-time threads may fault; raise the memlock limit (ulimit -l "
                         "unlimited, or 'memlock unlimited' in /etc/security/limits.conf) or grant "
                         "CAP_IPC_LOCK, or do not ask for locked memory; ";
    }
  }
  if (options.fifo_priority > 0) {
    sched_param param{};
    param.sched_priority = std::min(options.fifo_priority, sched_get_priority_max(SCHED_FIFO));
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (err == 0) {
      status.fifo = true;
      status.priority = param.sched_priority;
    } else {
      status.warnings += std::string("SCHED_FIFO priority ") + std::to_string(param.sched_priority) + " refused (" +
                         std::strerror(err) +
                         "): running under SCHED_OTHER; allow it with an rtprio limit of at "
                         "least " +
                         std::to_string(param.sched_priority) +
                         " (ulimit -r, or 'rtprio' in "
                         "/etc/security/limits.conf) or CAP_SYS_NICE, or ask for priority 0; ";
    }
  }
  if (options.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(options.cpu, &set);
    const int err = options.cpu < CPU_SETSIZE ? pthread_setaffinity_np(pthread_self(), sizeof(set), &set) : EINVAL;
    if (err == 0) {
      status.cpu = options.cpu;
    } else {
      status.warnings += std::string("pinning to CPU ") + std::to_string(options.cpu) + " refused (" +
                         std::strerror(err) + "): the thread may run on any CPU; choose one of the " +
                         std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " online CPUs (0 to N-1), or -1; ";
    }
  }
  prefaultStack();
  return status;
}

}  // namespace rt
}  // namespace binloc

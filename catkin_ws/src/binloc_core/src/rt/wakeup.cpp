#include "binloc/rt/wakeup.h"

#include <time.h>

#include <cerrno>

#include "binloc/rt/clock.h"

namespace binloc {
namespace rt {

Wakeup::Wakeup() { sem_init(&sem_, 0, 0); }

Wakeup::~Wakeup() { sem_destroy(&sem_); }

void Wakeup::post() { sem_post(&sem_); }

bool Wakeup::waitFor(std::int64_t timeout_ns) {
  const timespec deadline = toTimespec(monotonicNowNs() + timeout_ns);
  while (sem_clockwait(&sem_, CLOCK_MONOTONIC, &deadline) != 0) {
    if (errno != EINTR) return false;
  }
  while (sem_trywait(&sem_) == 0) {
  }
  return true;
}

}  // namespace rt
}  // namespace binloc

#pragma once
// A wake-up from a real-time thread to a waiting non-real-time one (e.g. "a cycle ended, the
// ports are written"): post() never blocks nor allocates (a semaphore post); the waiter's
// time-out runs on CLOCK_MONOTONIC (sem_clockwait), so setting the wall clock neither cuts a
// wait short nor stretches it, as sem_timedwait's CLOCK_REALTIME deadline would.
#include <semaphore.h>

#include <cstdint>

namespace binloc {
namespace rt {

class Wakeup {
 public:
  Wakeup();
  ~Wakeup();
  Wakeup(const Wakeup&) = delete;
  Wakeup& operator=(const Wakeup&) = delete;

  /// Any thread, real-time ones included.
  void post();
  /// One waiter: true once post() was called since the last successful wait (several posts are
  /// one wake-up), false when `timeout_ns` of CLOCK_MONOTONIC passed first.
  bool waitFor(std::int64_t timeout_ns);

 private:
  sem_t sem_;
};

}  // namespace rt
}  // namespace binloc

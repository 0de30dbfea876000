#pragma once
// The one clock of every real-time path: CLOCK_MONOTONIC, in nanoseconds (or seconds), and
// absolute sleeps on it. Absolute wake-ups (TIMER_ABSTIME) keep a periodic grid free of drift;
// the monotonic clock never steps when the wall clock is set. Header-only so that the fake sound
// card's ALSA plugin, which alsa-lib dlopens into any process, uses it without a library.
#include <time.h>

#include <cerrno>
#include <cstdint>

namespace binloc {
namespace rt {

constexpr std::int64_t kNsPerSec = 1000000000;

inline timespec toTimespec(std::int64_t ns) {
  timespec ts;
  ts.tv_sec = static_cast<time_t>(ns / kNsPerSec);
  ts.tv_nsec = static_cast<long>(ns % kNsPerSec);
  return ts;
}

/// CLOCK_MONOTONIC now, ns.
inline std::int64_t monotonicNowNs() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerSec + ts.tv_nsec;
}

/// CLOCK_MONOTONIC now, s (the CANopen master's and the simulated drive's time base).
inline double monotonicNowS() { return static_cast<double>(monotonicNowNs()) * 1e-9; }

/// Sleeps until CLOCK_MONOTONIC reaches `ns` (at once when it has); a signal does not cut it short.
inline void sleepUntilNs(std::int64_t ns) {
  const timespec ts = toTimespec(ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

/// Sleeps for `ns` on CLOCK_MONOTONIC.
inline void sleepForNs(std::int64_t ns) { sleepUntilNs(monotonicNowNs() + ns); }

}  // namespace rt
}  // namespace binloc

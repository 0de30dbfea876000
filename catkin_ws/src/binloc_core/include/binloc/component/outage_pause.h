#pragma once
// A running Localize instance's pause on a short communication outage (issue 19): an audio
// stall or unplugged card (e_no_audio, e_audio_gap), a tf pause (e_no_tf), a neck heartbeat gap
// or bus-off (the neck's diagnostics at ERROR: e_neck_fault). An outage no longer ends the goal
// at once: the instance pauses (the command is zero, the filter takes what the inputs still
// give) and resumes when the inputs are nominal again; only an outage that outlasts the grace
// period ends it, with the outage's exception. A grace of 0 ends it at once, as before.
#include <cstdint>

#include "binloc/component/exception.h"

namespace binloc {
namespace component {

class OutagePause {
 public:
  enum class Verdict : unsigned char {
    kRun,    // nominal (a pause, if any, has ended)
    kPause,  // an outage within the grace: command zero and wait
    kEnd,    // an outage beyond the grace: end the instance with the exception step() gave
  };

  /// One control step. `outage`: the exception the inputs raise now (code none: nominal);
  /// `grace_s`: the attribute outage_grace. For kEnd, `*end` is the exception that ends the
  /// instance, its detail saying how long the outage lasted when it had paused it.
  Verdict step(const Exception& outage, std::int64_t now_ns, double grace_s, Exception* end);
  /// A new instance starts nominal.
  void clear();

  bool paused() const { return static_cast<bool>(cause_); }
  /// The exception the instance is paused on (code none: running).
  const Exception& cause() const { return cause_; }
  /// s the current pause has lasted (0 when running).
  double pausedFor(std::int64_t now_ns) const;
  /// Pauses since the component started (each counted when it begins).
  std::uint64_t pauses() const { return pauses_; }

 private:
  Exception cause_;
  std::int64_t since_ns_ = 0;
  std::uint64_t pauses_ = 0;
};

}  // namespace component
}  // namespace binloc

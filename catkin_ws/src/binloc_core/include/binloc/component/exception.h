#pragma once
// GenoM-style named exceptions: the ways a service of the binloc component can end in failure.
// An Exception is a plain value (code + fixed-size detail text) so that the real-time path can
// raise one without allocating.
#include <cstddef>

namespace binloc {
namespace component {

enum class ExceptionCode : unsigned char {
  none = 0,
  e_no_audio,             // no audio chunk arrived for the no-audio timeout (0.5 s by default)
  e_audio_gap,            // samples were lost: first_sample_index jumped or the xrun count rose
  e_neck_fault,           // the neck drive reports a fault
  e_no_tf,                // the head pose (odom -> head) is unknown at the audio timestamps
  e_bad_param,            // an attribute or goal value was refused by its validate step
  e_timeout,              // an activity ran out of the time its goal allowed
  e_nonfinite_posterior,  // the filter produced a non-finite posterior: not published, filter
                          // reset; reported (state port), a running Localize goes on
};

/// The GenoM name of a code ("e_no_audio", ...; "" for none).
const char* exceptionName(ExceptionCode code);

struct Exception {
  static constexpr std::size_t kDetailSize = 192;
  ExceptionCode code = ExceptionCode::none;
  char detail[kDetailSize] = {0};

  explicit operator bool() const { return code != ExceptionCode::none; }
  const char* name() const { return exceptionName(code); }
  /// Sets the code and a printf-formatted detail (truncated to kDetailSize - 1 characters).
  void raise(ExceptionCode c, const char* format, ...) __attribute__((format(printf, 3, 4)));
  void clear() {
    code = ExceptionCode::none;
    detail[0] = '\0';
  }
};

}  // namespace component
}  // namespace binloc

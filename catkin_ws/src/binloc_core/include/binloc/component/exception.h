#pragma once
// GenoM-style named exceptions: the ways a service of the binloc component can end in failure.
// An Exception is a plain value (code + fixed-size detail text) so that the real-time path can
// raise one without allocating.
#include <cstddef>

namespace binloc {
namespace component {

enum class ExceptionCode : unsigned char {
  kNone = 0,
  kNoAudio,             // no audio chunk arrived for the no-audio timeout (0.5 s by default)
  kAudioGap,            // samples were lost: first_sample_index jumped or the xrun count rose
  kNeckFault,           // the neck drive reports a fault
  kNoTf,                // the head pose (odom -> head) is unknown at the audio timestamps
  kBadParam,            // an attribute or goal value was refused by its validate step
  kTimeout,             // an activity ran out of the time its goal allowed
  kNonfinitePosterior,  // the filter produced a non-finite posterior: not published, filter
                        // reset; reported (state port), a running Localize goes on
};

/// The GenoM name of a code ("e_no_audio", ...; "" for none).
const char* exceptionName(ExceptionCode code);

struct Exception {
  static constexpr std::size_t kDetailSize = 192;
  ExceptionCode code = ExceptionCode::kNone;
  char detail[kDetailSize] = {0};

  explicit operator bool() const { return code != ExceptionCode::kNone; }
  const char* name() const { return exceptionName(code); }
  /// Sets the code and a printf-formatted detail (truncated to kDetailSize - 1 characters).
  void raise(ExceptionCode c, const char* format, ...) __attribute__((format(printf, 3, 4)));
  void clear() {
    code = ExceptionCode::kNone;
    detail[0] = '\0';
  }
};

}  // namespace component
}  // namespace binloc

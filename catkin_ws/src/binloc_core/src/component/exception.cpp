#include "binloc/component/exception.h"

#include <cstdarg>
#include <cstdio>

namespace binloc {
namespace component {

const char* exceptionName(ExceptionCode code) {
  switch (code) {
    case ExceptionCode::kNone:
      return "";
    case ExceptionCode::kNoAudio:
      return "e_no_audio";
    case ExceptionCode::kAudioGap:
      return "e_audio_gap";
    case ExceptionCode::kNeckFault:
      return "e_neck_fault";
    case ExceptionCode::kNoTf:
      return "e_no_tf";
    case ExceptionCode::kBadParam:
      return "e_bad_param";
    case ExceptionCode::kTimeout:
      return "e_timeout";
    case ExceptionCode::kNonfinitePosterior:
      return "e_nonfinite_posterior";
  }
  return "e_unknown";
}

void Exception::raise(ExceptionCode c, const char* format, ...) {
  code = c;
  va_list args;
  va_start(args, format);
  std::vsnprintf(detail, kDetailSize, format, args);
  va_end(args);
}

}  // namespace component
}  // namespace binloc

#include "binloc/component/exception.h"

#include <cstdarg>
#include <cstdio>

namespace binloc {
namespace component {

const char* exceptionName(ExceptionCode code) {
  switch (code) {
    case ExceptionCode::none:
      return "";
    case ExceptionCode::e_no_audio:
      return "e_no_audio";
    case ExceptionCode::e_audio_gap:
      return "e_audio_gap";
    case ExceptionCode::e_neck_fault:
      return "e_neck_fault";
    case ExceptionCode::e_no_tf:
      return "e_no_tf";
    case ExceptionCode::e_bad_param:
      return "e_bad_param";
    case ExceptionCode::e_timeout:
      return "e_timeout";
    case ExceptionCode::e_nonfinite_posterior:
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

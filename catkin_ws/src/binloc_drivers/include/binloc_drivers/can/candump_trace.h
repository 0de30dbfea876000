// can-utils' candump log format (`candump -L`): "(1436509052.249713) can0 123#DEADBEEF".
// The trace is readable by canplayer, log2asc and log2long.
#pragma once

#include <linux/can.h>

#include <cstdio>
#include <string>

namespace binloc_drivers {
namespace can {

// One candump -L line without the newline. timestamp_s: seconds since the epoch.
// Standard ids print as 3 hex digits, extended and error frames as 8 (with the EFF/ERR flags
// as candump prints them), RTR frames as "ID#R".
std::string formatCandumpLine(const can_frame& frame, double timestamp_s, const std::string& iface);

// Parses one candump -L line (for tests and replay tools). false if malformed.
bool parseCandumpLine(const std::string& line, can_frame* frame, double* timestamp_s, std::string* iface);

class CandumpTrace {
 public:
  // path "-" = stderr. Throws std::runtime_error if the file cannot be opened.
  CandumpTrace(const std::string& path, std::string iface);
  ~CandumpTrace();
  CandumpTrace(const CandumpTrace&) = delete;
  CandumpTrace& operator=(const CandumpTrace&) = delete;
  void log(const can_frame& frame);  // wall-clock stamped, line-buffered

 private:
  std::FILE* file_;
  bool owned_;
  std::string iface_;
};

}  // namespace can
}  // namespace binloc_drivers

#include <binloc_drivers/can/candump_trace.h>
#include <sys/time.h>

#include <cinttypes>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace binloc_drivers {
namespace can {

std::string formatCandumpLine(const can_frame& frame, double timestamp_s, const std::string& iface) {
  char buf[96];
  const auto sec = static_cast<long long>(timestamp_s);
  const auto usec = static_cast<long long>((timestamp_s - static_cast<double>(sec)) * 1e6 + 0.5);
  int n = std::snprintf(buf, sizeof(buf), "(%010lld.%06lld) %s ", sec, usec > 999999 ? 999999 : usec, iface.c_str());
  std::string out(buf, static_cast<size_t>(n));
  if (frame.can_id & CAN_ERR_FLAG) {
    n = std::snprintf(buf, sizeof(buf), "%08X#", frame.can_id & (CAN_ERR_MASK | CAN_ERR_FLAG));
  } else if (frame.can_id & CAN_EFF_FLAG) {
    n = std::snprintf(buf, sizeof(buf), "%08X#", frame.can_id & CAN_EFF_MASK);
  } else {
    n = std::snprintf(buf, sizeof(buf), "%03X#", frame.can_id & CAN_SFF_MASK);
  }
  out.append(buf, static_cast<size_t>(n));
  if (frame.can_id & CAN_RTR_FLAG) return out + "R";
  const int len = frame.can_dlc > CAN_MAX_DLEN ? CAN_MAX_DLEN : frame.can_dlc;
  for (int i = 0; i < len; ++i) {
    std::snprintf(buf, sizeof(buf), "%02X", frame.data[i]);
    out += buf;
  }
  return out;
}

bool parseCandumpLine(const std::string& line, can_frame* frame, double* timestamp_s, std::string* iface) {
  std::istringstream in(line);
  std::string ts, name, body;
  if (!(in >> ts >> name >> body)) return false;
  if (ts.size() < 3 || ts.front() != '(' || ts.back() != ')') return false;
  char* end = nullptr;
  const double t = std::strtod(ts.c_str() + 1, &end);
  if (end != ts.c_str() + ts.size() - 1) return false;
  const size_t hash = body.find('#');
  if (hash != 3 && hash != 8) return false;
  const unsigned long id = std::strtoul(body.substr(0, hash).c_str(), &end, 16);
  if (*end != '\0') return false;
  can_frame f{};
  if (hash == 3) {
    f.can_id = static_cast<canid_t>(id) & CAN_SFF_MASK;
  } else {
    f.can_id = static_cast<canid_t>(id);
    if (!(f.can_id & CAN_ERR_FLAG)) f.can_id = (f.can_id & CAN_EFF_MASK) | CAN_EFF_FLAG;
  }
  std::string data = body.substr(hash + 1);
  if (!data.empty() && data[0] == 'R') {
    f.can_id |= CAN_RTR_FLAG;
  } else {
    std::string hex;
    for (char c : data)
      if (c != '.') hex += c;
    if (hex.size() % 2 != 0 || hex.size() > 2 * CAN_MAX_DLEN) return false;
    for (size_t i = 0; i < hex.size(); i += 2) {
      const unsigned long b = std::strtoul(hex.substr(i, 2).c_str(), &end, 16);
      if (*end != '\0') return false;
      f.data[i / 2] = static_cast<__u8>(b);
    }
    f.can_dlc = static_cast<__u8>(hex.size() / 2);
  }
  if (frame) *frame = f;
  if (timestamp_s) *timestamp_s = t;
  if (iface) *iface = name;
  return true;
}

CandumpTrace::CandumpTrace(const std::string& path, std::string iface)
    : file_(path == "-" ? stderr : std::fopen(path.c_str(), "a")), owned_(path != "-"), iface_(std::move(iface)) {
  if (!file_) {
    throw std::runtime_error("cannot open CAN trace file " + path + ": " + std::strerror(errno));
  }
  if (owned_) std::setvbuf(file_, nullptr, _IOLBF, 0);
}

CandumpTrace::~CandumpTrace() {
  if (owned_) std::fclose(file_);
}

void CandumpTrace::log(const can_frame& frame) {
  timeval tv{};
  ::gettimeofday(&tv, nullptr);
  const std::string line =
      formatCandumpLine(frame, static_cast<double>(tv.tv_sec) + 1e-6 * static_cast<double>(tv.tv_usec), iface_);
  std::fprintf(file_, "%s\n", line.c_str());
}

}  // namespace can
}  // namespace binloc_drivers

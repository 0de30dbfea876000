#include <binloc_drivers/can/canopen_frames.h>

#include <cstdio>
#include <cstring>

namespace binloc_drivers {
namespace canopen {
namespace {

can_frame frame(canid_t id, uint8_t len) {
  can_frame f;
  std::memset(&f, 0, sizeof(f));
  f.can_id = id;
  f.can_dlc = len;
  return f;
}

bool plainStandard(const can_frame& f) { return !(f.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)); }

std::string hex32(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof(b), "0x%08X", v);
  return b;
}

}  // namespace

const char* nmtStateName(NmtState s) {
  switch (s) {
    case NmtState::kBootUp:
      return "boot-up";
    case NmtState::kStopped:
      return "stopped";
    case NmtState::kOperational:
      return "operational";
    case NmtState::kPreOperational:
      return "pre-operational";
  }
  return "unknown";
}

can_frame makeNmt(NmtCommand command, uint8_t node) {
  can_frame f = frame(kCobNmt, 2);
  f.data[0] = static_cast<uint8_t>(command);
  f.data[1] = node;
  return f;
}

bool parseNmt(const can_frame& f, NmtCommand* command, uint8_t* node) {
  if (!plainStandard(f) || f.can_id != kCobNmt || f.can_dlc != 2) return false;
  *command = static_cast<NmtCommand>(f.data[0]);
  *node = f.data[1];
  return true;
}

can_frame makeSync() { return frame(kCobSync, 0); }
bool isSync(const can_frame& f) { return plainStandard(f) && f.can_id == kCobSync; }

can_frame makeHeartbeat(uint8_t node, NmtState state) {
  can_frame f = frame(kCobHeartbeat + node, 1);
  f.data[0] = static_cast<uint8_t>(state);
  return f;
}

bool parseHeartbeat(const can_frame& f, uint8_t* node, NmtState* state) {
  if (!plainStandard(f) || (f.can_id & kCobFunctionMask) != kCobHeartbeat || f.can_dlc != 1) return false;
  *node = static_cast<uint8_t>(f.can_id & kCobNodeMask);
  *state = static_cast<NmtState>(f.data[0] & 0x7F);
  return *node != 0;
}

can_frame makeEmcy(uint8_t node, const Emcy& e) {
  can_frame f = frame(kCobEmcy + node, 8);
  putLe(f.data, e.code, 2);
  f.data[2] = e.error_register;
  std::memcpy(f.data + 3, e.vendor, 5);
  return f;
}

bool parseEmcy(const can_frame& f, uint8_t* node, Emcy* e) {
  if (!plainStandard(f) || (f.can_id & kCobFunctionMask) != kCobEmcy || f.can_dlc != 8) return false;
  *node = static_cast<uint8_t>(f.can_id & kCobNodeMask);
  if (*node == 0) return false;  // 0x080 itself is SYNC
  e->code = static_cast<uint16_t>(getLe(f.data, 2));
  e->error_register = f.data[2];
  std::memcpy(e->vendor, f.data + 3, 5);
  return true;
}

std::string emcyText(uint16_t code) {
  struct Known {
    uint16_t code, mask;
    const char* text;
  };
  // Most specific first; the mask selects how many leading digits must match.
  static const Known known[] = {
      {0x0000, 0xFF00, "error reset or no error"},
      {0x2310, 0xFFFF, "continuous over-current"},
      {0x2300, 0xFF00, "current on device output side"},
      {0x2000, 0xF000, "current"},
      {0x3000, 0xF000, "voltage"},
      {0x4000, 0xF000, "temperature"},
      {0x5000, 0xF000, "device hardware"},
      {0x6000, 0xF000, "device software"},
      {0x7000, 0xF000, "additional modules"},
      {0x8110, 0xFFFF, "CAN overrun (objects lost)"},
      {0x8120, 0xFFFF, "CAN in error passive mode"},
      {0x8130, 0xFFFF, "life guard or heartbeat error"},
      {0x8140, 0xFFFF, "recovered from bus-off"},
      {0x8250, 0xFFFF, "RPDO timeout"},
      {0x8100, 0xFF00, "communication"},
      {0x8611, 0xFFFF, "following error"},
      {0x8612, 0xFFFF, "reference limit"},
      {0x8600, 0xFF00, "positioning controller"},
      {0x8000, 0xF000, "monitoring"},
      {0x9000, 0xFF00, "external error"},
      {0xFF00, 0xFF00, "device specific"},
  };
  char b[8];
  std::snprintf(b, sizeof(b), "0x%04X", code);
  for (const Known& k : known) {
    if ((code & k.mask) == k.code) return std::string(b) + " " + k.text;
  }
  return std::string(b) + " generic error";
}

namespace sdo {

can_frame initiate(canid_t cob, uint8_t command_byte, uint16_t idx, uint8_t sub, const uint8_t* data4) {
  can_frame f = frame(cob, 8);
  f.data[0] = command_byte;
  putLe(f.data + 1, idx, 2);
  f.data[3] = sub;
  if (data4) std::memcpy(f.data + 4, data4, 4);
  return f;
}

can_frame segment(canid_t cob, uint8_t command_byte, const uint8_t* data7) {
  can_frame f = frame(cob, 8);
  f.data[0] = command_byte;
  if (data7) std::memcpy(f.data + 1, data7, 7);
  return f;
}

can_frame abort(canid_t cob, uint16_t idx, uint8_t sub, uint32_t code) {
  uint8_t d[4];
  putLe(d, code, 4);
  return initiate(cob, kCsAbort << 5, idx, sub, d);
}

uint32_t abortCode(const can_frame& f) { return static_cast<uint32_t>(getLe(f.data + 4, 4)); }

std::string abortText(uint32_t code) {
  static const struct {
    uint32_t code;
    const char* text;
  } known[] = {
      {0x05030000, "toggle bit not alternated"},
      {0x05040000, "SDO protocol timed out"},
      {0x05040001, "client/server command specifier not valid or unknown"},
      {0x05040005, "out of memory"},
      {0x06010000, "unsupported access to an object"},
      {0x06010001, "attempt to read a write only object"},
      {0x06010002, "attempt to write a read only object"},
      {0x06020000, "object does not exist in the object dictionary"},
      {0x06040041, "object cannot be mapped to the PDO"},
      {0x06040042, "the number and length of the objects to be mapped would exceed PDO length"},
      {0x06040043, "general parameter incompatibility"},
      {0x06040047, "general internal incompatibility in the device"},
      {0x06060000, "access failed due to a hardware error"},
      {0x06070010, "data type does not match, length of service parameter does not match"},
      {0x06070012, "data type does not match, length of service parameter too high"},
      {0x06070013, "data type does not match, length of service parameter too low"},
      {0x06090011, "sub-index does not exist"},
      {0x06090030, "invalid value for parameter (download only)"},
      {0x06090031, "value of parameter written too high (download only)"},
      {0x06090032, "value of parameter written too low (download only)"},
      {0x08000000, "general error"},
      {0x08000020, "data cannot be transferred or stored to the application"},
      {0x08000021, "data cannot be transferred or stored to the application because of local control"},
      {0x08000022, "data cannot be transferred or stored to the application because of the present device state"},
  };
  for (const auto& k : known) {
    if (k.code == code) return hex32(code) + " " + k.text;
  }
  return hex32(code) + " unknown abort code";
}

}  // namespace sdo

void putLe(uint8_t* p, uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) p[i] = static_cast<uint8_t>(value >> (8 * i));
}

uint64_t getLe(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}

int64_t getLeSigned(const uint8_t* p, int bytes) {
  const uint64_t v = getLe(p, bytes);
  const int shift = 64 - 8 * bytes;
  return static_cast<int64_t>(v << shift) >> shift;
}

}  // namespace canopen
}  // namespace binloc_drivers

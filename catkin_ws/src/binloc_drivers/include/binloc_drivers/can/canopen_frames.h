// CANopen (CiA 301) frame codecs: NMT, SYNC, heartbeat/boot-up, EMCY, SDO, PDO; SDO abort and
// EMCY code texts. Pure functions on struct can_frame; ROS-free.
#pragma once

#include <linux/can.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace binloc_drivers {
namespace canopen {

// Function codes of the pre-defined connection set (COB-ID = function code + node id).
constexpr canid_t kCobNmt = 0x000, kCobSync = 0x080, kCobEmcy = 0x080, kCobTpdo1 = 0x180, kCobRpdo1 = 0x200,
                  kCobTpdo2 = 0x280, kCobRpdo2 = 0x300, kCobSdoTx = 0x580, kCobSdoRx = 0x600, kCobHeartbeat = 0x700;
constexpr canid_t kCobFunctionMask = 0x780, kCobNodeMask = 0x07F;

enum class NmtCommand : uint8_t {
  kStart = 0x01,
  kStop = 0x02,
  kEnterPreOperational = 0x80,
  kResetNode = 0x81,
  kResetCommunication = 0x82
};
enum class NmtState : uint8_t { kBootUp = 0x00, kStopped = 0x04, kOperational = 0x05, kPreOperational = 0x7F };
const char* nmtStateName(NmtState s);

can_frame makeNmt(NmtCommand command, uint8_t node);  // node 0 = every node
bool parseNmt(const can_frame& f, NmtCommand* command, uint8_t* node);
can_frame makeSync();
bool isSync(const can_frame& f);
can_frame makeHeartbeat(uint8_t node, NmtState state);
bool parseHeartbeat(const can_frame& f, uint8_t* node, NmtState* state);

struct Emcy {
  uint16_t code = 0;           // CiA 301 / 402 error code (0 = error reset)
  uint8_t error_register = 0;  // object 0x1001
  uint8_t vendor[5] = {0, 0, 0, 0, 0};
};
can_frame makeEmcy(uint8_t node, const Emcy& e);
bool parseEmcy(const can_frame& f, uint8_t* node, Emcy* e);
std::string emcyText(uint16_t code);  // "0x8611 following error"

// SDO (expedited and segmented); client requests go to 0x600+node, server responses to 0x580+node.
namespace sdo {
// Client command specifiers (byte 0, bits 7..5) and server command specifiers.
constexpr uint8_t kCcsDownloadSegment = 0, kCcsInitiateDownload = 1, kCcsInitiateUpload = 2, kCcsUploadSegment = 3,
                  kCsAbort = 4;
constexpr uint8_t kScsUploadSegment = 0, kScsDownloadSegment = 1, kScsInitiateUpload = 2, kScsInitiateDownload = 3;
// Longest segmented transfer accepted (either side): a peer that never ends one cannot make
// the other grow without bound.
constexpr size_t kMaxSegmentedBytes = 4096;
constexpr uint32_t kAbortToggle = 0x05030000, kAbortTimeout = 0x05040000, kAbortOutOfMemory = 0x05040005,
                   kAbortCommandSpecifier = 0x05040001, kAbortUnsupportedAccess = 0x06010000,
                   kAbortWriteOnly = 0x06010001, kAbortReadOnly = 0x06010002, kAbortNoObject = 0x06020000,
                   kAbortNotMappable = 0x06040041, kAbortPdoLength = 0x06040042, kAbortTypeLength = 0x06070010,
                   kAbortTooLong = 0x06070012, kAbortTooShort = 0x06070013, kAbortNoSubindex = 0x06090011,
                   kAbortValueRange = 0x06090030, kAbortGeneral = 0x08000000, kAbortDeviceState = 0x08000022;

inline uint8_t commandSpecifier(const can_frame& f) { return f.data[0] >> 5; }
inline uint16_t index(const can_frame& f) { return static_cast<uint16_t>(f.data[1] | (f.data[2] << 8)); }
inline uint8_t subindex(const can_frame& f) { return f.data[3]; }

// Frame builders; `cob` is the full COB-ID (0x600+node for requests, 0x580+node for responses).
can_frame initiate(canid_t cob, uint8_t command_byte, uint16_t index, uint8_t sub, const uint8_t* data4);
can_frame segment(canid_t cob, uint8_t command_byte, const uint8_t* data7);
can_frame abort(canid_t cob, uint16_t index, uint8_t sub, uint32_t code);
uint32_t abortCode(const can_frame& f);
std::string abortText(uint32_t code);  // "0x06020000 object does not exist in the object dictionary"
}  // namespace sdo

// PDO mapping entries as written to 0x16xx / 0x1Axx: index << 16 | sub << 8 | bit length.
struct PdoEntry {
  uint16_t index;
  uint8_t sub;
  uint8_t bits;
};
inline uint32_t encodeMapping(const PdoEntry& e) {
  return (static_cast<uint32_t>(e.index) << 16) | (static_cast<uint32_t>(e.sub) << 8) | e.bits;
}
inline PdoEntry decodeMapping(uint32_t v) {
  return PdoEntry{static_cast<uint16_t>(v >> 16), static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)};
}
constexpr uint32_t kPdoCobInvalid = 0x80000000u;  // bit 31 of the COB-ID entry: PDO not valid

// Little-endian field access.
void putLe(uint8_t* p, uint64_t value, int bytes);
uint64_t getLe(const uint8_t* p, int bytes);
int64_t getLeSigned(const uint8_t* p, int bytes);

}  // namespace canopen
}  // namespace binloc_drivers

// ObjectDictionary: the drive-side object dictionary of CiA 301 (entries by index/sub-index,
// access rights, PDO mappability, defaults), with SDO access checks that answer with the
// standard abort codes, and application access without checks. ROS-free.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace binloc_drivers {
namespace canopen {

enum class Access { kReadOnly, kWriteOnly, kReadWrite, kConst };

struct ObjectEntry {
  uint16_t index = 0;
  uint8_t sub = 0;
  uint8_t size = 0;  // bytes; 0 = variable length (VISIBLE_STRING)
  Access access = Access::kReadWrite;
  bool mappable = false;
  bool is_signed = false;
  std::vector<uint8_t> value, default_value;
};

class ObjectDictionary {
 public:
  // Called on every SDO write before the value is stored; returns 0 to accept it or an SDO
  // abort code to refuse it (the value is then left unchanged).
  using WriteHook = std::function<uint32_t(const ObjectEntry& entry, const std::vector<uint8_t>& data)>;

  void add(uint16_t index, uint8_t sub, uint8_t size, Access access, bool mappable, int64_t value,
           bool is_signed = false);
  void addString(uint16_t index, uint8_t sub, Access access, const std::string& value);
  void setWriteHook(WriteHook hook) { hook_ = std::move(hook); }

  // SDO access: 0 or an abort code (0x06020000, 0x06090011, 0x06010001/2, 0x060700xx, hook's).
  uint32_t sdoRead(uint16_t index, uint8_t sub, std::vector<uint8_t>* out) const;
  uint32_t sdoWrite(uint16_t index, uint8_t sub, const std::vector<uint8_t>& data);
  // Checks only (object exists and is writable), for the start of a segmented download.
  uint32_t checkWritable(uint16_t index, uint8_t sub) const;

  // Application access (no rights checks). get() of a missing entry returns 0.
  const ObjectEntry* find(uint16_t index, uint8_t sub) const;
  int64_t get(uint16_t index, uint8_t sub) const;
  void set(uint16_t index, uint8_t sub, int64_t value);
  std::string getString(uint16_t index, uint8_t sub) const;
  void restoreDefaults(uint16_t first_index, uint16_t last_index);

 private:
  static uint32_t key(uint16_t index, uint8_t sub) { return (static_cast<uint32_t>(index) << 8) | sub; }
  uint32_t locate(uint16_t index, uint8_t sub, const ObjectEntry** entry) const;
  std::map<uint32_t, ObjectEntry> entries_;
  WriteHook hook_;
};

}  // namespace canopen
}  // namespace binloc_drivers

#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/object_dictionary.h>

namespace binloc_drivers {
namespace canopen {

void ObjectDictionary::add(uint16_t index, uint8_t sub, uint8_t size, Access access, bool mappable, int64_t value,
                           bool is_signed) {
  ObjectEntry e;
  e.index = index;
  e.sub = sub;
  e.size = size;
  e.access = access;
  e.mappable = mappable;
  e.is_signed = is_signed;
  e.value.resize(size);
  putLe(e.value.data(), static_cast<uint64_t>(value), size);
  e.default_value = e.value;
  entries_[key(index, sub)] = e;
}

void ObjectDictionary::addString(uint16_t index, uint8_t sub, Access access, const std::string& value) {
  ObjectEntry e;
  e.index = index;
  e.sub = sub;
  e.size = 0;
  e.access = access;
  e.value.assign(value.begin(), value.end());
  e.default_value = e.value;
  entries_[key(index, sub)] = e;
}

uint32_t ObjectDictionary::locate(uint16_t index, uint8_t sub, const ObjectEntry** entry) const {
  const auto it = entries_.find(key(index, sub));
  if (it != entries_.end()) {
    *entry = &it->second;
    return 0;
  }
  const auto first = entries_.lower_bound(key(index, 0));
  const bool index_exists = first != entries_.end() && first->second.index == index;
  return index_exists ? sdo::kAbortNoSubindex : sdo::kAbortNoObject;
}

uint32_t ObjectDictionary::sdoRead(uint16_t index, uint8_t sub, std::vector<uint8_t>* out) const {
  const ObjectEntry* e = nullptr;
  if (const uint32_t code = locate(index, sub, &e)) return code;
  if (e->access == Access::kWriteOnly) return sdo::kAbortWriteOnly;
  *out = e->value;
  return 0;
}

uint32_t ObjectDictionary::checkWritable(uint16_t index, uint8_t sub) const {
  const ObjectEntry* e = nullptr;
  if (const uint32_t code = locate(index, sub, &e)) return code;
  if (e->access == Access::kReadOnly || e->access == Access::kConst) return sdo::kAbortReadOnly;
  return 0;
}

uint32_t ObjectDictionary::sdoWrite(uint16_t index, uint8_t sub, const std::vector<uint8_t>& data) {
  if (const uint32_t code = checkWritable(index, sub)) return code;
  ObjectEntry& e = entries_[key(index, sub)];
  if (e.size != 0 && data.size() != e.size) {
    return data.size() > e.size ? sdo::kAbortTooLong : sdo::kAbortTooShort;
  }
  if (hook_) {
    if (const uint32_t code = hook_(e, data)) return code;
  }
  e.value = data;
  return 0;
}

const ObjectEntry* ObjectDictionary::find(uint16_t index, uint8_t sub) const {
  const auto it = entries_.find(key(index, sub));
  return it == entries_.end() ? nullptr : &it->second;
}

int64_t ObjectDictionary::get(uint16_t index, uint8_t sub) const {
  const ObjectEntry* e = find(index, sub);
  if (!e || e->size == 0) return 0;
  const int n = e->size;
  return e->is_signed ? getLeSigned(e->value.data(), n) : static_cast<int64_t>(getLe(e->value.data(), n));
}

void ObjectDictionary::set(uint16_t index, uint8_t sub, int64_t value) {
  auto it = entries_.find(key(index, sub));
  if (it == entries_.end() || it->second.size == 0) return;
  putLe(it->second.value.data(), static_cast<uint64_t>(value), it->second.size);
}

std::string ObjectDictionary::getString(uint16_t index, uint8_t sub) const {
  const ObjectEntry* e = find(index, sub);
  return e ? std::string(e->value.begin(), e->value.end()) : std::string();
}

void ObjectDictionary::restoreDefaults(uint16_t first_index, uint16_t last_index) {
  for (auto& kv : entries_) {
    if (kv.second.index >= first_index && kv.second.index <= last_index) kv.second.value = kv.second.default_value;
  }
}

}  // namespace canopen
}  // namespace binloc_drivers

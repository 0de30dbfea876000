#include "can_neck_params.h"

#include <cmath>
#include <functional>

namespace binloc_drivers {

namespace {
using canopen::NeckDriveConfig;
using XmlRpc::XmlRpcValue;

// One table per kind: a parameter's name and where it goes, read at the top level and in
// each joint's entry alike.
struct DoubleParam {
  const char* name;
  double& (*field)(NeckDriveConfig&);
};
struct IntParam {
  const char* name;
  int& (*field)(NeckDriveConfig&);
};
const DoubleParam kDoubles[] = {
    {"sdo_timeout", [](NeckDriveConfig& c) -> double& { return c.sdo.timeout_s; }},
    {"boot_timeout", [](NeckDriveConfig& c) -> double& { return c.boot_timeout_s; }},
    {"retry_period", [](NeckDriveConfig& c) -> double& { return c.retry_period_s; }},
    {"counts_per_revolution", [](NeckDriveConfig& c) -> double& { return c.counts_per_revolution; }},
    {"position_offset", [](NeckDriveConfig& c) -> double& { return c.position_offset; }},
    {"home_position", [](NeckDriveConfig& c) -> double& { return c.home_position; }},
    {"position_min", [](NeckDriveConfig& c) -> double& { return c.limits.position_min; }},
    {"position_max", [](NeckDriveConfig& c) -> double& { return c.limits.position_max; }},
    {"velocity_max", [](NeckDriveConfig& c) -> double& { return c.limits.velocity_max; }},
    {"acceleration_max", [](NeckDriveConfig& c) -> double& { return c.limits.acceleration_max; }},
    {"following_error_window", [](NeckDriveConfig& c) -> double& { return c.following_error_window; }},
    {"command_timeout", [](NeckDriveConfig& c) -> double& { return c.command_timeout_s; }},
};
const IntParam kInts[] = {
    {"node_id", [](NeckDriveConfig& c) -> int& { return c.node_id; }},
    {"heartbeat_period_ms", [](NeckDriveConfig& c) -> int& { return c.heartbeat_period_ms; }},
    {"sdo_retries", [](NeckDriveConfig& c) -> int& { return c.sdo.max_retries; }},
    {"master_heartbeat_timeout_ms", [](NeckDriveConfig& c) -> int& { return c.master_heartbeat_timeout_ms; }},
    {"connection_loss_reaction", [](NeckDriveConfig& c) -> int& { return c.connection_loss_reaction; }},
};
// A joint's entry may also hold these (the rest of the known names are the tables').
const char* const kJointOnly[] = {
    "name", "parent_frame", "child_frame", "axis", "home_at_start", "mode", "resume_after_heartbeat_loss"};

class Reader {
 public:
  explicit Reader(const XmlRpcValue& v) : v_(v) {}
  bool has(const char* key) const { return v_.getType() == XmlRpcValue::TypeStruct && v_.hasMember(key); }
  const XmlRpcValue& at(const char* key) const { return v_[key]; }
  // Each: false (and *why) if present with a wrong type; untouched if absent.
  bool get(const char* key, double* out, std::string* why) const {
    if (!has(key)) return true;
    const XmlRpcValue& x = at(key);
    if (x.getType() == XmlRpcValue::TypeDouble)
      *out = static_cast<const double&>(x);
    else if (x.getType() == XmlRpcValue::TypeInt)
      *out = static_cast<const int&>(x);
    else
      return wrong(key, "a number", why);
    return true;
  }
  bool get(const char* key, int* out, std::string* why) const {
    if (!has(key)) return true;
    if (at(key).getType() != XmlRpcValue::TypeInt) return wrong(key, "an integer", why);
    *out = static_cast<const int&>(at(key));
    return true;
  }
  bool get(const char* key, bool* out, std::string* why) const {
    if (!has(key)) return true;
    if (at(key).getType() != XmlRpcValue::TypeBoolean) return wrong(key, "true or false", why);
    *out = static_cast<const bool&>(at(key));
    return true;
  }
  bool get(const char* key, std::string* out, std::string* why) const {
    if (!has(key)) return true;
    if (at(key).getType() != XmlRpcValue::TypeString) return wrong(key, "a string", why);
    *out = static_cast<const std::string&>(at(key));
    return true;
  }

 private:
  static bool wrong(const char* key, const char* expected, std::string* why) {
    *why = std::string(key) + " must be " + expected;
    return false;
  }
  const XmlRpcValue& v_;
};

// The drive parameters present in `r`, over the values already in *c.
bool readDrive(const Reader& r, NeckDriveConfig* c, std::string* why) {
  for (const DoubleParam& p : kDoubles) {
    if (!r.get(p.name, &p.field(*c), why)) return false;
  }
  for (const IntParam& p : kInts) {
    if (!r.get(p.name, &p.field(*c), why)) return false;
  }
  if (!r.get("home_at_start", &c->home_at_start, why)) return false;
  if (!r.get("resume_after_heartbeat_loss", &c->resume_after_heartbeat_loss, why)) return false;
  std::string mode = c->start_in_position_mode ? "position" : "velocity";
  if (!r.get("mode", &mode, why)) return false;
  if (mode != "velocity" && mode != "position") {
    *why = "mode must be velocity or position (the drive mode until the first command), got " + mode;
    return false;
  }
  c->start_in_position_mode = mode == "position";
  return true;
}

bool knownJointKey(const std::string& key) {
  for (const char* k : kJointOnly)
    if (key == k) return true;
  for (const DoubleParam& p : kDoubles)
    if (key == p.name) return true;
  for (const IntParam& p : kInts)
    if (key == p.name) return true;
  return false;
}

bool readAxis(const Reader& r, std::array<double, 3>* axis, std::string* why) {
  if (!r.has("axis")) return true;
  const XmlRpcValue& a = r.at("axis");
  bool ok = a.getType() == XmlRpcValue::TypeArray && a.size() == 3;
  std::array<double, 3> v{};
  for (int i = 0; ok && i < 3; ++i) {
    const XmlRpcValue& x = a[i];
    ok = x.getType() == XmlRpcValue::TypeDouble || x.getType() == XmlRpcValue::TypeInt;
    if (ok) v[i] = x.getType() == XmlRpcValue::TypeDouble ? static_cast<const double&>(x) : static_cast<const int&>(x);
  }
  const double norm = ok ? std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) : 0.0;
  if (!(norm > 1e-9 && std::isfinite(norm))) {
    *why = "axis must be a non-zero vector of 3 numbers, as [0, 0, 1] for a pan joint";
    return false;
  }
  for (int i = 0; i < 3; ++i) (*axis)[i] = v[i] / norm;
  return true;
}

std::string jointLabel(size_t i, const std::string& name) {
  return "joints[" + std::to_string(i) + "]" + (name.empty() ? std::string() : " (" + name + ")");
}
}  // namespace

std::string parseCanNeckParams(const XmlRpcValue& params, CanNeckParams* out) {
  const Reader top(params);
  std::string why;
  CanNeckParams p;
  canopen::CanopenNetworkConfig& n = p.network;
  int error_mask = static_cast<int>(n.bus_options.error_mask);
  NeckDriveConfig defaults;
  std::string joint_name = "neck_joint", parent = "neck_link", child = "head";
  if (!top.get("bus_url", &n.bus_url, &why) || !top.get("sync_period", &n.sync_period_s, &why) ||
      !top.get("retry_period", &n.reconnect_period_s, &why) || !top.get("trace", &n.bus_options.trace_path, &why) ||
      !top.get("error_mask", &error_mask, &why) ||
      !top.get("restart_timeout_ms", &n.bus_options.restart_timeout_ms, &why) ||
      !top.get("master_node_id", &n.master_node_id, &why) ||
      !top.get("master_heartbeat_ms", &n.master_heartbeat_ms, &why) ||
      !top.get("realtime_priority", &p.realtime_priority, &why) ||
      !top.get("service_timeout", &p.service_timeout, &why) || !top.get("joint_name", &joint_name, &why) ||
      !top.get("parent_frame", &parent, &why) || !top.get("child_frame", &child, &why) ||
      !readDrive(top, &defaults, &why)) {
    return why;
  }
  n.bus_options.error_mask = static_cast<can_err_mask_t>(error_mask) & CAN_ERR_MASK;
  why = n.validate();
  if (!why.empty()) return why;
  if (!(p.service_timeout > 0.0)) return "service_timeout must be a time > 0 s (how long ~enable waits)";

  if (!top.has("joints")) {
    CanNeckJoint j;
    j.name = joint_name;
    j.drive = defaults;
    j.parent_frame = parent;
    j.child_frame = child;
    p.joints.push_back(j);
  } else {
    const XmlRpcValue& list = top.at("joints");
    if (list.getType() != XmlRpcValue::TypeArray || list.size() == 0) {
      return "joints must be a non-empty list of {name: ..., node_id: ...} entries (or leave it out for one joint)";
    }
    for (int i = 0; i < list.size(); ++i) {
      const Reader r(list[i]);
      CanNeckJoint j;
      const std::string at = jointLabel(i, "");
      if (list[i].getType() != XmlRpcValue::TypeStruct) return at + " must be a dictionary {name: ..., node_id: ...}";
      if (!r.get("name", &j.name, &why)) return at + ": " + why;
      if (j.name.empty()) return at + ": name is missing: give every joint its name (as in joint_states)";
      const std::string label = jointLabel(i, j.name);
      for (auto it = list[i].begin(); it != list[i].end(); ++it) {
        if (!knownJointKey(it->first)) return label + ": unknown parameter '" + it->first + "' (a typo?)";
      }
      j.drive = defaults;
      j.parent_frame = i == 0 ? parent : p.joints.back().child_frame;
      j.child_frame = i == 0 ? child : "";
      if (!readDrive(r, &j.drive, &why) || !r.get("parent_frame", &j.parent_frame, &why) ||
          !r.get("child_frame", &j.child_frame, &why) || !readAxis(r, &j.axis, &why)) {
        return label + ": " + why;
      }
      p.joints.push_back(j);
    }
  }
  for (size_t i = 0; i < p.joints.size(); ++i) {
    const CanNeckJoint& j = p.joints[i];
    const std::string label = jointLabel(i, j.name);
    why = j.drive.validate();
    if (why.empty()) why = n.validateDrive(j.drive);
    if (!why.empty()) return p.joints.size() == 1 && !top.has("joints") ? why : label + ": " + why;
    for (size_t k = 0; k < i; ++k) {
      if (p.joints[k].name == j.name) return label + ": name used twice: give every joint its own name";
      if (p.joints[k].drive.node_id == j.drive.node_id) {
        return label + ": node_id " + std::to_string(j.drive.node_id) + " is already joint " + p.joints[k].name +
               "'s: give every joint its own node_id";
      }
    }
    if (!j.child_frame.empty() && j.parent_frame.empty()) return label + ": child_frame needs a parent_frame";
  }
  *out = p;
  return "";
}

}  // namespace binloc_drivers

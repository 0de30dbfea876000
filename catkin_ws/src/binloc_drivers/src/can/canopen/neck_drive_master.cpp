#include <binloc_drivers/can/neck_drive_master.h>

#include <cmath>
#include <cstdio>

#include "binloc/rt/angles.h"

namespace binloc_drivers {
namespace canopen {

using cia402::State;

namespace {
using binloc::kTwoPi;

std::string hex(uint32_t v, int digits) {
  char b[16];
  std::snprintf(b, sizeof(b), "0x%0*X", digits, v);
  return b;
}

const char* modeName(int8_t m) {
  switch (m) {
    case cia402::kModeProfileVelocity:
      return "profile velocity (3)";
    case cia402::kModeCyclicSyncPosition:
      return "cyclic synchronous position (8)";
    case cia402::kModeCyclicSyncVelocity:
      return "cyclic synchronous velocity (9)";
  }
  return "none";
}

const char* reactionName(int code) {
  switch (code) {
    case 1:
      return "fault (1)";
    case 2:
      return "disable voltage (2)";
    case 3:
      return "quick stop (3)";
  }
  return "no action (0)";
}

// 0x608F:1-2, 0x6091:1-2, 0x6092:1-2, in the order of units_.
constexpr uint16_t kUnitIndex[6] = {0x608F, 0x608F, 0x6091, 0x6091, 0x6092, 0x6092};

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f s", s);
  return b;
}
}  // namespace

const char* phaseName(MasterPhase p) {
  switch (p) {
    case MasterPhase::kBusDown:
      return "bus down";
    case MasterPhase::kResetting:
      return "waiting for boot-up";
    case MasterPhase::kConfiguring:
      return "configuring";
    case MasterPhase::kStarting:
      return "starting";
    case MasterPhase::kRunning:
      return "running";
    case MasterPhase::kHeartbeatLost:
      return "heartbeat lost";
    case MasterPhase::kConfigFailed:
      return "configuration failed";
  }
  return "?";
}

NeckDriveMaster::NeckDriveMaster(const NeckDriveConfig& config, double sync_period_s, uint8_t master_node_id,
                                 Sender send)
    : config_(config),
      sync_period_s_(sync_period_s),
      master_node_id_(master_node_id),
      send_(std::move(send)),
      sdo_(static_cast<uint8_t>(config.node_id), config.sdo, [this](const can_frame& f) { return this->send(f); }),
      setpoint_(config.limits) {
  position_mode_ = config_.start_in_position_mode;
  mode_ = position_mode_ ? cia402::kModeCyclicSyncPosition : cia402::kModeProfileVelocity;
}

NeckDriveMaster::~NeckDriveMaster() = default;

long NeckDriveMaster::toCounts(double joint) const {
  return std::lround((joint + config_.position_offset) * config_.counts_per_revolution / kTwoPi);
}

double NeckDriveMaster::toJoint(double counts) const {
  return counts * kTwoPi / config_.counts_per_revolution - config_.position_offset;
}

bool NeckDriveMaster::send(const can_frame& f) { return bus_open_ && send_(f); }

// ---- requests (any thread) -------------------------------------------------------------

// A non-finite command is not taken: clamping NaN (std::min/max) would give the limit, full
// speed or the end stop. It does not feed the watchdog either, so only NaNs stop the joint.
void NeckDriveMaster::commandVelocity(double velocity, double now) {
  if (!std::isfinite(velocity)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.has_command = true;
  inbox_.position_mode = false;
  inbox_.value = velocity;
  inbox_.time = now;
}

void NeckDriveMaster::commandPosition(double position, double now) {
  if (!std::isfinite(position)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.has_command = true;
  inbox_.position_mode = true;
  inbox_.value = position;
  inbox_.time = now;
}

void NeckDriveMaster::enable() {
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.enable = true;
  inbox_.disable = false;
}

void NeckDriveMaster::disable() {
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.disable = true;
  inbox_.enable = inbox_.recover = false;
}

void NeckDriveMaster::recover() {
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.recover = true;
  inbox_.disable = false;
}

NeckDriveStatus NeckDriveMaster::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

// ---- the cycle ---------------------------------------------------------------------------

bool NeckDriveMaster::step(double now) {
  takeRequests(now);
  in_cycle_ = false;
  if (!bus_open_) return false;
  supervise(now);
  if (phase_ == MasterPhase::kRunning || phase_ == MasterPhase::kHeartbeatLost ||
      phase_ == MasterPhase::kStarting) {  // SYNC from the start: TPDOs answer it
    control(now);
    writeRpdos();
    if (guarding_ && !bus_off_ && now >= next_guard_) {
      // Node guarding (a drive without a heartbeat consumer): the request is the drive's sign
      // of life of its master, the answer ours of the drive (taken as its heartbeat).
      can_frame g{};
      g.can_id = (kCobHeartbeat + static_cast<canid_t>(config_.node_id)) | CAN_RTR_FLAG;
      g.can_dlc = 1;
      send(g);
      next_guard_ = now + guard_ms_ * 1e-3;
    }
  }
  return in_cycle_;
}

void NeckDriveMaster::takeRequests(double now) {
  Inbox in;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    in = inbox_;
    inbox_ = Inbox();
  }
  if (in.has_command) {
    if (!has_command_ || in.position_mode != position_mode_) {
      // Mode change: continue from where the joint is, at the speed the setpoint had; the
      // first target is then the joint's position at this SYNC, the next in the sequence of
      // 0x607A values sent so far (control()).
      setpoint_.reset(toJoint(static_cast<double>(position_counts_)), setpoint_.velocity());
    }
    has_command_ = true;
    position_mode_ = in.position_mode;
    command_value_ = in.value;
    command_time_ = in.time;
  }
  if (in.disable) {
    enable_requested_ = false;
    fault_reset_requested_ = false;
    // Nothing re-enables a drive its operator disabled, whatever outage comes next.
    enabled_before_outage_ = enabled_at_heartbeat_loss_ = heartbeat_recovery_ = false;
  }
  if (in.enable) enable_requested_ = true;
  if (in.recover) {
    enable_requested_ = true;
    fault_reset_requested_ = true;
    fault_reset_pulses_ = 0;
    if (phase_ == MasterPhase::kHeartbeatLost || phase_ == MasterPhase::kConfigFailed ||
        phase_ == MasterPhase::kResetting) {
      note_ = "recover: restarting the drive's bring-up";
      if (bus_open_) enterResetting(now);
    }
    fault_text_.clear();
  }
}

void NeckDriveMaster::onBusOpened(const std::string& url, double now) {
  bus_open_ = true;
  bus_off_ = false;
  bus_url_ = url;
  note_ = "connected to " + url;
  enterResetting(now);
}

void NeckDriveMaster::onBusDown(const std::string& why, double) {
  bus_open_ = false;
  sdo_.cancel();
  enabled_before_outage_ = enable_requested_;
  fail(MasterPhase::kBusDown, why);
}

void NeckDriveMaster::onBusOff(bool bus_off, double now) {
  bus_off_ = bus_off;
  if (bus_off) {
    enabled_before_outage_ = enable_requested_;
    note_ = "bus-off: waiting for the controller to restart";
    return;
  }
  // Nothing could be heard during the bus-off: do not blame the drive's heartbeat for it.
  last_heartbeat_ = now;
  have_tpdo1_ = have_tpdo2_ = false;  // the drive image is stale: decide on fresh TPDOs only
  awaiting_tpdo_ = false;
  note_ = "bus restarted after bus-off";
  if (config_.resume_after_comm_outage && enabled_before_outage_) {
    enable_requested_ = true;
    fault_reset_requested_ = true;  // a drive that faulted on the lost SYNC is reset once
    fault_reset_pulses_ = 0;
  }
}

void NeckDriveMaster::onFrame(const can_frame& f, double now) {
  const canid_t id = static_cast<canid_t>(config_.node_id);
  if (sdo_.onFrame(f, now)) return;
  uint8_t node;
  NmtState nmt;
  if (parseHeartbeat(f, &node, &nmt) && node == id) {
    last_heartbeat_ = now;
    nmt_ = nmt;
    if (nmt == NmtState::kBootUp) {
      if (phase_ == MasterPhase::kConfiguring) {
        // A second boot-up while configuring (its power-on one crossed our NMT reset): start the
        // configuration again; nothing was enabled yet.
        enabled_before_outage_ = false;
      } else if (phase_ != MasterPhase::kResetting) {
        // A reboot nobody asked for (power loss, emergency stop): never resume motion by itself.
        note_ = "drive node " + std::to_string(id) +
                " rebooted unexpectedly (power loss or emergency stop?): reconfiguring it, disabled until enable";
        enabled_before_outage_ = enable_requested_ = false;
        enabled_at_heartbeat_loss_ = heartbeat_recovery_ = false;
      }
      if (phase_ != MasterPhase::kConfigFailed) enterConfiguring(now);
    } else if (phase_ == MasterPhase::kHeartbeatLost && config_.resume_after_heartbeat_loss) {
      // The drive is heard again without having rebooted (frames lost, a cable out for a
      // while): its state is unknown, so bring it up again, and enable it once if it was.
      note_ = "drive node " + std::to_string(id) + " heartbeat back: new bring-up" +
              (enabled_at_heartbeat_loss_ ? ", then enabling it once (automatic recovery)" : " (it was not enabled)");
      enabled_before_outage_ = heartbeat_recovery_ = enabled_at_heartbeat_loss_;
      enabled_at_heartbeat_loss_ = false;
      bringup_fault_ = true;  // the heartbeat-lost text ends when the bring-up does
      enterResetting(now);
    }
    return;
  }
  Emcy e;
  if (parseEmcy(f, &node, &e) && node == id) {
    ++emcy_count_;
    last_emcy_ = "EMCY " + emcyText(e.code) + ", error register " + hex(e.error_register, 2);
    return;
  }
  if (f.can_id == kCobTpdo1 + id && f.can_dlc >= 3) {
    statusword_ = static_cast<uint16_t>(getLe(f.data, 2));
    mode_display_ = static_cast<int8_t>(f.data[2]);
    have_tpdo1_ = true;
    if (phase_ == MasterPhase::kStarting) phase_ = MasterPhase::kRunning;
  } else if (f.can_id == kCobTpdo2 + id && f.can_dlc >= 8) {
    position_counts_ = static_cast<long>(getLeSigned(f.data, 4));
    velocity_counts_ = static_cast<long>(getLeSigned(f.data + 4, 4));
    have_tpdo2_ = true;
    awaiting_tpdo_ = false;
    sample_time_ = now;
  }
}

void NeckDriveMaster::fail(MasterPhase phase, const std::string& why) {
  phase_ = phase;
  fault_text_ = why;
  // Faults of the bus or of the bring-up end by themselves once the drive is up again.
  bringup_fault_ =
      phase == MasterPhase::kBusDown || phase == MasterPhase::kResetting || phase == MasterPhase::kConfigFailed;
}

// ---- bring-up ------------------------------------------------------------------------------

void NeckDriveMaster::enterResetting(double now) {
  ++attempts_;
  phase_ = MasterPhase::kResetting;
  sdo_.cancel();
  have_tpdo1_ = have_tpdo2_ = false;
  deadline_ = now + config_.boot_timeout_s;
  send(makeNmt(NmtCommand::kResetCommunication, static_cast<uint8_t>(config_.node_id)));
}

void NeckDriveMaster::enterConfiguring(double now) {
  phase_ = MasterPhase::kConfiguring;
  sdo_.cancel();
  have_tpdo1_ = have_tpdo2_ = false;  // the image of the drive before its boot-up is stale
  buildConfiguration();
  step_index_ = 0;
  deadline_ = now;
}

void NeckDriveMaster::buildConfiguration() {
  const uint32_t id = config_.node_id;
  steps_.clear();
  auto read = [&](const std::string& what, uint16_t i, uint8_t s, bool optional = false) {
    steps_.push_back(ConfigStep{what, true, i, s, 0, 0, optional});
  };
  auto write = [&](const std::string& what, uint16_t i, uint8_t s, uint32_t v, uint8_t size, bool optional = false) {
    steps_.push_back(ConfigStep{what, false, i, s, v, size, optional});
  };
  read("device type", 0x1000, 0);
  read("device name", 0x1008, 0, true);
  read("supported drive modes", 0x6502, 0);
  for (int k = 0; k < 6; ++k) {
    units_read_[k] = false;
    read("position units " + hex(kUnitIndex[k], 4) + ":" + std::to_string(k % 2 + 1), kUnitIndex[k],
         static_cast<uint8_t>(k % 2 + 1), true);
  }
  write("heartbeat producer time", 0x1017, 0, static_cast<uint32_t>(config_.heartbeat_period_ms), 2);
  consumer_ok_ = reaction_ok_ = true;
  guarding_ = false;
  write("heartbeat consumer time for the master", 0x1016, 1,
        (static_cast<uint32_t>(master_node_id_) << 16) | static_cast<uint32_t>(config_.master_heartbeat_timeout_ms), 4,
        true);
  write("abort connection option", 0x6007, 0, static_cast<uint32_t>(config_.connection_loss_reaction), 2, true);
  write("communication cycle period", 0x1006, 0, static_cast<uint32_t>(std::lround(sync_period_s_ * 1e6)), 4);
  struct Pdo {
    const char* name;
    uint16_t comm, map;
    uint32_t cob;
    std::vector<PdoEntry> entries;
  };
  const Pdo pdos[] = {
      {"TPDO1", 0x1800, 0x1A00, kCobTpdo1 + id, {{0x6041, 0, 16}, {0x6061, 0, 8}}},
      {"TPDO2", 0x1801, 0x1A01, kCobTpdo2 + id, {{0x6064, 0, 32}, {0x606C, 0, 32}}},
      {"RPDO1", 0x1400, 0x1600, kCobRpdo1 + id, {{0x6040, 0, 16}, {0x6060, 0, 8}}},
      {"RPDO2", 0x1401, 0x1601, kCobRpdo2 + id, {{0x607A, 0, 32}, {0x60FF, 0, 32}}},
  };
  for (const Pdo& p : pdos) {
    const std::string n = p.name;
    // CiA 301 order: invalidate, clear the mapping, map, set the count, synchronous, validate.
    write(n + " invalidate", p.comm, 1, p.cob | kPdoCobInvalid, 4);
    write(n + " clear mapping", p.map, 0, 0, 1);
    for (size_t k = 0; k < p.entries.size(); ++k) {
      write(n + " map " + hex(p.entries[k].index, 4), p.map, static_cast<uint8_t>(k + 1), encodeMapping(p.entries[k]),
            4);
    }
    write(n + " mapping count", p.map, 0, static_cast<uint32_t>(p.entries.size()), 1);
    write(n + " synchronous", p.comm, 2, 1, 1);
    write(n + " validate", p.comm, 1, p.cob, 4);
  }
  const double cpr = config_.counts_per_revolution / kTwoPi;
  const JointLimits& l = config_.limits;
  const auto acc = static_cast<uint32_t>(std::lround(l.acceleration_max * cpr));
  write("profile acceleration", 0x6083, 0, acc, 4);
  write("profile deceleration", 0x6084, 0, acc, 4);
  write("quick stop deceleration", 0x6085, 0, 2 * acc, 4);
  write("following error window", 0x6065, 0, static_cast<uint32_t>(std::lround(config_.following_error_window * cpr)),
        4);
  write("software position limit min", 0x607D, 1,
        static_cast<uint32_t>(toCounts(l.position_min - config_.drive_limit_margin)), 4);
  write("software position limit max", 0x607D, 2,
        static_cast<uint32_t>(toCounts(l.position_max + config_.drive_limit_margin)), 4);
  read("position actual value", 0x6064, 0);
}

bool NeckDriveMaster::checkUpload(const ConfigStep& s, uint32_t v, std::string* why) {
  if (s.index == 0x1000 && (v & 0xFFFF) != 402) {
    *why = "node " + std::to_string(config_.node_id) + " is not a CiA 402 drive (device type " + hex(v, 8) + ")";
    return false;
  }
  if (s.index == 0x6502) {
    // Velocity commands in PV, else CSV, else CSP; position commands in CSP, else CSV, else PV.
    // The master's setpoint does the profile in every case (see control()).
    const auto offers = [v](int8_t m) { return (v & (1u << (m - 1))) != 0; };
    const int8_t pv = cia402::kModeProfileVelocity, csp = cia402::kModeCyclicSyncPosition,
                 csv = cia402::kModeCyclicSyncVelocity;
    velocity_op_mode_ = offers(pv) ? pv : offers(csv) ? csv : offers(csp) ? csp : 0;
    position_op_mode_ = offers(csp) ? csp : offers(csv) ? csv : offers(pv) ? pv : 0;
    if (velocity_op_mode_ == 0) {
      *why = "drive node " + std::to_string(config_.node_id) +
             " offers none of profile velocity (3), cyclic synchronous position (8) or velocity (9): 0x6502 = " +
             hex(v, 8);
      return false;
    }
    modes_text_ = std::string("velocity commands in ") + modeName(velocity_op_mode_) + ", position commands in " +
                  modeName(position_op_mode_) + " (0x6502 = " + hex(v, 8) + ")";
  }
  for (int k = 0; k < 6; ++k) {
    if (s.index == kUnitIndex[k] && s.sub == k % 2 + 1) {
      units_[k] = v;
      units_read_[k] = true;
    }
  }
  if (s.index == 0x6064) {
    if (!checkUnits(why)) return false;
    const long counts = static_cast<int32_t>(v);
    position_counts_ = counts;
    if (config_.home_at_start) {
      // Homing on the current position: this encoder reading is declared home_position.
      config_.position_offset = counts * kTwoPi / config_.counts_per_revolution - config_.home_position;
      note_ =
          "homed: encoder " + std::to_string(counts) + " counts = " + std::to_string(config_.home_position) + " rad";
    }
  }
  return true;
}

bool NeckDriveMaster::checkUnits(std::string* why) {
  // Position units per joint revolution (the joint is the gear's output shaft): the feed
  // constant 0x6092 when the drive has the factor group, else encoder increments per motor
  // revolution 0x608F times motor revolutions per shaft revolution 0x6091.
  const auto ratio = [this](int k) {
    return units_read_[k] && units_read_[k + 1] && units_[k + 1] != 0
               ? static_cast<double>(units_[k]) / static_cast<double>(units_[k + 1])
               : -1.0;
  };
  const double resolution = ratio(0), gear = ratio(2), feed = ratio(4);
  double per_rev = -1.0;
  std::string from;
  if (feed > 0.0) {
    per_rev = feed;
    from = "feed constant 0x6092 = " + std::to_string(units_[4]) + "/" + std::to_string(units_[5]);
  } else if (resolution > 0.0 && gear > 0.0) {
    per_rev = resolution * gear;
    from = "encoder resolution 0x608F = " + std::to_string(units_[0]) + "/" + std::to_string(units_[1]) +
           " x gear ratio 0x6091 = " + std::to_string(units_[2]) + "/" + std::to_string(units_[3]);
  } else {
    units_text_ = "not checked: the drive has neither 0x6092 nor 0x608F with 0x6091; counts_per_revolution " +
                  std::to_string(config_.counts_per_revolution) + " assumed";
    return true;
  }
  char b[96];
  std::snprintf(b, sizeof(b), "%.6g position units per joint revolution", per_rev);
  units_text_ = std::string(b) + " (" + from + ")";
  if (std::fabs(per_rev - config_.counts_per_revolution) > 1e-6 * config_.counts_per_revolution) {
    char c[64];
    std::snprintf(c, sizeof(c), "%.6g", config_.counts_per_revolution);
    *why = "drive node " + std::to_string(config_.node_id) + " counts " + units_text_ +
           " but counts_per_revolution is " + c +
           ": set counts_per_revolution to the drive's value (or the drive's "
           "factor group to the parameter's); not starting with mismatched position units";
    return false;
  }
  return true;
}

void NeckDriveMaster::onOptionalRefused(const ConfigStep& s) {
  if (s.index == 0x1016) {
    // No heartbeat consumer: offer node guarding instead, the drive's life time covering the
    // same master time-out.
    consumer_ok_ = false;
    guarding_ = true;
    guard_ms_ = config_.heartbeat_period_ms > 0 ? config_.heartbeat_period_ms : 100;
    guard_factor_ = std::max(2, (config_.master_heartbeat_timeout_ms + guard_ms_ - 1) / guard_ms_);
    const auto at = steps_.begin() + static_cast<long>(step_index_) + 1;
    steps_.insert(
        at, {ConfigStep{"node guarding guard time", false, 0x100C, 0, static_cast<uint32_t>(guard_ms_), 2, true},
             ConfigStep{"node guarding life time factor", false, 0x100D, 0, static_cast<uint32_t>(guard_factor_), 1,
                        true}});
  } else if (s.index == 0x100C || s.index == 0x100D) {
    guarding_ = false;
  } else if (s.index == 0x6007) {
    reaction_ok_ = false;
  }
}

void NeckDriveMaster::advanceConfiguration(double now) {
  if (sdo_.busy()) {
    sdo_.step(now);
    if (!sdo_.done()) return;
  }
  if (sdo_.done()) {
    const SdoClient::Result r = sdo_.result();
    sdo_.clearResult();
    const ConfigStep s = steps_[step_index_];  // a copy: onOptionalRefused() may insert steps
    if (!r.ok && (!s.optional || r.abort_code == sdo::kAbortTimeout)) {
      if (r.abort_code == sdo::kAbortTimeout) {
        fail(MasterPhase::kResetting, "drive node " + std::to_string(config_.node_id) +
                                          " stopped answering while configuring '" + s.what + "': " + r.error);
        deadline_ = now + config_.retry_period_s;  // then a new NMT reset
        return;
      }
      fail(MasterPhase::kConfigFailed,
           "configuring drive node " + std::to_string(config_.node_id) + " failed at '" + s.what + "': " + r.error);
      next_try_ = now + config_.retry_period_s;
      return;
    }
    if (!r.ok) onOptionalRefused(s);
    if (r.ok && s.read) {
      uint32_t v = 0;
      for (size_t i = 0; i < r.data.size() && i < 4; ++i) v |= static_cast<uint32_t>(r.data[i]) << (8 * i);
      if (s.index == 0x1008) {
        device_name_.assign(r.data.begin(), r.data.end());
      } else {
        std::string why;
        if (!checkUpload(s, v, &why)) {
          fail(MasterPhase::kConfigFailed, why);
          next_try_ = now + config_.retry_period_s;
          return;
        }
      }
    }
    ++step_index_;
  }
  if (step_index_ == steps_.size()) {
    const std::string reaction =
        reaction_ok_ ? reactionName(config_.connection_loss_reaction) : "the drive's own (it has no 0x6007)";
    if (consumer_ok_) {
      master_loss_text_ = "drive consumes the master's heartbeat (node " + std::to_string(master_node_id_) + ", " +
                          std::to_string(config_.master_heartbeat_timeout_ms) + " ms, 0x1016); reaction " + reaction;
    } else if (guarding_) {
      master_loss_text_ = "drive has no heartbeat consumer (0x1016): node guarding every " + std::to_string(guard_ms_) +
                          " ms, life time factor " + std::to_string(guard_factor_) + "; reaction " + reaction;
    } else {
      master_loss_text_ = "drive node " + std::to_string(config_.node_id) +
                          " cannot detect a dead master: it has neither a heartbeat consumer (0x1016) nor node "
                          "guarding (0x100C); if binloc dies it keeps its last command: wire a hardware stop";
    }
    next_guard_ = now;
    send(makeNmt(NmtCommand::kStart, static_cast<uint8_t>(config_.node_id)));
    phase_ = MasterPhase::kStarting;
    deadline_ = now + config_.boot_timeout_s;
    last_heartbeat_ = now;
    setpoint_.reset(toJoint(static_cast<double>(position_counts_)), 0.0);
    if (bringup_fault_) {
      fault_text_.clear();  // the drive is back
      bringup_fault_ = false;
    }
    if (enabled_before_outage_ && (heartbeat_recovery_ || config_.resume_after_comm_outage)) {
      enable_requested_ = true;  // it was enabled before the bus or its heartbeat went away
    }
    enabled_before_outage_ = false;
    return;
  }
  const ConfigStep& s = steps_[step_index_];
  if (s.read) {
    sdo_.upload(s.index, s.sub, now);
  } else {
    std::vector<uint8_t> d(s.size);
    putLe(d.data(), s.value, s.size);
    sdo_.download(s.index, s.sub, d, now);
  }
}

// ---- supervision and control ----------------------------------------------------------------

void NeckDriveMaster::supervise(double now) {
  // Texts only when something happens: this runs every SYNC period.
  switch (phase_) {
    case MasterPhase::kResetting:
      if (now >= deadline_) {
        fail(MasterPhase::kResetting, "drive node " + std::to_string(config_.node_id) + " absent: no boot-up within " +
                                          seconds(config_.boot_timeout_s) + " of NMT reset on " + bus_url_ +
                                          " (attempt " + std::to_string(attempts_) +
                                          "; check power, wiring, node id and bit rate); retrying");
        enterResetting(now);
      }
      break;
    case MasterPhase::kConfiguring:
      advanceConfiguration(now);
      break;
    case MasterPhase::kConfigFailed:
      if (now >= next_try_) enterResetting(now);
      break;
    case MasterPhase::kStarting:
      if (now >= deadline_) {
        fail(MasterPhase::kResetting, "drive node " + std::to_string(config_.node_id) +
                                          " did not start sending PDOs after NMT start; resetting it");
        enterResetting(now);
      }
      break;
    default:
      break;
  }
  if ((phase_ == MasterPhase::kRunning || phase_ == MasterPhase::kStarting) && !bus_off_ &&
      config_.heartbeat_period_ms > 0) {
    const double limit = config_.heartbeat_timeout_factor * config_.heartbeat_period_ms * 1e-3;
    if (last_heartbeat_ >= 0.0 && now - last_heartbeat_ > limit) {
      char b[160];
      std::snprintf(
          b, sizeof(b), "drive node %d heartbeat lost: none for %.0f ms (limit %.0f ms); quick stop, %s",
          config_.node_id, (now - last_heartbeat_) * 1e3, limit * 1e3,
          config_.resume_after_heartbeat_loss ? "brought up again if it returns, else call recover" : "call recover");
      fail(MasterPhase::kHeartbeatLost, b);
      enabled_at_heartbeat_loss_ = enable_requested_;
      enabled_before_outage_ = heartbeat_recovery_ = false;
    }
  }
}

void NeckDriveMaster::control(double now) {
  const State state = have_tpdo1_ ? cia402::decodeStatusword(statusword_) : State::kUnknown;
  const double actual = toJoint(static_cast<double>(position_counts_));
  const double dt = sync_period_s_;

  // A fault the drive reports ends the request to be enabled: only recover() brings it back.
  if ((state == State::kFault || state == State::kFaultReactionActive) && last_state_ != state &&
      !fault_reset_requested_) {
    enable_requested_ = false;
    fault_text_ = "drive in " + std::string(cia402::stateName(state)) +
                  (last_emcy_.empty() ? std::string() : ": " + last_emcy_) + "; call recover";
  }
  last_state_ = state;
  if (heartbeat_recovery_ && phase_ == MasterPhase::kRunning) {
    // The one automatic enable after a heartbeat loss ends enabled, or refused by a fault
    // (which stays latched: only recover() resets it).
    if (state == State::kOperationEnabled) {
      ++automatic_recoveries_;
      heartbeat_recovery_ = false;
      note_ = "re-enabled automatically after the heartbeat came back (" + std::to_string(automatic_recoveries_) +
              " automatic recoveries)";
    } else if (!enable_requested_) {
      heartbeat_recovery_ = false;
      note_ = "not re-enabled after the heartbeat came back: the drive is in fault; call recover";
    }
  }

  cia402::Goal goal = enable_requested_ ? cia402::Goal::kEnabled : cia402::Goal::kDisabled;
  if (phase_ == MasterPhase::kHeartbeatLost) goal = cia402::Goal::kQuickStop;
  if (state == State::kFault && goal == cia402::Goal::kEnabled) {
    if (fault_reset_requested_ && fault_reset_pulses_ < config_.max_fault_reset_pulses) {
      fault_reset_high_ = !fault_reset_high_;  // low one cycle, high the next: a rising edge
      if (fault_reset_high_) ++fault_reset_pulses_;
    } else {
      if (fault_reset_requested_) {
        fault_text_ = "fault reset refused by the drive after " + std::to_string(fault_reset_pulses_) + " attempts" +
                      (last_emcy_.empty() ? std::string() : ": " + last_emcy_);
      }
      fault_reset_requested_ = false;
      fault_reset_high_ = false;
      enable_requested_ = false;
      goal = cia402::Goal::kDisabled;
    }
  } else if (state != State::kFault && state != State::kFaultReactionActive && state != State::kUnknown) {
    if (fault_reset_requested_) fault_text_.clear();
    fault_reset_requested_ = false;
    fault_reset_high_ = false;
  }
  controlword_ = cia402::controlwordToward(state, goal, fault_reset_high_);

  // Setpoint: follows the command within the limits only while operation is enabled.
  if (state != State::kOperationEnabled || goal != cia402::Goal::kEnabled) {
    setpoint_.reset(actual, 0.0);
    target_position_ = actual;
    watchdog_stopped_ = true;
    return;
  }
  watchdog_stopped_ = !has_command_ || now - command_time_ > config_.command_timeout_s;
  mode_ = position_mode_ ? position_op_mode_ : velocity_op_mode_;
  const bool drive_follows_position = mode_ == cia402::kModeCyclicSyncPosition;
  // Where the joint is at this period's SYNC: the TPDO sampled it one period ago, since when
  // it moved at the velocity sent then.
  const double at_sync = actual + dt * setpoint_.velocity();
  if (!drive_follows_position) {
    // The drive follows a velocity: braking distances from the real joint (predictedPosition).
    setpoint_.setPosition(predictedPosition(actual));
  }
  if (watchdog_stopped_) {
    setpoint_.followVelocity(0.0, dt);
  } else if (position_mode_) {
    setpoint_.followPosition(command_value_, dt);
  } else {
    setpoint_.followVelocity(command_value_, dt);
  }
  // 0x607A: in CSP the setpoint; otherwise the joint's own position, so that a switch to CSP
  // continues the sequence of targets without a jump (a drive interpolating between targets
  // would take a jump for a reversal).
  target_position_ = drive_follows_position ? setpoint_.position() : at_sync;
}

double NeckDriveMaster::predictedPosition(double actual) const {
  // Over the loop's dead time: the TPDO position is one period old and the velocity sent now
  // takes effect at the next SYNC.
  return actual + 2.0 * sync_period_s_ * setpoint_.velocity();
}

void NeckDriveMaster::writeRpdos() {
  if (bus_off_) return;
  can_frame r1{}, r2{};
  r1.can_id = kCobRpdo1 + static_cast<canid_t>(config_.node_id);
  r1.can_dlc = 3;
  putLe(r1.data, controlword_, 2);
  r1.data[2] = static_cast<uint8_t>(mode_);
  r2.can_id = kCobRpdo2 + static_cast<canid_t>(config_.node_id);
  r2.can_dlc = 8;
  putLe(r2.data, static_cast<uint32_t>(static_cast<int32_t>(toCounts(target_position_))), 4);
  const double cpr = config_.counts_per_revolution / kTwoPi;
  putLe(r2.data + 4, static_cast<uint32_t>(static_cast<int32_t>(std::lround(setpoint_.velocity() * cpr))), 4);
  send(r1);
  send(r2);
  in_cycle_ = true;
}

void NeckDriveMaster::shutdownFrames() {
  enable_requested_ = false;
  if (!bus_open_ || bus_off_ || phase_ == MasterPhase::kBusDown) return;
  controlword_ = cia402::kCmdDisableVoltage;
  if (phase_ == MasterPhase::kRunning || phase_ == MasterPhase::kStarting || phase_ == MasterPhase::kHeartbeatLost) {
    writeRpdos();
  }
}

void NeckDriveMaster::sendNmtPreOperational() {
  if (bus_open_ && !bus_off_) send(makeNmt(NmtCommand::kEnterPreOperational, static_cast<uint8_t>(config_.node_id)));
}

void NeckDriveMaster::endCycle(bool sync_sent, const can::CanBus* bus, double now) {
  if (in_cycle_ && sync_sent) {
    ++sync_count_;
    // The drive answers every SYNC with its TPDOs within the cycle: one still missing when the
    // next SYNC goes out was lost (a frame dropped, or its SYNC) or late.
    if (awaiting_tpdo_) ++tpdos_missed_;
    awaiting_tpdo_ = phase_ == MasterPhase::kRunning;
  }
  publish(now, bus);
}

void NeckDriveMaster::publish(double now, const can::CanBus* bus) {
  // Into the shared status in place: numbers every period, texts only when they changed (a
  // copy-assignment reuses the string's buffer), so that steady state allocates nothing.
  const auto copyIfChanged = [](std::string& to, const std::string& from) {
    if (to != from) to = from;
  };
  const State state = have_tpdo1_ ? cia402::decodeStatusword(statusword_) : State::kUnknown;
  std::lock_guard<std::mutex> lock(mutex_);
  NeckDriveStatus& s = status_;
  s.phase = phase_;
  s.drive_state = state;
  s.statusword = statusword_;
  s.mode_display = mode_display_;
  s.nmt = nmt_;
  s.position = toJoint(static_cast<double>(position_counts_));
  s.velocity = static_cast<double>(velocity_counts_) * kTwoPi / config_.counts_per_revolution;
  s.sample_time = have_tpdo2_ ? sample_time_ : -1.0;
  s.setpoint_position = setpoint_.position();
  s.setpoint_velocity = setpoint_.velocity();
  s.enable_requested = enable_requested_;
  s.watchdog_stopped = watchdog_stopped_;
  copyIfChanged(s.fault_text, fault_text_);
  s.fault = !fault_text_.empty() || state == State::kFault || state == State::kFaultReactionActive;
  copyIfChanged(s.last_emcy, last_emcy_);
  copyIfChanged(s.note, note_);
  s.heartbeat_age = last_heartbeat_ >= 0.0 ? now - last_heartbeat_ : -1.0;
  s.bus_off = bus_off_;
  s.bus_state = bus ? bus->state() : can::BusState::kClosed;
  s.bus = bus ? bus->counters() : can::BusCounters();
  if (bus) {
    copyIfChanged(s.bus_error, bus->lastError());
  } else {
    s.bus_error.clear();
  }
  s.sdo_retries = sdo_.retries();
  s.sdo_timeouts = sdo_.timeouts();
  s.sdo_aborts = sdo_.aborts();
  s.bringup_attempts = attempts_;
  s.emcy_count = emcy_count_;
  s.automatic_recoveries = automatic_recoveries_;
  s.sync_count = sync_count_;
  s.tpdos_missed = tpdos_missed_;
  copyIfChanged(s.device_name, device_name_);
  copyIfChanged(s.modes, modes_text_);
  copyIfChanged(s.master_loss, master_loss_text_);
  copyIfChanged(s.units, units_text_);
  s.detects_master_loss = consumer_ok_ || guarding_;
}

}  // namespace canopen
}  // namespace binloc_drivers

#include <binloc_drivers/can/sim_drive.h>

#include <algorithm>
#include <cmath>

#include "binloc/rt/angles.h"

namespace binloc_drivers {
namespace canopen {

using cia402::State;

namespace {
using binloc::kTwoPi;
constexpr uint8_t kErrGeneric = 0x01, kErrCurrent = 0x02, kErrCommunication = 0x10, kErrProfile = 0x20;

double rampToward(double value, double target, double rate, double dt) {
  const double step = rate * dt;
  if (value < target) return std::min(target, value + step);
  return std::max(target, value - step);
}
}  // namespace

SimDrive::SimDrive(const SimDriveConfig& config)
    : config_(config), sdo_(config.node_id, od_), motor_(config.motor, config.initial_position) {
  buildObjectDictionary();
  od_.setWriteHook([this](const ObjectEntry& e, const std::vector<uint8_t>& d) { return validateWrite(e, d); });
}

SimDrive::~SimDrive() = default;

long SimDrive::counts(double rad) const { return std::lround(rad * config_.counts_per_revolution / kTwoPi); }
double SimDrive::radians(double c) const { return c * kTwoPi / config_.counts_per_revolution; }

void SimDrive::buildObjectDictionary() {
  const uint8_t id = config_.node_id;
  const auto ro = Access::kReadOnly, rw = Access::kReadWrite, co = Access::kConst;
  od_.add(0x1000, 0, 4, co, false, 0x00020192);  // CiA 402 drive, servo
  od_.add(0x1001, 0, 1, ro, false, 0);
  od_.add(0x1006, 0, 4, rw, false, 0);  // communication cycle period, us
  od_.addString(0x1008, 0, co, "binloc simulated CiA 402 neck drive");
  if (config_.heartbeat_consumer) {
    od_.add(0x1016, 0, 1, co, false, kConsumers);  // heartbeat consumer: (node << 16) | time ms
    for (uint8_t s = 1; s <= kConsumers; ++s) od_.add(0x1016, s, 4, rw, false, 0);
  }
  od_.add(0x1017, 0, 2, rw, false, 0);  // heartbeat producer time, ms
  if (config_.node_guarding) {
    od_.add(0x100C, 0, 2, rw, false, 0);  // guard time, ms
    od_.add(0x100D, 0, 1, rw, false, 0);  // life time factor
  }
  od_.add(0x1018, 0, 1, co, false, 4);
  od_.add(0x1018, 1, 4, co, false, 0);  // vendor id: not registered
  od_.add(0x1018, 2, 4, co, false, 0x0402);
  od_.add(0x1018, 3, 4, co, false, 1);
  od_.add(0x1018, 4, 4, co, false, id);
  for (int n = 0; n < 2; ++n) {
    const uint16_t rpdo_cobs[2] = {kCobRpdo1, kCobRpdo2}, tpdo_cobs[2] = {kCobTpdo1, kCobTpdo2};
    od_.add(0x1400 + n, 0, 1, co, false, 2);
    od_.add(0x1400 + n, 1, 4, rw, false, rpdo_cobs[n] + id);
    od_.add(0x1400 + n, 2, 1, rw, false, 255);
    od_.add(0x1800 + n, 0, 1, co, false, 2);
    od_.add(0x1800 + n, 1, 4, rw, false, tpdo_cobs[n] + id + (n == 0 ? 0 : kPdoCobInvalid));
    od_.add(0x1800 + n, 2, 1, rw, false, 255);
    // CiA 402 pre-defined mapping: RPDO1 = controlword, TPDO1 = statusword; PDO2 empty.
    od_.add(0x1600 + n, 0, 1, rw, false, n == 0 ? 1 : 0);
    od_.add(0x1A00 + n, 0, 1, rw, false, n == 0 ? 1 : 0);
    for (uint8_t s = 1; s <= 8; ++s) {
      od_.add(0x1600 + n, s, 4, rw, false, (n == 0 && s == 1) ? 0x60400010 : 0);
      od_.add(0x1A00 + n, s, 4, rw, false, (n == 0 && s == 1) ? 0x60410010 : 0);
    }
  }
  od_.addString(0x2000, 0, rw, "");  // free label (exercises segmented download)
  od_.add(0x603F, 0, 2, ro, true, 0);
  if (config_.heartbeat_consumer || config_.node_guarding) {
    od_.add(0x6007, 0, 2, rw, false, 1, true);  // abort connection: fault
  }
  od_.add(0x6040, 0, 2, rw, true, 0);
  od_.add(0x6041, 0, 2, ro, true, cia402::statusBits(State::kSwitchOnDisabled));
  od_.add(0x605A, 0, 2, rw, false, 2, true);  // quick stop: ramp, then switch on disabled
  od_.add(0x605C, 0, 2, rw, false, 1, true);  // disable operation: ramp down first
  od_.add(0x6060, 0, 1, rw, true, 0, true);
  od_.add(0x6061, 0, 1, ro, true, 0, true);
  od_.add(0x6064, 0, 4, ro, true, counts(config_.initial_position), true);
  od_.add(0x6065, 0, 4, rw, false, counts(0.1));
  od_.add(0x6066, 0, 2, rw, false, 50);
  od_.add(0x606C, 0, 4, ro, true, 0, true);
  od_.add(0x607A, 0, 4, rw, true, 0, true);
  od_.add(0x607D, 0, 1, co, false, 2);
  od_.add(0x607D, 1, 4, rw, false, counts(config_.motor.stop_min), true);
  od_.add(0x607D, 2, 4, rw, false, counts(config_.motor.stop_max), true);
  od_.add(0x6083, 0, 4, rw, false, counts(20.0));
  od_.add(0x6084, 0, 4, rw, false, counts(20.0));
  od_.add(0x6085, 0, 4, rw, false, counts(40.0));
  od_.add(0x60FF, 0, 4, rw, true, 0, true);
  od_.add(0x6502, 0, 4, ro, false, config_.supported_modes);
  // Position units: increments, one joint revolution = counts_per_revolution (direct drive).
  const auto cpr = static_cast<int64_t>(std::llround(config_.counts_per_revolution));
  od_.add(0x608F, 0, 1, co, false, 2);
  od_.add(0x608F, 1, 4, rw, false, cpr);  // encoder increments
  od_.add(0x608F, 2, 4, rw, false, 1);    //   per motor revolution
  od_.add(0x6091, 0, 1, co, false, 2);
  od_.add(0x6091, 1, 4, rw, false, 1);  // motor revolutions
  od_.add(0x6091, 2, 4, rw, false, 1);  //   per shaft revolution
  od_.add(0x6092, 0, 1, co, false, 2);
  od_.add(0x6092, 1, 4, rw, false, cpr);  // feed (position units)
  od_.add(0x6092, 2, 4, rw, false, 1);    //   per shaft revolution
}

bool SimDrive::pdoValid(uint16_t comm_index) const { return !(od_.get(comm_index, 1) & kPdoCobInvalid); }

uint32_t SimDrive::validateWrite(const ObjectEntry& e, const std::vector<uint8_t>& data) const {
  const uint64_t v = getLe(data.data(), static_cast<int>(std::min<size_t>(data.size(), 8)));
  const bool rpdo_map = e.index == 0x1600 || e.index == 0x1601;
  const bool tpdo_map = e.index == 0x1A00 || e.index == 0x1A01;
  if (rpdo_map || tpdo_map) {
    const uint16_t comm = static_cast<uint16_t>(e.index - 0x200);
    if (pdoValid(comm)) return sdo::kAbortDeviceState;  // CiA 301: invalidate the PDO first
    auto mappable = [&](uint32_t raw) {
      const PdoEntry m = decodeMapping(raw);
      const ObjectEntry* t = od_.find(m.index, m.sub);
      return t && t->mappable && t->size * 8 == m.bits;
    };
    if (e.sub == 0) {
      if (v > 8) return sdo::kAbortValueRange;
      unsigned bits = 0;
      for (uint8_t s = 1; s <= v; ++s) {
        const uint32_t raw = static_cast<uint32_t>(od_.get(e.index, s));
        if (!mappable(raw)) return sdo::kAbortNotMappable;
        bits += decodeMapping(raw).bits;
      }
      return bits > 64 ? sdo::kAbortPdoLength : 0;
    }
    if (od_.get(e.index, 0) != 0) return sdo::kAbortDeviceState;  // set sub 0 to 0 first
    return (v == 0 || mappable(static_cast<uint32_t>(v))) ? 0 : sdo::kAbortNotMappable;
  }
  if ((e.index == 0x1400 || e.index == 0x1401 || e.index == 0x1800 || e.index == 0x1801) && e.sub == 2) {
    return (v <= 240 || v >= 254) ? 0 : sdo::kAbortValueRange;
  }
  if (e.index == 0x6060) {
    const int8_t mode = static_cast<int8_t>(v);
    return (mode == 0 || (mode > 0 && mode <= 32 && (config_.supported_modes & (1u << (mode - 1)))))
               ? 0
               : sdo::kAbortValueRange;
  }
  if (e.index == 0x6007) {
    const int16_t code = static_cast<int16_t>(v);
    return (code >= 0 && code <= 3) ? 0 : sdo::kAbortValueRange;
  }
  return 0;
}

int SimDrive::fd() const { return bus_ ? bus_->fd() : -1; }

void SimDrive::send(const can_frame& f) {
  if (bus_) bus_->write(f);
}

void SimDrive::bootUp(double now) {
  nmt_ = NmtState::kPreOperational;
  send(makeHeartbeat(config_.node_id, NmtState::kBootUp));
  next_heartbeat_ = now + od_.get(0x1017, 0) * 1e-3;
  last_sync_ = -1.0;
  pending_rpdo_[0] = pending_rpdo_[1] = false;
  for (double& seen : consumer_seen_) seen = -1.0;
  last_guard_ = -1.0;
  guard_toggle_ = false;
}

void SimDrive::step(double now) {
  if (!bus_ && now >= next_connect_) {
    try {
      const bool first = !ever_connected_;
      bus_ = can::CanBus::open(config_.bus_url);
      ever_connected_ = true;
      if (first) bootUp(now);  // power-on; a reconnected cable does not reboot the drive
    } catch (const can::CanBusError&) {
      next_connect_ = now + config_.reconnect_period_s;
    }
  }
  advance(now);  // sample the motor at `now` before answering SYNC
  if (bus_) {
    can_frame f;
    for (;;) {
      const can::ReadStatus r = bus_->read(&f, 0);
      if (r == can::ReadStatus::kFrame) {
        onFrame(f, now);
      } else if (r == can::ReadStatus::kClosed) {
        bus_.reset();
        next_connect_ = now + config_.reconnect_period_s;
        break;
      } else if (r == can::ReadStatus::kTimeout) {
        break;
      }
    }
  }
  const int64_t hb_ms = od_.get(0x1017, 0);
  if (bus_ && !heartbeat_dead_ && hb_ms > 0 && now >= next_heartbeat_) {
    send(makeHeartbeat(config_.node_id, nmt_));
    next_heartbeat_ = std::max(next_heartbeat_ + hb_ms * 1e-3, now);
  }
}

void SimDrive::onFrame(const can_frame& f, double now) {
  NmtCommand cmd;
  uint8_t node;
  NmtState hb_state;
  if (config_.node_guarding && f.can_id == ((kCobHeartbeat + config_.node_id) | CAN_RTR_FLAG)) {
    // Node guarding: answer with the toggle bit and the NMT state; the request arms life guarding.
    can_frame answer = makeHeartbeat(config_.node_id, nmt_);
    if (guard_toggle_) answer.data[0] |= 0x80;
    guard_toggle_ = !guard_toggle_;
    send(answer);
    last_guard_ = now;
    return;
  }
  if (parseHeartbeat(f, &node, &hb_state)) {
    // Consumer entries are armed by the first heartbeat of their node (CiA 301).
    for (int i = 0; i < kConsumers && config_.heartbeat_consumer; ++i) {
      const auto entry = static_cast<uint32_t>(od_.get(0x1016, static_cast<uint8_t>(i + 1)));
      if ((entry & 0xFFFF) != 0 && ((entry >> 16) & 0x7F) == node) consumer_seen_[i] = now;
    }
    return;
  }
  if (parseNmt(f, &cmd, &node)) {
    if (node == 0 || node == config_.node_id) onNmt(cmd, now);
    return;
  }
  if (isSync(f)) {
    if (nmt_ == NmtState::kOperational) onSync(now);
    return;
  }
  for (int n = 0; n < 2; ++n) {
    const uint16_t comm = static_cast<uint16_t>(0x1400 + n);
    if (pdoValid(comm) && f.can_id == (od_.get(comm, 1) & CAN_SFF_MASK)) {
      if (nmt_ != NmtState::kOperational) return;
      std::copy(f.data, f.data + 8, rpdo_data_[n]);
      if (od_.get(comm, 2) >= 254) {
        applyRpdo(n, f.data, f.can_dlc);
      } else {
        pending_rpdo_[n] = true;  // synchronous: takes effect at the next SYNC
      }
      return;
    }
  }
  if (nmt_ != NmtState::kStopped) {
    can_frame response;
    if (sdo_.onRequest(f, &response)) send(response);
  }
}

void SimDrive::onNmt(NmtCommand command, double now) {
  switch (command) {
    case NmtCommand::kStart:
      nmt_ = NmtState::kOperational;
      break;
    case NmtCommand::kStop:
      nmt_ = NmtState::kStopped;
      break;
    case NmtCommand::kEnterPreOperational:
      nmt_ = NmtState::kPreOperational;
      break;
    case NmtCommand::kResetNode:
      od_.restoreDefaults(0x0000, 0xFFFF);
      state_ = State::kSwitchOnDisabled;
      torque_cut_ = disabling_ = false;
      heartbeat_dead_ = false;
      sdo_.reset();
      bootUp(now);
      break;
    case NmtCommand::kResetCommunication:
      od_.restoreDefaults(0x1000, 0x1FFF);
      heartbeat_dead_ = false;
      sdo_.reset();
      bootUp(now);
      break;
  }
}

void SimDrive::onSync(double now) {
  const double interval = last_sync_ >= 0.0 ? now - last_sync_ : 0.0;
  last_sync_ = now;
  ++sync_count_;
  for (int n = 0; n < 2; ++n) {
    if (pending_rpdo_[n]) {
      pending_rpdo_[n] = false;
      applyRpdo(n, rpdo_data_[n], 8);
    }
  }
  // CSP feed-forward: the setpoint's own rate between consecutive SYNCs.
  const double target = radians(static_cast<double>(od_.get(0x607A, 0)));
  csp_feedforward_ = interval > 1e-4 ? (target - last_target_) / interval : 0.0;
  last_target_ = target;
  updateStatusword();
  for (int n = 0; n < 2; ++n) {
    const uint16_t comm = static_cast<uint16_t>(0x1800 + n);
    const int64_t type = od_.get(comm, 2);
    if (pdoValid(comm) && type >= 1 && type <= 240 && sync_count_ % type == 0) sendTpdo(n);
  }
}

void SimDrive::applyRpdo(int n, const uint8_t* data, int len) {
  const uint16_t map = static_cast<uint16_t>(0x1600 + n);
  int offset = 0;
  for (uint8_t s = 1; s <= od_.get(map, 0); ++s) {
    const PdoEntry e = decodeMapping(static_cast<uint32_t>(od_.get(map, s)));
    const int bytes = e.bits / 8;
    if (offset + bytes > len) return;
    od_.set(e.index, e.sub, static_cast<int64_t>(getLe(data + offset, bytes)));
    offset += bytes;
  }
}

void SimDrive::sendTpdo(int n) {
  const uint16_t map = static_cast<uint16_t>(0x1A00 + n);
  can_frame f{};
  f.can_id = static_cast<canid_t>(od_.get(0x1800 + n, 1)) & CAN_SFF_MASK;
  int offset = 0;
  for (uint8_t s = 1; s <= od_.get(map, 0); ++s) {
    const PdoEntry e = decodeMapping(static_cast<uint32_t>(od_.get(map, s)));
    const int bytes = e.bits / 8;
    putLe(f.data + offset, static_cast<uint64_t>(od_.get(e.index, e.sub)), bytes);
    offset += bytes;
  }
  f.can_dlc = static_cast<uint8_t>(offset);
  send(f);
}

void SimDrive::inject(Fault fault, double now) {
  switch (fault) {
    case Fault::kFollowingError:
      raiseFault(0x8611, kErrProfile, false, now);
      break;
    case Fault::kOverCurrent:
      raiseFault(0x2310, kErrCurrent, true, now);
      break;
    case Fault::kHeartbeatStop:
      heartbeat_dead_ = true;
      break;
  }
}

void SimDrive::raiseFault(uint16_t code, uint8_t reg_bits, bool torque_off, double) {
  if (state_ == State::kFault || state_ == State::kFaultReactionActive) return;
  od_.set(0x603F, 0, code);
  od_.set(0x1001, 0, od_.get(0x1001, 0) | reg_bits | kErrGeneric);
  Emcy e;
  e.code = code;
  e.error_register = static_cast<uint8_t>(od_.get(0x1001, 0));
  send(makeEmcy(config_.node_id, e));
  torque_cut_ = torque_off;
  disabling_ = false;
  ramp_velocity_ = motor_.velocity();
  state_ = torque_off ? State::kFault : State::kFaultReactionActive;
  updateStatusword();
}

void SimDrive::advance(double now) {
  if (last_time_ < 0.0) {
    last_time_ = now;
    return;
  }
  const double dt = std::min(1.0, now - last_time_);
  if (dt <= 0.0) return;
  last_time_ = now;

  // Power state machine, driven by the controlword.
  const uint16_t cw = static_cast<uint16_t>(od_.get(0x6040, 0));
  const bool reset_bit = cw & cia402::kCwFaultReset;
  const bool reset_edge = reset_bit && !last_fault_reset_bit_;
  last_fault_reset_bit_ = reset_bit;
  if (state_ != State::kFaultReactionActive) {
    State next = cia402::applyControlword(state_, cw, reset_edge);
    // Transition 16 (quick stop active -> operation enabled) only with quick stop options 5-8;
    // with 0-4 the quick stop ends in switch on disabled whatever the controlword says.
    if (state_ == State::kQuickStopActive && next == State::kOperationEnabled && od_.get(0x605A, 0) < 5) next = state_;
    if (state_ == State::kFault && next != State::kFault) {
      od_.set(0x603F, 0, 0);
      od_.set(0x1001, 0, 0);
      torque_cut_ = false;
      send(makeEmcy(config_.node_id, Emcy()));  // EMCY 0x0000: error reset
    }
    if (state_ == State::kOperationEnabled && next == State::kSwitchedOn && od_.get(0x605C, 0) == 1) {
      disabling_ = true;  // ramp down first, transition 5 when stopped
    } else {
      if (next != State::kOperationEnabled) disabling_ = false;
      if (next == State::kOperationEnabled && state_ != State::kOperationEnabled) {
        ramp_velocity_ = motor_.velocity();
        last_target_ = radians(static_cast<double>(od_.get(0x607A, 0)));
        csp_feedforward_ = 0.0;
      }
      state_ = next;
    }
  }
  const int8_t mode = static_cast<int8_t>(od_.get(0x6060, 0));
  if (mode > 0 && mode <= 32 && (config_.supported_modes & (1u << (mode - 1)))) od_.set(0x6061, 0, mode);
  const int8_t active_mode = static_cast<int8_t>(od_.get(0x6061, 0));

  superviseConsumers(now);
  // Optional private SYNC watchdog (not CiA 402's: off by default).
  const double cycle = od_.get(0x1006, 0) * 1e-6;
  if (config_.sync_timeout_cycles > 0.0 && state_ == State::kOperationEnabled && nmt_ == NmtState::kOperational &&
      cycle > 0.0 && last_sync_ >= 0.0 && now - last_sync_ > config_.sync_timeout_cycles * cycle) {
    raiseFault(0x8100, kErrCommunication, false, now);
  }

  const double acc = radians(static_cast<double>(od_.get(0x6083, 0)));
  const double dec = radians(static_cast<double>(od_.get(0x6084, 0)));
  const double qdec = radians(static_cast<double>(od_.get(0x6085, 0)));
  const double pos = motor_.position();
  double vref = 0.0;
  bool soft_limit = false;
  if (state_ == State::kOperationEnabled && !disabling_) {
    if (active_mode == cia402::kModeProfileVelocity) {
      const double target = radians(static_cast<double>(od_.get(0x60FF, 0)));
      const bool speeding_up = std::fabs(target) > std::fabs(ramp_velocity_) && target * ramp_velocity_ >= 0.0;
      ramp_velocity_ = rampToward(ramp_velocity_, target, speeding_up ? acc : dec, dt);
      vref = ramp_velocity_;
      following_error_since_ = -1.0;
    } else if (active_mode == cia402::kModeCyclicSyncVelocity) {
      vref = radians(static_cast<double>(od_.get(0x60FF, 0)));  // the master's own profile, no ramp
      ramp_velocity_ = motor_.velocity();
      following_error_since_ = -1.0;
    } else if (active_mode == cia402::kModeCyclicSyncPosition) {
      const double target = radians(static_cast<double>(od_.get(0x607A, 0)));
      const double error = target - pos;
      vref = csp_feedforward_ + config_.position_gain * error;
      ramp_velocity_ = motor_.velocity();
      if (std::fabs(error) > radians(static_cast<double>(od_.get(0x6065, 0)))) {
        if (following_error_since_ < 0.0) following_error_since_ = now;
        if (now - following_error_since_ > od_.get(0x6066, 0) * 1e-3) raiseFault(0x8611, kErrProfile, false, now);
      } else {
        following_error_since_ = -1.0;
      }
    }
    const double lo = radians(static_cast<double>(od_.get(0x607D, 1)));
    const double hi = radians(static_cast<double>(od_.get(0x607D, 2)));
    if ((pos >= hi && vref > 0.0) || (pos <= lo && vref < 0.0)) {
      vref = 0.0;
      ramp_velocity_ = 0.0;
      soft_limit = true;
    }
  } else if (state_ == State::kOperationEnabled && disabling_) {
    ramp_velocity_ = rampToward(ramp_velocity_, 0.0, dec, dt);
    vref = ramp_velocity_;
    if (ramp_velocity_ == 0.0 && std::fabs(motor_.velocity()) < 0.01) {
      disabling_ = false;
      state_ = State::kSwitchedOn;
    }
  } else if (state_ == State::kQuickStopActive || state_ == State::kFaultReactionActive) {
    ramp_velocity_ = rampToward(ramp_velocity_, 0.0, qdec, dt);
    vref = ramp_velocity_;
    if (ramp_velocity_ == 0.0 && std::fabs(motor_.velocity()) < 0.01) {
      state_ = state_ == State::kQuickStopActive ? State::kSwitchOnDisabled : State::kFault;
    }
  }
  const bool torque = !torque_cut_ && (state_ == State::kOperationEnabled || state_ == State::kQuickStopActive ||
                                       state_ == State::kFaultReactionActive);
  motor_.advance(dt, vref, torque);
  internal_limit_ = soft_limit || motor_.atStop();
  od_.set(0x6064, 0, counts(motor_.position()));
  od_.set(0x606C, 0, counts(motor_.velocity()));
  updateStatusword();
}

void SimDrive::superviseConsumers(double now) {
  for (int i = 0; i < kConsumers && config_.heartbeat_consumer; ++i) {
    const auto entry = static_cast<uint32_t>(od_.get(0x1016, static_cast<uint8_t>(i + 1)));
    const double time = (entry & 0xFFFF) * 1e-3;
    if (time <= 0.0 || consumer_seen_[i] < 0.0 || now - consumer_seen_[i] <= time) continue;
    consumer_seen_[i] = -1.0;  // one heartbeat event; armed again by the next heartbeat
    abortConnection(now);
  }
  if (config_.node_guarding && last_guard_ >= 0.0) {
    const double life = od_.get(0x100C, 0) * 1e-3 * static_cast<double>(od_.get(0x100D, 0));
    if (life > 0.0 && now - last_guard_ > life) {
      last_guard_ = -1.0;  // one life guarding event; armed again by the next request
      abortConnection(now);
    }
  }
}

void SimDrive::abortConnection(double now) {
  // CiA 301 heartbeat or life guarding event: EMCY 0x8130; CiA 402 0x6007 says what an enabled
  // drive does.
  const auto option = static_cast<int16_t>(od_.get(0x6007, 0));
  const bool enabled = state_ == State::kOperationEnabled;
  if (enabled && option == 1) return raiseFault(0x8130, kErrCommunication, false, now);
  od_.set(0x1001, 0, od_.get(0x1001, 0) | kErrCommunication | kErrGeneric);
  Emcy e;
  e.code = 0x8130;
  e.error_register = static_cast<uint8_t>(od_.get(0x1001, 0));
  send(makeEmcy(config_.node_id, e));
  if (!enabled) return;
  if (option == 2) {
    state_ = State::kSwitchOnDisabled;  // torque off: the holding brake takes the joint
    disabling_ = false;
  } else if (option == 3) {
    state_ = State::kQuickStopActive;
    ramp_velocity_ = motor_.velocity();
    disabling_ = false;
  }
  updateStatusword();
}

void SimDrive::updateStatusword() {
  uint16_t sw = cia402::statusBits(state_) | cia402::kSwRemote;
  if (internal_limit_) sw |= cia402::kSwInternalLimit;
  if (following_error_since_ >= 0.0) sw |= cia402::kSwFollowingError;
  if (std::fabs(motor_.velocity()) < 0.01) sw |= cia402::kSwTargetReached;
  od_.set(0x6041, 0, sw);
}

}  // namespace canopen
}  // namespace binloc_drivers

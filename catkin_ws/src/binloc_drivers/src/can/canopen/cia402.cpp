#include <binloc_drivers/can/cia402.h>

namespace binloc_drivers {
namespace canopen {
namespace cia402 {

const char* stateName(State s) {
  switch (s) {
    case State::kNotReadyToSwitchOn:
      return "not ready to switch on";
    case State::kSwitchOnDisabled:
      return "switch on disabled";
    case State::kReadyToSwitchOn:
      return "ready to switch on";
    case State::kSwitchedOn:
      return "switched on";
    case State::kOperationEnabled:
      return "operation enabled";
    case State::kQuickStopActive:
      return "quick stop active";
    case State::kFaultReactionActive:
      return "fault reaction active";
    case State::kFault:
      return "fault";
    case State::kUnknown:
      return "unknown";
  }
  return "unknown";
}

State decodeStatusword(uint16_t sw) {
  // CiA 402 table: state = pattern of bits 0,1,2,3,5,6 (bit 5 only matters where it is listed).
  const uint16_t x = sw & 0x4F;  // bits 6, 3, 2, 1, 0
  const bool qs = sw & kSwQuickStop;
  if (x == 0x00) return State::kNotReadyToSwitchOn;
  if (x == 0x40) return State::kSwitchOnDisabled;
  if (x == 0x0F) return State::kFaultReactionActive;
  if (x == 0x08) return State::kFault;
  if (x == 0x01 && qs) return State::kReadyToSwitchOn;
  if (x == 0x03 && qs) return State::kSwitchedOn;
  if (x == 0x07) return qs ? State::kOperationEnabled : State::kQuickStopActive;
  return State::kUnknown;
}

uint16_t statusBits(State s) {
  switch (s) {
    case State::kNotReadyToSwitchOn:
      return 0x0000;
    case State::kSwitchOnDisabled:
      return 0x0040;
    case State::kReadyToSwitchOn:
      return 0x0021;
    case State::kSwitchedOn:
      return 0x0023 | kSwVoltageEnabled;
    case State::kOperationEnabled:
      return 0x0027 | kSwVoltageEnabled;
    case State::kQuickStopActive:
      return 0x0007 | kSwVoltageEnabled;
    case State::kFaultReactionActive:
      return 0x000F | kSwVoltageEnabled;
    case State::kFault:
      return 0x0008;
    case State::kUnknown:
      return 0x0000;
  }
  return 0;
}

uint16_t controlwordToward(State s, Goal goal, bool fault_reset_high) {
  if (s == State::kFault) {
    // Leaving Fault needs a rising edge of bit 7; disabling or quick-stopping a faulted drive
    // needs nothing (it is already without torque).
    if (goal == Goal::kEnabled) return fault_reset_high ? kCwFaultReset : kCmdDisableVoltage;
    return kCmdDisableVoltage;
  }
  if (goal == Goal::kQuickStop) return kCmdQuickStop;
  if (goal == Goal::kDisabled) {
    // From operation enabled, "disable operation" first: the drive ramps down (0x605C) instead
    // of letting the joint coast, then the next hops remove the voltage.
    return s == State::kOperationEnabled ? kCmdDisableOperation : kCmdDisableVoltage;
  }
  switch (s) {
    case State::kSwitchOnDisabled:
      return kCmdShutdown;
    case State::kReadyToSwitchOn:
      return kCmdSwitchOn;
    case State::kSwitchedOn:
      return kCmdEnableOperation;
    case State::kOperationEnabled:
      return kCmdEnableOperation;
    // Not every drive implements transition 16 (quick stop -> enabled); go round via disabled.
    case State::kQuickStopActive:
      return kCmdDisableVoltage;
    default:
      return kCmdDisableVoltage;  // not ready / fault reaction / unknown: wait
  }
}

State applyControlword(State s, uint16_t cw, bool fault_reset_edge) {
  const bool disable_voltage = !(cw & kCwEnableVoltage);
  const bool quick_stop = (cw & (kCwEnableVoltage | kCwQuickStop)) == kCwEnableVoltage;
  const uint16_t low = cw & 0x0F;
  const bool shutdown = (low & 0x07) == 0x06;
  const bool switch_on = low == 0x07;
  const bool enable = low == 0x0F;
  switch (s) {
    case State::kSwitchOnDisabled:
      return shutdown ? State::kReadyToSwitchOn : s;  // 2
    case State::kReadyToSwitchOn:
      if (disable_voltage || quick_stop) return State::kSwitchOnDisabled;  // 7
      if (switch_on || enable) return State::kSwitchedOn;                  // 3
      return s;
    case State::kSwitchedOn:
      if (disable_voltage || quick_stop) return State::kSwitchOnDisabled;  // 10
      if (shutdown) return State::kReadyToSwitchOn;                        // 6
      if (enable) return State::kOperationEnabled;                         // 4
      return s;
    case State::kOperationEnabled:
      if (disable_voltage) return State::kSwitchOnDisabled;  // 9
      if (quick_stop) return State::kQuickStopActive;        // 11
      if (shutdown) return State::kReadyToSwitchOn;          // 8
      if (switch_on) return State::kSwitchedOn;              // 5
      return s;
    case State::kQuickStopActive:
      if (disable_voltage) return State::kSwitchOnDisabled;  // 12
      if (enable) return State::kOperationEnabled;           // 16
      return s;
    case State::kFault:
      return fault_reset_edge ? State::kSwitchOnDisabled : s;  // 15
    default:
      return s;
  }
}

}  // namespace cia402
}  // namespace canopen
}  // namespace binloc_drivers

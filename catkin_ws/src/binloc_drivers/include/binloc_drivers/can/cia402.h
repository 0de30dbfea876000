// CiA 402 (drives and motion control) power state machine: statusword decoding and the
// transitions, for both sides: the master chooses the controlword that moves the drive one hop
// toward a goal from the state it reports (re-decided every SYNC cycle, so nothing ever waits
// on a transition), and the simulated drive applies controlwords to its state.
#pragma once

#include <cstdint>

namespace binloc_drivers {
namespace canopen {
namespace cia402 {

enum class State {
  kNotReadyToSwitchOn,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
  kUnknown
};
const char* stateName(State s);

// Statusword 0x6041 bits.
constexpr uint16_t kSwReadyToSwitchOn = 1 << 0, kSwSwitchedOn = 1 << 1, kSwOperationEnabled = 1 << 2, kSwFault = 1 << 3,
                   kSwVoltageEnabled = 1 << 4, kSwQuickStop = 1 << 5, kSwSwitchOnDisabled = 1 << 6, kSwWarning = 1 << 7,
                   kSwRemote = 1 << 9, kSwTargetReached = 1 << 10, kSwInternalLimit = 1 << 11,
                   kSwOpModeSpecific = 1 << 12, kSwFollowingError = 1 << 13;
// Controlword 0x6040 bits and commands.
constexpr uint16_t kCwSwitchOn = 1 << 0, kCwEnableVoltage = 1 << 1, kCwQuickStop = 1 << 2, kCwEnableOperation = 1 << 3,
                   kCwFaultReset = 1 << 7, kCwHalt = 1 << 8;
constexpr uint16_t kCmdShutdown = 0x0006, kCmdSwitchOn = 0x0007, kCmdEnableOperation = 0x000F,
                   kCmdDisableVoltage = 0x0000, kCmdQuickStop = 0x0002, kCmdDisableOperation = 0x0007;

// Modes of operation 0x6060 / 0x6061 used here.
constexpr int8_t kModeProfileVelocity = 3, kModeCyclicSyncPosition = 8, kModeCyclicSyncVelocity = 9;

State decodeStatusword(uint16_t statusword);
uint16_t statusBits(State s);  // the state-defining statusword bits (drive side)

// Master side.
enum class Goal { kDisabled, kEnabled, kQuickStop };
// Controlword for one hop from `current` toward `goal`. A Fault is left only by a fault-reset
// edge: pass fault_reset_high = false on one cycle and true on the next (the master alternates).
uint16_t controlwordToward(State current, Goal goal, bool fault_reset_high);

// Drive side: the state after applying controlword `cw` in state `s` (one transition, CiA 402
// transitions 2-12, 15, 16). fault_reset_edge: bit 7 went 0 -> 1. Automatic transitions
// (0, 1, 13, 14, end of quick stop) are the drive's business, not this function's.
State applyControlword(State s, uint16_t cw, bool fault_reset_edge);

}  // namespace cia402
}  // namespace canopen
}  // namespace binloc_drivers

// CiA 402 power state machine: statusword decoding against the table of the standard, the
// master's controlword choice, and the drive's transitions, then both closed on each other.
#include <binloc_drivers/can/cia402.h>
#include <gtest/gtest.h>

using namespace binloc_drivers::canopen::cia402;

TEST(Cia402, DecodesTheStatuswordTable) {
  // Values as real drives report them (bit 4 voltage, 9 remote and 10 target reached set where
  // drives usually set them; they must not matter).
  EXPECT_EQ(decodeStatusword(0x0000), State::kNotReadyToSwitchOn);
  EXPECT_EQ(decodeStatusword(0x0250), State::kSwitchOnDisabled);
  EXPECT_EQ(decodeStatusword(0x0231), State::kReadyToSwitchOn);
  EXPECT_EQ(decodeStatusword(0x0233), State::kSwitchedOn);
  EXPECT_EQ(decodeStatusword(0x0637), State::kOperationEnabled);
  EXPECT_EQ(decodeStatusword(0x0617), State::kQuickStopActive);
  EXPECT_EQ(decodeStatusword(0x021F), State::kFaultReactionActive);
  EXPECT_EQ(decodeStatusword(0x0218), State::kFault);
  EXPECT_EQ(decodeStatusword(0x0011), State::kUnknown);  // ready to switch on without quick-stop bit
  for (State s : {State::kNotReadyToSwitchOn, State::kSwitchOnDisabled, State::kReadyToSwitchOn, State::kSwitchedOn,
                  State::kOperationEnabled, State::kQuickStopActive, State::kFaultReactionActive, State::kFault}) {
    EXPECT_EQ(decodeStatusword(statusBits(s)), s) << stateName(s);
  }
}

TEST(Cia402, MasterEnablesInThreeHops) {
  EXPECT_EQ(controlwordToward(State::kSwitchOnDisabled, Goal::kEnabled, false), kCmdShutdown);
  EXPECT_EQ(controlwordToward(State::kReadyToSwitchOn, Goal::kEnabled, false), kCmdSwitchOn);
  EXPECT_EQ(controlwordToward(State::kSwitchedOn, Goal::kEnabled, false), kCmdEnableOperation);
  EXPECT_EQ(controlwordToward(State::kOperationEnabled, Goal::kEnabled, false), kCmdEnableOperation);
  EXPECT_EQ(controlwordToward(State::kOperationEnabled, Goal::kQuickStop, false), kCmdQuickStop);
  EXPECT_EQ(controlwordToward(State::kOperationEnabled, Goal::kDisabled, false), kCmdDisableOperation);
  EXPECT_EQ(controlwordToward(State::kFault, Goal::kEnabled, false), 0x0000);
  EXPECT_EQ(controlwordToward(State::kFault, Goal::kEnabled, true), kCwFaultReset);
  EXPECT_EQ(controlwordToward(State::kFault, Goal::kDisabled, true), 0x0000);  // no reset unasked
}

TEST(Cia402, DriveTransitions) {
  EXPECT_EQ(applyControlword(State::kSwitchOnDisabled, kCmdShutdown, false), State::kReadyToSwitchOn);         // 2
  EXPECT_EQ(applyControlword(State::kReadyToSwitchOn, kCmdSwitchOn, false), State::kSwitchedOn);               // 3
  EXPECT_EQ(applyControlword(State::kSwitchedOn, kCmdEnableOperation, false), State::kOperationEnabled);       // 4
  EXPECT_EQ(applyControlword(State::kOperationEnabled, kCmdDisableOperation, false), State::kSwitchedOn);      // 5
  EXPECT_EQ(applyControlword(State::kSwitchedOn, kCmdShutdown, false), State::kReadyToSwitchOn);               // 6
  EXPECT_EQ(applyControlword(State::kReadyToSwitchOn, kCmdQuickStop, false), State::kSwitchOnDisabled);        // 7
  EXPECT_EQ(applyControlword(State::kOperationEnabled, kCmdShutdown, false), State::kReadyToSwitchOn);         // 8
  EXPECT_EQ(applyControlword(State::kOperationEnabled, kCmdDisableVoltage, false), State::kSwitchOnDisabled);  // 9
  EXPECT_EQ(applyControlword(State::kSwitchedOn, kCmdDisableVoltage, false), State::kSwitchOnDisabled);        // 10
  EXPECT_EQ(applyControlword(State::kOperationEnabled, kCmdQuickStop, false), State::kQuickStopActive);        // 11
  EXPECT_EQ(applyControlword(State::kQuickStopActive, kCmdDisableVoltage, false), State::kSwitchOnDisabled);   // 12
  EXPECT_EQ(applyControlword(State::kFault, kCwFaultReset, true), State::kSwitchOnDisabled);                   // 15
  EXPECT_EQ(applyControlword(State::kQuickStopActive, kCmdEnableOperation, false), State::kOperationEnabled);  // 16
  // Holding bit 7 high is not an edge: the fault stays.
  EXPECT_EQ(applyControlword(State::kFault, kCwFaultReset, false), State::kFault);
  // Enable operation is not accepted from switch on disabled (no skipping states).
  EXPECT_EQ(applyControlword(State::kSwitchOnDisabled, kCmdEnableOperation, false), State::kSwitchOnDisabled);
}

// Master and drive closed on each other, one cycle per hop, as over PDOs.
static int cyclesTo(State from, Goal goal, State want, int limit = 20) {
  State s = from;
  bool high = false, prev_bit = false;
  for (int k = 1; k <= limit; ++k) {
    high = !high;
    const uint16_t cw = controlwordToward(s, goal, high);
    const bool bit = cw & kCwFaultReset;
    s = applyControlword(s, cw, bit && !prev_bit);
    prev_bit = bit;
    if (s == want) return k;
  }
  return -1;
}

TEST(Cia402, ClosedLoopReachesEveryGoal) {
  EXPECT_EQ(cyclesTo(State::kSwitchOnDisabled, Goal::kEnabled, State::kOperationEnabled), 3);
  EXPECT_EQ(cyclesTo(State::kOperationEnabled, Goal::kDisabled, State::kSwitchOnDisabled), 2);
  EXPECT_EQ(cyclesTo(State::kOperationEnabled, Goal::kQuickStop, State::kQuickStopActive), 1);
  // Fault -> (reset edge) switch on disabled -> ... -> enabled.
  const int k = cyclesTo(State::kFault, Goal::kEnabled, State::kOperationEnabled);
  EXPECT_GE(k, 4);
  EXPECT_LE(k, 5);
  // From quick stop the master goes round through switch on disabled.
  EXPECT_EQ(cyclesTo(State::kQuickStopActive, Goal::kEnabled, State::kOperationEnabled), 4);
}

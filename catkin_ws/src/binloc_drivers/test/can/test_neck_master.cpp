// One NeckDriveMaster on a CanopenNetwork against one SimDrive, in-process over the real
// simulated bus, in simulated time (network_rig.h).
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "network_rig.h"

using namespace binloc_drivers::canopen;
using cia402::State;

namespace {
// Node 5, the drive truly at 0.3 rad at power-on.
struct Rig : binloc_drivers::test::NetworkRig {
  explicit Rig(bool with_drive = true, bool with_bus = true) : NetworkRig({5}, 0.3, with_drive, with_bus) {}
};
}  // namespace

TEST(NeckMaster, BringUpConfiguresTheDriveAndStaysDisabled) {
  Rig r;
  ASSERT_TRUE(r.bringUp()) << r.master()->status().fault_text;
  r.run(0.3);
  const NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.drive_state, State::kSwitchOnDisabled);  // safe start: never enabled by itself
  EXPECT_FALSE(s.enable_requested);
  EXPECT_TRUE(s.fault_text.empty()) << s.fault_text;
  EXPECT_EQ(s.device_name, "binloc simulated CiA 402 neck drive");  // a segmented upload
  EXPECT_NEAR(s.position, 0.3, 1e-4);
  EXPECT_EQ(r.drive()->nmtState(), NmtState::kOperational);
  const ObjectDictionary& od = r.drive()->objects();
  EXPECT_EQ(od.get(0x1017, 0), 100);
  EXPECT_EQ(od.get(0x1006, 0), 10000);
  EXPECT_EQ(od.get(0x1A00, 0), 2);
  EXPECT_EQ(od.get(0x1A00, 1), 0x60410010);
  EXPECT_EQ(od.get(0x1A00, 2), 0x60610008);
  EXPECT_EQ(od.get(0x1A01, 1), 0x60640020);
  EXPECT_EQ(od.get(0x1600, 2), 0x60600008);
  EXPECT_EQ(od.get(0x1601, 1), 0x607A0020);
  EXPECT_EQ(od.get(0x1801, 1), 0x285);  // valid, node 5
  EXPECT_EQ(od.get(0x1801, 2), 1);      // synchronous
  EXPECT_EQ(s.sdo_retries, 0u);
}

TEST(NeckMaster, BringUpSurvivesLostFramesThroughSdoRetries) {
  Rig r;
  r.bus_->setDropRate(0.1);  // one frame in ten lost, on a seeded, reproducible pattern
  ASSERT_TRUE(r.runUntil(5.0, [&] { return r.master()->status().phase == MasterPhase::kRunning; }))
      << r.master()->status().fault_text;
  const NeckDriveStatus s = r.master()->status();
  EXPECT_GT(s.sdo_retries, 0u);
  EXPECT_GE(s.sdo_timeouts, s.sdo_retries);  // every retry follows a time-out
  EXPECT_EQ(s.sdo_aborts, 0u);               // a lost frame is never mistaken for a refusal
  EXPECT_EQ(r.drive()->objects().get(0x1A01, 2), 0x606C0020);
  EXPECT_EQ(r.drive()->objects().get(0x1401, 1), 0x305);
}

TEST(NeckMaster, EnableThenMoveToATargetInPositionMode) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable()) << r.master()->status().fault_text;
  const double goal = 1.2;
  double peak_speed = 0.0, worst_lag = 0.0;
  r.run(2.0, [&] {
    r.master()->commandPosition(goal, r.t_);
    const NeckDriveStatus s = r.master()->status();
    peak_speed = std::max(peak_speed, std::fabs(r.drive()->trueVelocity()));
    worst_lag = std::max(worst_lag, std::fabs(s.setpoint_position - r.drive()->trueAngle()));
  });
  const NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.mode_display, cia402::kModeCyclicSyncPosition);
  EXPECT_NEAR(r.drive()->trueAngle(), goal, 0.005);
  EXPECT_NEAR(s.position, goal, 0.005);
  EXPECT_LE(peak_speed,
            r.master_configs_[0].limits.velocity_max * 1.05);  // the setpoint's limit, plus the loop's overshoot
  EXPECT_LT(worst_lag, 0.1);                                   // never near the following-error window
}

TEST(NeckMaster, VelocityModeStopsAtTheSoftLimit) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  double highest = -10.0;
  r.run(2.5, [&] {
    r.master()->commandVelocity(2.0, r.t_);
    highest = std::max(highest, r.drive()->trueAngle());
  });
  const NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.mode_display, cia402::kModeProfileVelocity);
  EXPECT_LE(highest, r.master_configs_[0].limits.position_max + 0.02);
  EXPECT_GT(highest, r.master_configs_[0].limits.position_max - 0.05);  // it did get there
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 0.02);
  EXPECT_EQ(s.drive_state, State::kOperationEnabled);
}

TEST(NeckMaster, CommandWatchdogStopsTheMotor) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(0.8, [&] { r.master()->commandVelocity(1.0, r.t_); });
  ASSERT_NEAR(r.drive()->trueVelocity(), 1.0, 0.05);
  const double last = r.t_;
  r.run(0.25);  // within the 0.3 s: still obeying the last command
  EXPECT_NEAR(r.drive()->trueVelocity(), 1.0, 0.05);
  EXPECT_FALSE(r.master()->status().watchdog_stopped);
  // 0.3 s, then a ramp of v / a_max = 0.125 s, plus the loops' lag.
  ASSERT_TRUE(r.runUntil(0.4, [&] { return std::fabs(r.drive()->trueVelocity()) < 0.01; }));
  EXPECT_GT(r.t_ - last, 0.3);
  EXPECT_LT(r.t_ - last, 0.3 + 0.125 + 0.1);
  EXPECT_TRUE(r.master()->status().watchdog_stopped);
  EXPECT_EQ(r.master()->status().drive_state, State::kOperationEnabled);  // stopped, not faulted
}

TEST(NeckMaster, LostFramesAreCountedAsMissedTpdosAndTheDriveRidesThroughThem) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  auto keep_moving = [&] { r.master()->commandVelocity(0.3, r.t_); };
  r.run(1.0, keep_moving);
  EXPECT_EQ(r.master()->status().tpdos_missed, 0u);  // a clean bus: every SYNC answered in its cycle
  const uint64_t syncs = r.master()->status().sync_count;
  r.bus_->setDropRate(0.02);
  r.run(5.0, keep_moving);
  r.bus_->setDropRate(0.0);
  const NeckDriveStatus s = r.master()->status();
  // A cycle misses its TPDO2 when the SYNC or the TPDO2 is lost: about 1 - 0.98^2 = 4 % of them.
  const double missed = static_cast<double>(s.tpdos_missed) / static_cast<double>(s.sync_count - syncs);
  EXPECT_GT(missed, 0.01);
  EXPECT_LT(missed, 0.10);
  EXPECT_TRUE(r.enabled()) << s.fault_text;
  r.run(1.0, keep_moving);
  EXPECT_EQ(r.master()->status().tpdos_missed, s.tpdos_missed);  // none once the bus is clean again
}

TEST(NeckMaster, HeartbeatLossIsDetectedWithinTheTimeOutOfSixAndAHalfPeriodsAndStopsTheMotion) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  auto keep_moving = [&] { r.master()->commandVelocity(1.0, r.t_); };
  r.run(0.6, keep_moving);
  const double killed = r.t_;
  r.drive()->inject(SimDrive::Fault::kHeartbeatStop, r.t_);
  ASSERT_TRUE(r.runUntil(
      1.0, [&] { return r.master()->status().phase == MasterPhase::kHeartbeatLost; }, keep_moving));
  // The last heartbeat came up to one period (100 ms) before; checked every SYNC (10 ms).
  EXPECT_LE(r.t_ - killed, 6.5 * 0.1 + 0.01 + 1e-9);
  EXPECT_GE(r.t_ - killed, 5.5 * 0.1);
  EXPECT_NE(r.master()->status().fault_text.find("heartbeat lost"), std::string::npos);
  EXPECT_TRUE(r.master()->status().fault);
  // The quick stop brings the joint to rest although commands keep coming.
  ASSERT_TRUE(r.runUntil(
      0.5, [&] { return std::fabs(r.drive()->trueVelocity()) < 0.01; }, keep_moving));
  r.run(0.2, keep_moving);
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 0.01);
  // recover: a new bring-up (NMT reset restores the producer) and back to operation enabled.
  r.master()->recover();
  ASSERT_TRUE(r.runUntil(2.0, [&] { return r.enabled(); })) << r.master()->status().fault_text;
  EXPECT_TRUE(r.master()->status().fault_text.empty()) << r.master()->status().fault_text;
}

TEST(NeckMaster, DriveFaultsStopAndRecoverReturnsToOperationEnabled) {
  for (SimDrive::Fault fault : {SimDrive::Fault::kFollowingError, SimDrive::Fault::kOverCurrent}) {
    Rig r;
    ASSERT_TRUE(r.bringUp());
    ASSERT_TRUE(r.enable());
    r.run(0.5, [&] { r.master()->commandVelocity(0.8, r.t_); });
    r.drive()->inject(fault, r.t_);
    ASSERT_TRUE(r.runUntil(
        1.0, [&] { return r.master()->status().drive_state == State::kFault; },
        [&] { r.master()->commandVelocity(0.8, r.t_); }));
    r.run(0.6, [&] { r.master()->commandVelocity(0.8, r.t_); });
    NeckDriveStatus s = r.master()->status();
    EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 0.01);
    EXPECT_FALSE(s.enable_requested);
    const char* code =
        fault == SimDrive::Fault::kFollowingError ? "0x8611 following error" : "0x2310 continuous over-current";
    EXPECT_NE(s.fault_text.find(code), std::string::npos) << s.fault_text;
    // enable() alone does not clear a fault.
    r.master()->enable();
    r.run(0.2);
    EXPECT_EQ(r.master()->status().drive_state, State::kFault);
    r.master()->recover();
    ASSERT_TRUE(r.runUntil(0.5, [&] { return r.enabled(); })) << r.master()->status().fault_text;
    EXPECT_TRUE(r.master()->status().fault_text.empty());
    r.run(1.0, [&] { r.master()->commandPosition(0.0, r.t_); });
    EXPECT_NEAR(r.drive()->trueAngle(), 0.0, 0.01);
  }
}

TEST(NeckMaster, RecoversAfterABusOff) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(0.5, [&] { r.master()->commandVelocity(0.5, r.t_); });
  EXPECT_EQ(r.bus_->busOff("master", std::chrono::milliseconds(200)), 1);
  // The bus-off lasts 200 ms of wall-clock time on the bus: pace the rig near real time
  // (1 ms of sleep per 10 ms cycle) until the controller restarts.
  auto pace = [] { std::this_thread::sleep_for(std::chrono::milliseconds(1)); };
  ASSERT_TRUE(r.runUntil(
      5.0, [&] { return r.master()->status().bus_off; }, pace));
  ASSERT_TRUE(r.runUntil(
      60.0, [&] { return !r.master()->status().bus_off; }, pace));
  EXPECT_EQ(r.master()->status().bus.bus_off, 1u);
  EXPECT_EQ(r.master()->status().bus.restarts, 1u);
  // The drive stopped on the lost SYNC; the master resets it and enables it again by itself.
  ASSERT_TRUE(r.runUntil(1.0, [&] { return r.enabled(); })) << r.master()->status().fault_text;
  r.run(1.5, [&] { r.master()->commandPosition(1.0, r.t_); });
  EXPECT_NEAR(r.drive()->trueAngle(), 1.0, 0.01);
  const NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.phase, MasterPhase::kRunning) << s.fault_text;
  EXPECT_EQ(s.drive_state, State::kOperationEnabled) << s.fault_text << " / " << s.last_emcy << " / " << s.note;
}

TEST(NeckMaster, ABusOffWithoutRestartIsReportedAsOffUntilTheControllerRestarts) {
  Rig r(false);
  r.network_config_.bus_options.restart_timeout_ms = 100;
  r.makeNetwork();
  r.addDrive();
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(0.5, [&] { r.master()->commandVelocity(0.5, r.t_); });
  EXPECT_EQ(r.bus_->busOff("master", std::chrono::milliseconds(0)), 1);  // no restart-ms
  auto pace = [&] {
    r.master()->commandVelocity(0.5, r.t_);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  };
  ASSERT_TRUE(r.runUntil(
      5.0, [&] { return r.master()->status().bus_off; }, pace));
  r.run(2.0, pace);  // 200 cycles paced at 1 ms: more than 100 ms of real time
  NeckDriveStatus s = r.master()->status();
  EXPECT_TRUE(s.bus_off);
  EXPECT_EQ(s.bus_state, binloc_drivers::can::BusState::kBusOff);
  EXPECT_EQ(s.note.find("bus restarted"), std::string::npos) << s.note;
  EXPECT_NE(s.bus_error.find("the controller has not restarted: restart it"), std::string::npos) << s.bus_error;
  EXPECT_EQ(s.bus.reopens, 0u);
  // Its master's heartbeat cut off, the drive stopped by itself and nothing re-enabled it.
  EXPECT_NE(r.drive()->state(), State::kOperationEnabled);
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 1e-6);
  std::string reply;
  ASSERT_TRUE(r.bus_->execute("restart master", &reply)) << reply;
  ASSERT_TRUE(r.runUntil(
      5.0, [&] { return !r.master()->status().bus_off; }, pace));
  EXPECT_EQ(r.master()->status().note, "bus restarted after bus-off");
  ASSERT_TRUE(r.runUntil(
      1.0, [&] { return r.enabled(); }, pace))
      << r.master()->status().fault_text;
}

TEST(NeckMaster, ADriveThatRebootsIsReconfiguredButLeftDisabled) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(0.3, [&] { r.master()->commandVelocity(0.5, r.t_); });
  r.addDrive();  // power cycle (emergency stop): a new drive boots on the bus
  ASSERT_TRUE(r.runUntil(
      0.5, [&] { return r.master()->status().note.find("rebooted unexpectedly") != std::string::npos; },
      [&] { r.master()->commandVelocity(0.5, r.t_); }));
  ASSERT_TRUE(r.bringUp());
  r.run(0.5, [&] { r.master()->commandVelocity(0.5, r.t_); });
  const NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.drive_state, State::kSwitchOnDisabled);  // commands keep coming, yet it stays still
  EXPECT_FALSE(s.enable_requested);
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 1e-9);
  EXPECT_EQ(r.drive()->objects().get(0x1A01, 1), 0x60640020);  // mapped again
  ASSERT_TRUE(r.enable());
}

TEST(NeckMaster, AbsentDriveIsRetriedWithAClearErrorThenComesUp) {
  Rig r(false);
  r.run(2.5);
  NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.phase, MasterPhase::kResetting);
  EXPECT_NE(s.fault_text.find("drive node 5 absent: no boot-up within 1.0"), std::string::npos) << s.fault_text;
  EXPECT_NE(s.fault_text.find("retrying"), std::string::npos);
  EXPECT_GE(s.bringup_attempts, 2u);
  r.addDrive();
  ASSERT_TRUE(r.bringUp()) << r.master()->status().fault_text;
  EXPECT_TRUE(r.master()->status().fault_text.empty()) << r.master()->status().fault_text;
  ASSERT_TRUE(r.enable());
}

TEST(NeckMaster, AbsentBusIsRetried) {
  Rig r(false, false);
  r.network_->step(0.0);
  NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.phase, MasterPhase::kBusDown);
  EXPECT_NE(s.fault_text.find("cannot connect to the simulated CAN bus"), std::string::npos) << s.fault_text;
  r.startBus();
  r.addDrive();
  ASSERT_TRUE(r.bringUp()) << r.master()->status().fault_text;
}

TEST(NeckMaster, HomingOnTheCurrentPosition) {
  Rig r(false);
  r.master_configs_[0].home_at_start = true;
  r.master_configs_[0].home_position = -0.5;
  r.makeNetwork();
  r.addDrive();
  ASSERT_TRUE(r.bringUp());
  r.run(0.1);
  EXPECT_NEAR(r.master()->status().position, -0.5, 1e-4);  // the drive is at 0.3 rad truly
  ASSERT_TRUE(r.enable());
  r.run(1.0, [&] { r.master()->commandPosition(-0.2, r.t_); });
  EXPECT_NEAR(r.drive()->trueAngle(), 0.3 + 0.3, 0.005);  // moved +0.3 rad in joint terms
}

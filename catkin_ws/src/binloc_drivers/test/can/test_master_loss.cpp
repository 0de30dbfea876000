// What a CiA 402 drive does when its master goes away (issue 19), master and SimDrive in-process
// over the simulated bus (network_rig.h): the drive consumes the master's heartbeat and applies
// 0x6007 by itself; a drive without a consumer is run and reported; a clean shutdown disables
// the drive and sets it pre-operational, as seen by a third node on the bus.
#include <gtest/gtest.h>

#include <cmath>

#include "network_rig.h"

using namespace binloc_drivers::canopen;
using binloc_drivers::can::CanBus;
using binloc_drivers::can::ReadStatus;
using cia402::State;

namespace {
struct Rig : binloc_drivers::test::NetworkRig {
  Rig() : NetworkRig({5}, 0.3, false) {}
  // The master is gone: only the drives run (1 ms steps).
  void runDrivesOnly(double seconds, const std::function<bool()>& until = nullptr) {
    const double end = t_ + seconds;
    while (t_ < end - 1e-9 && !(until && until())) {
      t_ += 0.001;
      for (const auto& d : drives_) d->step(t_);
      settle();
    }
  }
};
}  // namespace

TEST(MasterLoss, TheDriveLeavesOperationEnabledWithinTheConsumerTimeWhenTheMasterStops) {
  Rig r;
  r.addDrive();
  ASSERT_TRUE(r.bringUp()) << r.master()->status().fault_text;
  const ObjectDictionary& od = r.drive()->objects();
  EXPECT_EQ(od.get(0x1016, 1), (127 << 16) | 150);  // the master's node id and 150 ms
  EXPECT_EQ(od.get(0x6007, 0), 3);                  // quick stop
  const NeckDriveStatus s = r.master()->status();
  EXPECT_TRUE(s.detects_master_loss);
  EXPECT_NE(s.master_loss.find("consumes the master's heartbeat (node 127, 150 ms, 0x1016); reaction quick stop (3)"),
            std::string::npos)
      << s.master_loss;
  ASSERT_TRUE(r.enable());
  r.run(0.8, [&] { r.master()->commandVelocity(0.5, r.t_); });
  ASSERT_NEAR(r.drive()->trueVelocity(), 0.5, 0.02);
  // The master process dies (no step, no heartbeat, no SYNC) between two of its periods.
  const double died = r.t_;
  r.runDrivesOnly(1.0, [&] { return r.drive()->state() != State::kOperationEnabled; });
  // Its last heartbeat went out at most one heartbeat period (20 ms) before it died.
  EXPECT_LE(r.t_ - died, 0.150 + 0.002);
  EXPECT_GE(r.t_ - died, 0.150 - 0.020 - 0.002);
  r.runDrivesOnly(0.5);
  EXPECT_EQ(r.drive()->state(), State::kSwitchOnDisabled);  // quick stop done: 605A = 2
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 1e-6);
}

TEST(MasterLoss, ADriveWithoutAHeartbeatConsumerRunsAndTheDiagnosticsSayItCannotDetectADeadMaster) {
  Rig r;
  r.drive_configs_[0].heartbeat_consumer = false;  // no 0x1016, no 0x6007, no node guarding
  r.addDrive();
  ASSERT_TRUE(r.bringUp()) << r.master()->status().fault_text;
  const NeckDriveStatus s = r.master()->status();
  EXPECT_FALSE(s.detects_master_loss);
  EXPECT_NE(s.master_loss.find("drive node 5 cannot detect a dead master: it has neither a heartbeat consumer "
                               "(0x1016) nor node guarding (0x100C)"),
            std::string::npos)
      << s.master_loss;
  EXPECT_TRUE(s.fault_text.empty()) << s.fault_text;  // a warning, not a refusal
  ASSERT_TRUE(r.enable());
  r.run(0.8, [&] { r.master()->commandVelocity(0.5, r.t_); });
  // What the issue found on a real drive: without a consumer it keeps turning.
  r.runDrivesOnly(1.0);
  EXPECT_EQ(r.drive()->state(), State::kOperationEnabled);
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.5, 0.02);
}

TEST(MasterLoss, ADriveWithoutAConsumerButWithNodeGuardingIsGuardedAndStopsWhenTheMasterStops) {
  Rig r;
  r.drive_configs_[0].heartbeat_consumer = false;
  r.drive_configs_[0].node_guarding = true;
  r.addDrive();
  ASSERT_TRUE(r.bringUp()) << r.master()->status().fault_text;
  const ObjectDictionary& od = r.drive()->objects();
  EXPECT_EQ(od.get(0x100C, 0), 100);  // guard time = the drive's heartbeat period
  EXPECT_EQ(od.get(0x100D, 0), 2);    // 2 x 100 ms covers the 150 ms master time-out
  const NeckDriveStatus s = r.master()->status();
  EXPECT_TRUE(s.detects_master_loss);
  EXPECT_EQ(s.master_loss,
            "drive has no heartbeat consumer (0x1016): node guarding every 100 ms, life time factor 2; reaction quick "
            "stop (3)");
  ASSERT_TRUE(r.enable());
  r.run(0.8, [&] { r.master()->commandVelocity(0.5, r.t_); });
  EXPECT_TRUE(r.enabled());  // guarded all along: the answers keep the master's supervision happy too
  const double died = r.t_;
  r.runDrivesOnly(1.0, [&] { return r.drive()->state() != State::kOperationEnabled; });
  // The last guard request went out at most one guard time before: life time 200 ms.
  EXPECT_LE(r.t_ - died, 0.200 + 0.002);
  EXPECT_GE(r.t_ - died, 0.200 - 0.100 - 0.002);
  r.runDrivesOnly(0.5);
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 1e-6);
}

TEST(MasterLoss, ACleanShutdownDisablesTheDriveAndSetsItPreOperationalOnTheBus) {
  Rig r;
  r.addDrive();
  std::unique_ptr<CanBus> sniffer = CanBus::open(r.network_config_.bus_url);
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(0.8, [&] { r.master()->commandVelocity(0.5, r.t_); });
  can_frame f;
  while (sniffer->read(&f, 0) != ReadStatus::kTimeout) {
  }
  r.network_->shutdown();
  // On the bus, in this order: RPDO1 with disable voltage, the SYNC that applies it, NMT
  // enter pre-operational for node 5 (read until the NMT command, which comes last).
  std::vector<can_frame> seen;
  while ((seen.empty() || seen.back().can_id != 0x000) && sniffer->read(&f, 1000) == ReadStatus::kFrame) {
    if (f.can_id == 0x205 || f.can_id == 0x080 || f.can_id == 0x000) seen.push_back(f);
  }
  r.runDrivesOnly(0.05);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0].can_id, 0x205u);
  EXPECT_EQ(getLe(seen[0].data, 2), cia402::kCmdDisableVoltage);
  EXPECT_EQ(seen[1].can_id, 0x080u);
  EXPECT_EQ(seen[2].can_id, 0x000u);
  EXPECT_EQ(seen[2].data[0], static_cast<uint8_t>(NmtCommand::kEnterPreOperational));
  EXPECT_EQ(seen[2].data[1], 5);
  EXPECT_EQ(r.drive()->state(), State::kSwitchOnDisabled);
  EXPECT_EQ(r.drive()->nmtState(), NmtState::kPreOperational);
}

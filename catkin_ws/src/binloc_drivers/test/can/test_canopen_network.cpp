// Several drives on one CanopenNetwork: each master acts on its own node's frames only, one
// SYNC per period whatever the number of drives, and the settings' validation.
#include <binloc_drivers/can/canopen_network.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "network_rig.h"

using namespace binloc_drivers::canopen;
using binloc_drivers::can::CanBus;
using binloc_drivers::can::ReadStatus;
using binloc_drivers::test::NetworkRig;
using cia402::State;

TEST(CanopenNetwork, TwoDrivesOnOneBusFollowTheirOwnCommandsAndOnlyTheirOwnFrames) {
  NetworkRig r({1, 2}, 0.0);
  ASSERT_TRUE(r.bringUp()) << r.master(0)->status().fault_text << " / " << r.master(1)->status().fault_text;
  // Each drive was configured through its own SDO channel: its own PDO COB-IDs.
  EXPECT_EQ(r.drive(0)->objects().get(0x1801, 1), 0x281);
  EXPECT_EQ(r.drive(1)->objects().get(0x1801, 1), 0x282);
  ASSERT_TRUE(r.enable());
  const double goal[2] = {1.0, -0.7};
  double worst_image_error = 0.0;  // |what master i believes - where drive i truly is|
  r.run(2.0, [&] {
    for (size_t i = 0; i < 2; ++i) {
      r.master(i)->commandPosition(goal[i], r.t_);
      const NeckDriveStatus s = r.master(i)->status();
      worst_image_error = std::max(worst_image_error, std::fabs(s.position - r.drive(i)->trueAngle()));
    }
  });
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(r.drive(i)->trueAngle(), goal[i], 0.005) << "drive " << i;
    EXPECT_NEAR(r.master(i)->status().position, goal[i], 0.005) << "master " << i;
  }
  // The image lags by the TPDO's age, two periods at most (sampled on the previous SYNC, read
  // on this one), at up to velocity_max: never the other drive's position, 1.7 rad away at the end.
  EXPECT_LT(worst_image_error, 2 * 0.01 * r.master_configs_[0].limits.velocity_max * 1.05);

  // A fault of drive 2 (its EMCY, its statusword) is acted on by master 2 alone.
  r.drive(1)->inject(SimDrive::Fault::kFollowingError, r.t_);
  ASSERT_TRUE(r.runUntil(1.0, [&] { return r.master(1)->status().drive_state == State::kFault; }));
  r.run(0.5, [&] { r.master(0)->commandVelocity(-0.5, r.t_); });
  const NeckDriveStatus s1 = r.master(0)->status(), s2 = r.master(1)->status();
  EXPECT_NE(s2.fault_text.find("0x8611 following error"), std::string::npos) << s2.fault_text;
  EXPECT_EQ(s2.emcy_count, 1u);
  EXPECT_EQ(s1.emcy_count, 0u);
  EXPECT_TRUE(s1.fault_text.empty()) << s1.fault_text;
  EXPECT_TRUE(r.enabled(0));
  EXPECT_NEAR(r.drive(0)->trueVelocity(), -0.5, 0.05);  // still obeying its own command
}

TEST(CanopenNetwork, OneSyncPerPeriodWhateverTheNumberOfDrives) {
  for (const std::vector<int>& nodes : {std::vector<int>{1}, std::vector<int>{1, 2, 3}}) {
    NetworkRig r(nodes, 0.0);
    ASSERT_TRUE(r.bringUp());
    // A listener on the same bus sees every frame the network sends.
    const std::unique_ptr<CanBus> sniffer = CanBus::open(r.network_config_.bus_url);
    r.run(0.05);  // connected before counting
    can_frame f;
    while (sniffer->read(&f, 0) != ReadStatus::kTimeout) {
    }
    const uint64_t network_before = r.network_->syncCount();
    int syncs = 0, rpdo1[4] = {0, 0, 0, 0};
    const int periods = 50;
    for (int k = 0; k < periods; ++k) {
      r.cycle();
      while (sniffer->read(&f, 0) == ReadStatus::kFrame) {
        if (isSync(f)) ++syncs;
        for (int id : nodes) rpdo1[id] += f.can_id == kCobRpdo1 + static_cast<canid_t>(id);
      }
    }
    EXPECT_EQ(syncs, periods) << nodes.size() << " drives";
    EXPECT_EQ(r.network_->syncCount() - network_before, static_cast<uint64_t>(periods));
    for (int id : nodes) EXPECT_EQ(rpdo1[id], periods) << "node " << id;  // one RPDO1 each per SYNC
  }
}

TEST(CanopenNetwork, ANodeIdIsTakenOnce) {
  CanopenNetwork network(CanopenNetworkConfig{});
  NeckDriveConfig c;
  c.node_id = 3;
  network.addDrive(c);
  try {
    network.addDrive(c);
    FAIL() << "a second drive with node id 3 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("node_id 3 is already on this bus"), std::string::npos) << e.what();
  }
  c.node_id = 128;
  EXPECT_THROW(network.addDrive(c), std::invalid_argument);
}

TEST(CanopenNetwork, ValidationNamesTheParameterAndTheRemedy) {
  EXPECT_EQ(NeckDriveConfig().validate(), "");
  EXPECT_EQ(CanopenNetworkConfig().validate(), "");
  struct Case {
    std::function<void(NeckDriveConfig&)> spoil;
    const char* parameter;
    const char* remedy;
  };
  const Case drive_cases[] = {
      {[](NeckDriveConfig& c) { c.node_id = 0; }, "node_id", "1..127"},
      {[](NeckDriveConfig& c) { c.heartbeat_period_ms = 70000; }, "heartbeat_period_ms", "0..65535"},
      {[](NeckDriveConfig& c) { c.sdo.timeout_s = 0.0; }, "sdo_timeout", "> 0 s"},
      {[](NeckDriveConfig& c) { c.sdo.max_retries = -1; }, "sdo_retries", ">= 0"},
      {[](NeckDriveConfig& c) { c.counts_per_revolution = -4096.0; }, "counts_per_revolution", "> 0"},
      {[](NeckDriveConfig& c) { c.limits.position_min = 3.0; }, "position_min", "below position_max"},
      {[](NeckDriveConfig& c) { c.limits.velocity_max = std::nan(""); }, "velocity_max", "> 0 rad/s"},
      {[](NeckDriveConfig& c) { c.limits.acceleration_max = 0.0; }, "acceleration_max", "> 0 rad/s^2"},
      {[](NeckDriveConfig& c) { c.command_timeout_s = 0.0; }, "command_timeout", "> 0 s"},
      {[](NeckDriveConfig& c) { c.following_error_window = -0.1; }, "following_error_window", "> 0 rad"},
  };
  for (const Case& k : drive_cases) {
    NeckDriveConfig c;
    k.spoil(c);
    const std::string why = c.validate();
    EXPECT_EQ(why.rfind(k.parameter, 0), 0u) << why;  // the parameter's name first
    EXPECT_NE(why.find(k.remedy), std::string::npos) << why;
  }
  CanopenNetworkConfig n;
  n.bus_url = "can0";
  EXPECT_NE(n.validate().find("bus_url: unknown CAN bus URL 'can0': use socketcan:<iface> or sim:<socket path>"),
            std::string::npos)
      << n.validate();
  n = CanopenNetworkConfig();
  n.sync_period_s = 0.5;
  EXPECT_EQ(n.validate().rfind("sync_period must be in [0.001, 0.1] s", 0), 0u) << n.validate();
}

// The master's supervision of the drive's heartbeat under frame loss and its automatic recovery
// (issue 19), master and SimDrive in-process over the simulated bus (network_rig.h), simulated
// time. The time-out of 6.5 periods comes from the loss model in src/can/README.md (Heartbeat
// time-out): P(6 heartbeats lost in a row) = p^6.
#include <gtest/gtest.h>

#include <cmath>

#include "network_rig.h"

using namespace binloc_drivers::canopen;
using cia402::State;

namespace {
struct Rig : binloc_drivers::test::NetworkRig {
  // `configure` edits the master's settings before the network is made.
  explicit Rig(const std::function<void(NeckDriveConfig&)>& configure = nullptr) : NetworkRig({5}, 0.0, false) {
    if (configure) configure(master_configs_[0]);
    makeNetwork();
    addDrive();
  }
  // A slow back-and-forth (0.32 rad either side), so the joint moves all the time.
  void keepMoving() { master()->commandVelocity(0.5 * std::sin(2.0 * M_PI * t_ / 4.0), t_); }
  // Runs `seconds`, counting the entries into "heartbeat lost".
  int runCountingTrips(double seconds) {
    int trips = 0;
    bool lost = false;
    run(seconds, [&] {
      keepMoving();
      const bool now_lost = master()->status().phase == MasterPhase::kHeartbeatLost;
      trips += now_lost && !lost;
      lost = now_lost;
    });
    return trips;
  }
  // Every frame lost for `seconds` (a cable out), then a clean bus again.
  void outage(double seconds) {
    bus_->setDropRate(1.0);
    run(seconds, [&] { keepMoving(); });
    bus_->setDropRate(0.0);
  }
  bool lost() const { return master()->status().phase == MasterPhase::kHeartbeatLost; }
};

void frameLossDoesNotTrip(double rate, double seconds) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.bus_->setDropRate(rate);
  EXPECT_EQ(r.runCountingTrips(seconds), 0) << r.master()->status().fault_text;
  r.bus_->setDropRate(0.0);
  const NeckDriveStatus s = r.master()->status();
  EXPECT_GT(s.tpdos_missed, 0u);  // the loss was there
  EXPECT_EQ(s.automatic_recoveries, 0u);
  EXPECT_EQ(s.emcy_count, 0u) << s.last_emcy;  // nor did the drive's consumer of the master trip
  EXPECT_TRUE(r.enabled()) << s.fault_text;
}
}  // namespace

TEST(HeartbeatRecovery, OnePercentFrameLossForAnHourNeverTripsTheSupervision) { frameLossDoesNotTrip(0.01, 3600.0); }

TEST(HeartbeatRecovery, FivePercentFrameLossForTwentyMinutesNeverTripsTheSupervision) {
  frameLossDoesNotTrip(0.05, 1200.0);
}

TEST(HeartbeatRecovery, TheFormerLimitOfTwoAndAHalfPeriodsTripsAtFivePercentAndEachTripHealsByItself) {
  // The model's other side: 2 lost in a row, p^2 = 1/400 per heartbeat, about 7 in 5 minutes.
  Rig r([](NeckDriveConfig& c) { c.heartbeat_timeout_factor = 2.5; });
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.bus_->setDropRate(0.05);
  const int trips = r.runCountingTrips(300.0);
  r.bus_->setDropRate(0.0);
  RecordProperty("trips", trips);
  EXPECT_GE(trips, 1);
  ASSERT_TRUE(r.runUntil(
      5.0, [&] { return r.enabled(); }, [&] { r.keepMoving(); }))
      << r.master()->status().fault_text;
  EXPECT_GE(r.master()->status().automatic_recoveries, 1u);
  EXPECT_LE(r.master()->status().automatic_recoveries, static_cast<uint64_t>(trips));
}

TEST(HeartbeatRecovery, ARealLossOfOneSecondTripsAndTheReturningHeartbeatReEnablesTheDriveOnce) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(1.0, [&] { r.keepMoving(); });
  r.outage(1.0);
  EXPECT_TRUE(r.lost());
  // The soak's operator stand-in still calls recover for a heartbeat that never returns.
  EXPECT_NE(r.master()->status().fault_text.find("heartbeat lost"), std::string::npos);
  EXPECT_NE(r.master()->status().fault_text.find("brought up again if it returns, else call recover"),
            std::string::npos)
      << r.master()->status().fault_text;
  EXPECT_NE(r.drive()->state(), State::kOperationEnabled);  // its own consumer stopped it meanwhile
  ASSERT_TRUE(r.runUntil(
      3.0, [&] { return r.enabled(); }, [&] { r.keepMoving(); }))
      << r.master()->status().fault_text;
  NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.automatic_recoveries, 1u);
  EXPECT_TRUE(s.fault_text.empty()) << s.fault_text;
  EXPECT_NE(s.note.find("re-enabled automatically"), std::string::npos) << s.note;
  // Once: it stays enabled and follows the commands, and nothing counts again.
  r.run(2.0, [&] { r.master()->commandVelocity(0.4, r.t_); });
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.4, 0.02);
  s = r.master()->status();
  EXPECT_EQ(s.automatic_recoveries, 1u);
  EXPECT_TRUE(r.enabled());
}

TEST(HeartbeatRecovery, WithTheAutomaticRecoveryOffTheDriveStaysDisabledUntilRecover) {
  Rig r([](NeckDriveConfig& c) { c.resume_after_heartbeat_loss = false; });
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(1.0, [&] { r.keepMoving(); });
  r.outage(1.0);
  r.run(3.0, [&] {
    r.keepMoving();
    ASSERT_NE(r.drive()->state(), State::kOperationEnabled);
  });
  NeckDriveStatus s = r.master()->status();
  EXPECT_TRUE(r.lost());
  EXPECT_NE(s.fault_text.find("quick stop, call recover"), std::string::npos) << s.fault_text;
  EXPECT_EQ(s.automatic_recoveries, 0u);
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 1e-6);
  r.master()->recover();
  ASSERT_TRUE(r.runUntil(
      3.0, [&] { return r.enabled(); }, [&] { r.keepMoving(); }))
      << r.master()->status().fault_text;
  EXPECT_EQ(r.master()->status().automatic_recoveries, 0u);
}

TEST(HeartbeatRecovery, ADriveFaultIsNeverResetByTheAutomaticRecovery) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(1.0, [&] { r.keepMoving(); });
  r.drive()->inject(SimDrive::Fault::kOverCurrent, r.t_);  // EMCY 0x2310, fault
  r.run(0.2, [&] { r.keepMoving(); });
  ASSERT_EQ(r.drive()->state(), State::kFault);
  r.outage(1.0);
  r.run(4.0, [&] {
    r.keepMoving();
    ASSERT_NE(r.drive()->state(), State::kOperationEnabled);
  });
  NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.phase, MasterPhase::kRunning);  // brought up again: the heartbeat is back
  EXPECT_EQ(s.drive_state, State::kFault);
  EXPECT_TRUE(s.fault);
  EXPECT_EQ(s.automatic_recoveries, 0u);
  r.master()->recover();
  ASSERT_TRUE(r.runUntil(
      3.0, [&] { return r.enabled(); }, [&] { r.keepMoving(); }))
      << r.master()->status().fault_text;
}

TEST(HeartbeatRecovery, ADisableDuringTheLossIsNotUndoneWhenTheHeartbeatReturns) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(1.0, [&] { r.keepMoving(); });
  r.outage(1.0);
  r.master()->disable();
  r.run(3.0, [&] {
    r.keepMoving();
    ASSERT_NE(r.drive()->state(), State::kOperationEnabled);
  });
  EXPECT_EQ(r.master()->status().phase, MasterPhase::kRunning);
  EXPECT_EQ(r.master()->status().automatic_recoveries, 0u);
}

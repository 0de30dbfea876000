// The SYNC path allocates nothing in steady state: CanopenNetwork::step() with two drives
// (read, dispatch, each NeckDriveMaster's step, RPDOs, the SYNC, the status publication), in
// velocity mode, in position mode and while a fault is latched (the drive's, a lost heartbeat)
// and its text is read by another caller between the periods, as the ROS diagnostics do.
#include <gtest/gtest.h>

#include "binloc/testing/count_allocations.h"
#include "network_rig.h"

using namespace binloc_drivers::canopen;
using binloc_drivers::test::NetworkRig;

namespace {
// Counts what the network's step allocates, and nothing else of the rig (the simulated drives,
// the commands, the status reads stand for other threads).
struct CountingRig : NetworkRig {
  CountingRig() : NetworkRig({1, 2}, 0.0) {}
  void stepNetwork() override {
    if (!counting) return NetworkRig::stepNetwork();
    allocations += binloc_test::countAllocations([&] { NetworkRig::stepNetwork(); });
  }
  // Runs `warm_up` s uncounted, then `counted` s counted, calling `each` before every period.
  long countOver(double warm_up, double counted, const std::function<void()>& each) {
    run(warm_up, each);
    allocations = 0;
    counting = true;
    run(counted, each);
    counting = false;
    return allocations;
  }
  bool counting = false;
  long allocations = 0;
};
}  // namespace

TEST(NetworkNoAlloc, StepAllocatesNothingInVelocityAndPositionModeAndWithFaultsLatched) {
  CountingRig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  EXPECT_EQ(r.countOver(0.3, 0.5,
                        [&] {
                          r.master(0)->commandVelocity(0.4, r.t_);
                          r.master(1)->commandVelocity(-0.4, r.t_);
                        }),
            0)
      << "velocity mode";
  EXPECT_EQ(r.countOver(0.3, 0.5,
                        [&] {
                          r.master(0)->commandPosition(0.5, r.t_);
                          r.master(1)->commandPosition(-0.5, r.t_);
                        }),
            0)
      << "position mode";

  r.drive(0)->inject(SimDrive::Fault::kFollowingError, r.t_);
  ASSERT_TRUE(r.runUntil(1.0, [&] { return r.master(0)->status().drive_state == cia402::State::kFault; }));
  std::string text;
  EXPECT_EQ(r.countOver(0.2, 0.5,
                        [&] {
                          r.master(0)->commandVelocity(0.4, r.t_);  // refused while faulted, yet it keeps coming
                          r.master(1)->commandPosition(0.0, r.t_);
                          text = r.master(0)->status().fault_text;
                        }),
            0)
      << "fault latched";
  EXPECT_NE(text.find("0x8611 following error"), std::string::npos) << text;  // the fault was there all along
  EXPECT_TRUE(r.enabled(1));

  // The other latched fault, found by the master itself: a lost heartbeat (quick stop).
  r.drive(1)->inject(SimDrive::Fault::kHeartbeatStop, r.t_);
  ASSERT_TRUE(r.runUntil(1.0, [&] { return r.master(1)->status().phase == MasterPhase::kHeartbeatLost; }));
  EXPECT_EQ(r.countOver(0.2, 0.5,
                        [&] {
                          r.master(1)->commandPosition(0.3, r.t_);
                          text = r.master(1)->status().fault_text;
                        }),
            0)
      << "heartbeat lost";
  EXPECT_NE(text.find("heartbeat lost"), std::string::npos) << text;
}

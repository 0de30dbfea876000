// Bad input at the edge of the CAN master (issue 19): NaN and huge commands. Master and SimDrive
// in-process over the simulated bus (network_rig.h), simulated time. Huge values are clamped
// (the drive never exceeds the joint's limits), non-finite ones are not taken (the watchdog
// stops the joint as if nothing came).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "network_rig.h"

using namespace binloc_drivers::canopen;

namespace {
struct Rig : binloc_drivers::test::NetworkRig {
  Rig() : NetworkRig({5}, 0.0) {}
  // Runs `seconds` sending `command` every period, recording the true extremes.
  void track(double seconds, const std::function<void()>& command) {
    run(seconds, [&] {
      command();
      fastest = std::max(fastest, std::fabs(drive()->trueVelocity()));
      lowest = std::min(lowest, drive()->trueAngle());
      highest = std::max(highest, drive()->trueAngle());
    });
  }
  double fastest = 0.0, lowest = 0.0, highest = 0.0;
};
constexpr double kHuge = 1e308;
constexpr double kOvershoot = 0.02;  // the simulated drive's velocity loop around the setpoint
}  // namespace

TEST(NeckCommandEdges, HugeCommandsAreClampedToTheVelocityAndPositionLimits) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  const JointLimits l = r.master()->config().limits;
  r.track(3.0, [&] { r.master()->commandVelocity(kHuge, r.t_); });
  EXPECT_NEAR(r.drive()->trueAngle(), l.position_max, 0.02);  // stopped at the upper limit
  r.track(4.0, [&] { r.master()->commandPosition(-kHuge, r.t_); });
  EXPECT_NEAR(r.drive()->trueAngle(), l.position_min, 0.02);  // -1e308 rad is the lower limit
  r.track(3.0, [&] { r.master()->commandVelocity(kHuge, r.t_); });
  r.track(4.0, [&] { r.master()->commandVelocity(-kHuge, r.t_); });
  EXPECT_GT(r.fastest, 0.95 * l.velocity_max);  // clamped, not refused
  EXPECT_LE(r.fastest, l.velocity_max * (1 + kOvershoot));
  EXPECT_LE(r.highest, l.position_max + kOvershoot);
  EXPECT_GE(r.lowest, l.position_min - kOvershoot);
  EXPECT_TRUE(r.enabled()) << r.master()->status().fault_text;
}

TEST(NeckCommandEdges, NonFiniteCommandsAreNotTakenAndTheWatchdogStopsTheJoint) {
  Rig r;
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.track(1.0, [&] { r.master()->commandVelocity(0.5, r.t_); });
  ASSERT_NEAR(r.drive()->trueVelocity(), 0.5, 0.02);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  r.fastest = 0.0;  // from here on
  const double from = r.t_;
  int k = 0;
  bool stopped = false;
  r.track(1.5, [&] {
    switch (k++ % 4) {  // clamping any of these would have meant full speed or an end stop
      case 0:
        r.master()->commandVelocity(nan, r.t_);
        break;
      case 1:
        r.master()->commandVelocity(inf, r.t_);
        break;
      case 2:
        r.master()->commandPosition(nan, r.t_);
        break;
      default:
        r.master()->commandPosition(-inf, r.t_);
        break;
    }
    if (!stopped && r.master()->status().watchdog_stopped) {
      stopped = true;
      // The last finite command came one period before `from`; the watchdog checks each SYNC.
      EXPECT_NEAR(r.t_ - from, r.master()->config().command_timeout_s, 0.02);
    }
  });
  EXPECT_TRUE(stopped);
  EXPECT_LE(r.fastest, 0.5 * (1 + kOvershoot));
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 1e-3);
  EXPECT_TRUE(r.enabled()) << r.master()->status().fault_text;  // the watchdog stops, it does not disable
}

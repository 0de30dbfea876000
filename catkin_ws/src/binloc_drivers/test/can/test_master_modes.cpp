// The master's operation modes (issue 19), master and SimDrive in-process over the simulated
// bus (network_rig.h): switching between velocity and position commands while the joint moves
// never reverses it nor breaks the acceleration limit on the bus; a drive offering only the
// cyclic modes (8, 9) or only CSV is driven in them; position units read from the drive are
// checked against counts_per_revolution.
#include <gtest/gtest.h>

#include <cmath>

#include "network_rig.h"

using namespace binloc_drivers::canopen;
using cia402::State;

namespace {
struct Rig : binloc_drivers::test::NetworkRig {
  Rig() : NetworkRig({5}, 0.3, false) {}
};

constexpr uint32_t bit(int8_t mode) { return 1u << (mode - 1); }

// Per SYNC period: the velocity the drive reports in its TPDO (what is on the bus) and the
// setpoint's, to check them against the master's acceleration limit.
struct Trace {
  std::vector<double> bus, setpoint;
  void record(const NeckDriveStatus& s) {
    bus.push_back(s.velocity);
    setpoint.push_back(s.setpoint_velocity);
  }
  static double largestStep(const std::vector<double>& v, size_t from) {
    double worst = 0.0;
    for (size_t i = from + 1; i < v.size(); ++i) worst = std::max(worst, std::fabs(v[i] - v[i - 1]));
    return worst;
  }
};
}  // namespace

TEST(MasterModes, VelocityToPositionWhileMovingNeitherReversesNorExceedsTheAccelerationLimit) {
  Rig r;
  r.addDrive();
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  Trace t;
  r.run(1.0, [&] { r.master()->commandVelocity(0.5, r.t_); });
  ASSERT_NEAR(r.drive()->trueVelocity(), 0.5, 0.01);
  const double goal = r.drive()->trueAngle() + 0.6;  // ahead: no reason ever to go back
  const size_t switched = 0;
  double slowest = 1e9;
  r.run(1.5, [&] {
    r.master()->commandPosition(goal, r.t_);
    t.record(r.master()->status());
    if (t.bus.size() < 30) slowest = std::min(slowest, r.drive()->trueVelocity());
  });
  const double step_limit = 8.0 * 0.01;  // acceleration_max x SYNC period
  EXPECT_GT(slowest, 0.3);               // the joint kept going forward through the switch
  EXPECT_LE(Trace::largestStep(t.setpoint, switched), step_limit + 1e-9);
  EXPECT_LE(Trace::largestStep(t.bus, switched), 1.5 * step_limit);
  EXPECT_EQ(r.master()->status().mode_display, cia402::kModeCyclicSyncPosition);
  EXPECT_NEAR(r.drive()->trueAngle(), goal, 0.005);
}

TEST(MasterModes, PositionToVelocityWhileMovingKeepsTheAccelerationLimit) {
  Rig r;
  r.addDrive();
  ASSERT_TRUE(r.bringUp());
  ASSERT_TRUE(r.enable());
  r.run(0.6, [&] { r.master()->commandPosition(2.0, r.t_); });
  ASSERT_GT(r.drive()->trueVelocity(), 1.0);
  Trace t;
  r.run(1.0, [&] {
    r.master()->commandVelocity(-0.3, r.t_);  // a reversal asked for: within the limits
    t.record(r.master()->status());
  });
  const double step_limit = 8.0 * 0.01;
  EXPECT_LE(Trace::largestStep(t.setpoint, 0), step_limit + 1e-9);
  EXPECT_LE(Trace::largestStep(t.bus, 0), 1.5 * step_limit);
  EXPECT_EQ(r.master()->status().mode_display, cia402::kModeProfileVelocity);
  EXPECT_NEAR(r.drive()->trueVelocity(), -0.3, 0.01);
}

TEST(MasterModes, ADriveWithOnlyTheCyclicModesIsDrivenInCsvAndCsp) {
  Rig r;
  r.drive_configs_[0].supported_modes = bit(cia402::kModeCyclicSyncPosition) | bit(cia402::kModeCyclicSyncVelocity);
  r.addDrive();
  ASSERT_TRUE(r.bringUp()) << r.master()->status().fault_text;
  EXPECT_EQ(r.master()->status().modes,
            "velocity commands in cyclic synchronous velocity (9), position commands in cyclic synchronous position "
            "(8) (0x6502 = 0x00000180)");
  ASSERT_TRUE(r.enable());
  r.run(1.0, [&] { r.master()->commandVelocity(0.4, r.t_); });
  EXPECT_EQ(r.master()->status().mode_display, cia402::kModeCyclicSyncVelocity);
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.4, 0.01);
  r.run(1.5, [&] { r.master()->commandPosition(-0.5, r.t_); });
  EXPECT_EQ(r.master()->status().mode_display, cia402::kModeCyclicSyncPosition);
  EXPECT_NEAR(r.drive()->trueAngle(), -0.5, 0.005);
}

TEST(MasterModes, ADriveWithOnlyCsvTakesPositionCommandsThroughTheMastersProfile) {
  Rig r;
  r.drive_configs_[0].supported_modes = bit(cia402::kModeCyclicSyncVelocity);
  r.addDrive();
  ASSERT_TRUE(r.bringUp()) << r.master()->status().fault_text;
  EXPECT_NE(r.master()->status().modes.find("position commands in cyclic synchronous velocity (9)"), std::string::npos);
  ASSERT_TRUE(r.enable());
  double fastest = 0.0;
  r.run(2.0, [&] {
    r.master()->commandPosition(1.1, r.t_);
    fastest = std::max(fastest, std::fabs(r.drive()->trueVelocity()));
  });
  EXPECT_EQ(r.master()->status().mode_display, cia402::kModeCyclicSyncVelocity);
  EXPECT_NEAR(r.drive()->trueAngle(), 1.1, 0.005);
  EXPECT_NEAR(r.drive()->trueVelocity(), 0.0, 0.01);
  EXPECT_LE(fastest, 2.0 * 1.05);
}

TEST(MasterModes, ADriveWithNoneOfTheModesIsRefusedByName) {
  Rig r;
  r.drive_configs_[0].supported_modes = bit(1);  // profile position only
  r.addDrive();
  r.run(0.8);
  const NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.phase, MasterPhase::kConfigFailed);
  EXPECT_NE(s.fault_text.find("offers none of profile velocity (3), cyclic synchronous position (8) or velocity (9): "
                              "0x6502 = 0x00000001"),
            std::string::npos)
      << s.fault_text;
}

TEST(MasterUnits, PositionUnitsThatDisagreeWithCountsPerRevolutionAreRefused) {
  Rig r;
  r.drive_configs_[0].counts_per_revolution = 4096.0;  // the drive's; the master says 409600
  r.addDrive();
  r.run(0.8);
  const NeckDriveStatus s = r.master()->status();
  EXPECT_EQ(s.phase, MasterPhase::kConfigFailed);
  EXPECT_NE(s.fault_text.find("drive node 5 counts 4096 position units per joint revolution (feed constant 0x6092 = "
                              "4096/1) but counts_per_revolution is 409600"),
            std::string::npos)
      << s.fault_text;
  EXPECT_EQ(r.drive()->nmtState(), NmtState::kPreOperational);  // never started
}

TEST(MasterUnits, AGearedDriveWhoseUnitsAgreeStarts) {
  Rig r;
  r.addDrive();
  // 4096 increments per motor revolution, 100 motor revolutions per joint revolution.
  ObjectDictionary& od = r.drive()->objects();
  od.set(0x608F, 1, 4096);
  od.set(0x6091, 1, 100);
  ASSERT_TRUE(r.bringUp()) << r.master()->status().fault_text;
  EXPECT_NE(r.master()->status().units.find("409600 position units per joint revolution (feed constant 0x6092 = "
                                            "409600/1)"),
            std::string::npos)
      << r.master()->status().units;
}

// SimDrive on its own, driven frame by frame from a raw CANopen client over the simulated bus
// in simulated time: NMT and resets, heartbeat timing, PDOs on SYNC, its supervision (SYNC
// loss, following error) and its mechanics (end stops).
#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/cia402.h>
#include <binloc_drivers/can/sdo_client.h>
#include <binloc_drivers/can/sim_can_bus.h>
#include <binloc_drivers/can/sim_drive.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "sim_bus_fixture.h"

using namespace binloc_drivers::canopen;
using binloc_drivers::can::CanBus;
using binloc_drivers::can::ReadStatus;
using binloc_drivers::can::SimCanBus;
using cia402::State;

namespace {

constexpr uint8_t kNode = 9;

class DriveBench {
 public:
  explicit DriveBench(const std::function<void(SimDriveConfig&)>& configure = nullptr)
      : path_(binloc_drivers::test::uniqueSocketPath("drive")), bus_(path_) {
    bus_.start();
    client_ = CanBus::open("sim:" + path_);
    SimDriveConfig c;
    c.bus_url = "sim:" + path_;
    c.node_id = kNode;
    c.motor.stop_min = -1.0;
    c.motor.stop_max = 1.0;
    if (configure) configure(c);
    drive_.reset(new SimDrive(c));
    sdo_.reset(new SdoClient(kNode, SdoClient::Options{0.05, 0}, [this](const can_frame& f) { return send(f); }));
    tick(0.001);
  }
  bool send(const can_frame& f) {
    const bool ok = client_->write(f);
    settle();
    return ok;
  }
  void settle() { bus_.waitIdle(client_->counters().tx + drive_->framesSent(), std::chrono::seconds(1)); }
  // Advances the drive by `seconds` in 1 ms steps, collecting what it sends.
  void tick(double seconds) {
    const double end = t_ + seconds;
    while (t_ < end - 1e-9) {
      t_ += 0.001;
      drive_->step(t_);
      settle();
      can_frame f;
      while (client_->read(&f, 0) == ReadStatus::kFrame) {
        if (!sdo_->onFrame(f, t_)) received_.push_back(Rx{t_, f});
      }
      sdo_->step(t_);
    }
  }
  void write(uint16_t index, uint8_t sub, uint32_t value, int size) {
    std::vector<uint8_t> d(static_cast<size_t>(size));
    putLe(d.data(), value, size);
    ASSERT_TRUE(sdo_->download(index, sub, d, t_));
    while (sdo_->busy()) tick(0.001);
    ASSERT_TRUE(sdo_->result().ok) << sdo_->result().error;
    sdo_->clearResult();
  }
  void sync() {
    send(makeSync());
    tick(0.001);
  }
  void nmt(NmtCommand c) {
    send(makeNmt(c, kNode));
    tick(0.001);
  }
  std::vector<can_frame> take(canid_t id) {
    std::vector<can_frame> out;
    for (const Rx& r : received_)
      if (r.frame.can_id == id) out.push_back(r.frame);
    return out;
  }
  struct Rx {
    double t;
    can_frame frame;
  };

  std::string path_;
  SimCanBus bus_;
  std::unique_ptr<CanBus> client_;
  std::unique_ptr<SimDrive> drive_;
  std::unique_ptr<SdoClient> sdo_;
  std::vector<Rx> received_;
  double t_ = 0.0;
};

}  // namespace

TEST(SimDrive, BootsAndResetsPerCia301) {
  DriveBench b;
  ASSERT_EQ(b.take(0x700 + kNode).size(), 1u);  // power-on boot-up
  EXPECT_EQ(b.take(0x700 + kNode)[0].data[0], 0x00);
  b.write(0x1017, 0, 50, 2);
  b.write(0x6065, 0, 1234, 4);
  b.received_.clear();
  b.nmt(NmtCommand::kResetCommunication);
  ASSERT_EQ(b.take(0x700 + kNode).size(), 1u);
  EXPECT_EQ(b.drive_->objects().get(0x1017, 0), 0);     // communication objects: defaults again
  EXPECT_EQ(b.drive_->objects().get(0x6065, 0), 1234);  // application objects: kept
  b.nmt(NmtCommand::kResetNode);
  EXPECT_NE(b.drive_->objects().get(0x6065, 0), 1234);  // everything back to power-on values
}

TEST(SimDrive, HeartbeatEveryPeriodWithTheNmtState) {
  DriveBench b;
  b.write(0x1017, 0, 50, 2);
  b.received_.clear();
  b.tick(1.0);
  std::vector<can_frame> hb = b.take(0x700 + kNode);
  EXPECT_NEAR(static_cast<double>(hb.size()), 20.0, 1.0);
  for (const can_frame& f : hb) EXPECT_EQ(f.data[0], 0x7F);  // pre-operational
  b.nmt(NmtCommand::kStart);
  b.received_.clear();
  b.tick(0.2);
  hb = b.take(0x700 + kNode);
  ASSERT_FALSE(hb.empty());
  EXPECT_EQ(hb.back().data[0], 0x05);
  // Intervals: exactly the period on this simulated clock.
  std::vector<double> times;
  for (const auto& r : b.received_)
    if (r.frame.can_id == 0x700 + kNode) times.push_back(r.t);
  for (size_t i = 1; i < times.size(); ++i) EXPECT_NEAR(times[i] - times[i - 1], 0.05, 0.0015);
}

TEST(SimDrive, PdosOnlyWhenOperationalAndEveryNthSync) {
  DriveBench b;
  b.sync();
  EXPECT_TRUE(b.take(0x180 + kNode).empty());  // pre-operational: no PDOs
  b.write(0x1800, 2, 2, 1);                    // TPDO1 on every 2nd SYNC
  b.nmt(NmtCommand::kStart);
  for (int i = 0; i < 6; ++i) b.sync();
  const std::vector<can_frame> t1 = b.take(0x180 + kNode);
  ASSERT_EQ(t1.size(), 3u);
  EXPECT_EQ(t1[0].can_dlc, 2);  // pre-defined mapping: statusword only
  EXPECT_EQ(cia402::decodeStatusword(static_cast<uint16_t>(getLe(t1[0].data, 2))), State::kSwitchOnDisabled);
  // Stopped: SDO is not answered either.
  b.nmt(NmtCommand::kStop);
  ASSERT_TRUE(b.sdo_->upload(0x1000, 0, b.t_));
  b.tick(0.1);
  EXPECT_FALSE(b.sdo_->result().ok);
  EXPECT_EQ(b.sdo_->result().abort_code, sdo::kAbortTimeout);
}

namespace {
// Operational, enabled, in `mode`, with SYNC every 10 ms declared in 0x1006.
void enable(DriveBench& b, int8_t mode) {
  b.write(0x1006, 0, 10000, 4);
  b.write(0x6060, 0, static_cast<uint8_t>(mode), 1);
  b.nmt(NmtCommand::kStart);
  for (uint16_t cw : {cia402::kCmdShutdown, cia402::kCmdSwitchOn, cia402::kCmdEnableOperation}) {
    b.write(0x6040, 0, cw, 2);
    b.sync();
  }
  ASSERT_EQ(b.drive_->state(), State::kOperationEnabled);
}
}  // namespace

TEST(SimDrive, LosingSyncAloneIsNoFaultAsInCia402) {
  DriveBench b;
  enable(b, cia402::kModeProfileVelocity);
  for (int i = 0; i < 10; ++i) {
    if (i > 0) b.tick(0.009);
    b.sync();
  }
  b.received_.clear();
  b.tick(0.5);  // 50 cycles of 0x1006 without SYNC
  EXPECT_EQ(b.drive_->state(), State::kOperationEnabled);
  EXPECT_TRUE(b.take(0x080 + kNode).empty());  // no EMCY
}

// The opt-in private SYNC watchdog some drives have.
TEST(SimDrive, LosingSyncFaultsWithinThreeCyclesWhenItsSyncTimeoutIsSet) {
  DriveBench b([](SimDriveConfig& c) { c.sync_timeout_cycles = 3.0; });
  enable(b, cia402::kModeProfileVelocity);
  for (int i = 0; i < 10; ++i) {
    if (i > 0) b.tick(0.009);
    b.sync();
  }
  const double last_sync = b.t_;  // the drive took the last SYNC in this millisecond
  b.received_.clear();
  while (b.drive_->state() == State::kOperationEnabled && b.t_ < last_sync + 1.0) b.tick(0.001);
  EXPECT_LE(b.t_ - last_sync, 3 * 0.010 + 0.002);
  EXPECT_GT(b.t_ - last_sync, 3 * 0.010 - 0.002);
  const std::vector<can_frame> emcy = b.take(0x080 + kNode);
  ASSERT_EQ(emcy.size(), 1u);
  EXPECT_EQ(getLe(emcy[0].data, 2), 0x8100u);
  EXPECT_TRUE(emcy[0].data[2] & 0x10);  // error register: communication
}

TEST(SimDrive, FollowingErrorIsDetectedInCsp) {
  DriveBench b;
  enable(b, cia402::kModeCyclicSyncPosition);
  b.write(0x607A, 0, static_cast<uint32_t>(std::lround(0.8 * 409600 / (2 * M_PI))), 4);  // a 0.8 rad step
  for (int i = 0; i < 20 && b.drive_->state() == State::kOperationEnabled; ++i) {
    b.sync();
    b.tick(0.009);
  }
  EXPECT_NE(b.drive_->state(), State::kOperationEnabled);
  const std::vector<can_frame> emcy = b.take(0x080 + kNode);
  ASSERT_FALSE(emcy.empty());
  EXPECT_EQ(getLe(emcy[0].data, 2), 0x8611u);
  // The fault reaction ramps down and ends in Fault.
  b.tick(0.5);
  EXPECT_EQ(b.drive_->state(), State::kFault);
  EXPECT_NEAR(b.drive_->trueVelocity(), 0.0, 1e-6);
}

TEST(SimDrive, EndStopHoldsTheJointAndSetsInternalLimit) {
  DriveBench b;
  // Software limits beyond the mechanical stop at 1 rad: the joint hits the stop itself.
  b.write(0x607D, 2, static_cast<uint32_t>(std::lround(2.0 * 409600 / (2 * M_PI))), 4);
  enable(b, cia402::kModeProfileVelocity);
  b.write(0x60FF, 0, static_cast<uint32_t>(std::lround(1.5 * 409600 / (2 * M_PI))), 4);
  for (int i = 0; i < 150; ++i) {
    b.sync();
    b.tick(0.009);
  }
  EXPECT_NEAR(b.drive_->trueAngle(), 1.0, 1e-9);
  EXPECT_EQ(b.drive_->trueVelocity(), 0.0);
  EXPECT_TRUE(b.drive_->objects().get(0x6041, 0) & cia402::kSwInternalLimit);
}

namespace {
// The master's heartbeat (node 127) every 50 ms from t_ = from until t_ = to.
void masterHeartbeats(DriveBench& b, double to) {
  while (b.t_ < to - 1e-9) {
    b.send(makeHeartbeat(127, NmtState::kOperational));
    b.tick(0.05);
  }
}
}  // namespace

TEST(SimDrive, ConsumerTimeOutAppliesTheAbortConnectionOptionWithinTheConsumerTime) {
  struct Case {
    uint16_t option;
    State after;  // once the reaction has run its course
  };
  for (const Case& k : {Case{1, State::kFault}, Case{2, State::kSwitchOnDisabled}, Case{3, State::kSwitchOnDisabled}}) {
    DriveBench b;
    b.write(0x1016, 1, (127u << 16) | 150u, 4);  // consume node 127's heartbeat, 150 ms
    b.write(0x6007, 0, k.option, 2);
    enable(b, cia402::kModeProfileVelocity);
    b.write(0x60FF, 0, static_cast<uint32_t>(std::lround(0.5 * 409600 / (2 * M_PI))), 4);
    const double start = b.t_;
    // Moving, with SYNC every 10 ms and the master's heartbeat every 50 ms: it keeps going.
    for (int i = 0; i < 60; ++i) {
      if (i % 5 == 0) b.send(makeHeartbeat(127, NmtState::kOperational));
      b.sync();
      b.tick(0.009);
    }
    ASSERT_EQ(b.drive_->state(), State::kOperationEnabled) << "option " << k.option;
    ASSERT_GT(b.drive_->trueVelocity(), 0.4);
    const double last_heartbeat = start + 0.55;  // the 12th heartbeat, at i = 55
    b.received_.clear();
    // The master dies: nothing more on the bus. Operation enabled ends within the consumer time.
    while (b.drive_->state() == State::kOperationEnabled && b.t_ < last_heartbeat + 1.0) b.tick(0.001);
    EXPECT_LE(b.t_ - last_heartbeat, 0.150 + 0.002) << "option " << k.option;
    EXPECT_GT(b.t_ - last_heartbeat, 0.150 - 0.002) << "option " << k.option;
    const std::vector<can_frame> emcy = b.take(0x080 + kNode);
    ASSERT_EQ(emcy.size(), 1u) << "option " << k.option;
    EXPECT_EQ(getLe(emcy[0].data, 2), 0x8130u);  // heartbeat error
    EXPECT_TRUE(emcy[0].data[2] & 0x10);         // error register: communication
    b.tick(0.5);
    EXPECT_EQ(b.drive_->state(), k.after) << "option " << k.option;
    EXPECT_NEAR(b.drive_->trueVelocity(), 0.0, 1e-6) << "option " << k.option;
  }
}

TEST(SimDrive, ConsumerIsArmedByTheFirstHeartbeatOnly) {
  DriveBench b;
  b.write(0x1016, 1, (127u << 16) | 150u, 4);
  enable(b, cia402::kModeProfileVelocity);
  b.tick(0.5);  // no heartbeat of node 127 yet: nothing to supervise (CiA 301)
  EXPECT_EQ(b.drive_->state(), State::kOperationEnabled);
  masterHeartbeats(b, b.t_ + 0.5);
  EXPECT_EQ(b.drive_->state(), State::kOperationEnabled);
  b.tick(0.2);
  EXPECT_NE(b.drive_->state(), State::kOperationEnabled);
}

TEST(SimDrive, ADriveWithoutAConsumerRefusesItsObjects) {
  DriveBench b([](SimDriveConfig& c) { c.heartbeat_consumer = false; });
  ASSERT_TRUE(b.sdo_->upload(0x1016, 1, b.t_));
  while (b.sdo_->busy()) b.tick(0.001);
  EXPECT_EQ(b.sdo_->result().abort_code, sdo::kAbortNoObject);
}

TEST(SimDrive, CyclicSynchronousVelocityFollowsTheTargetVelocityAtOnce) {
  DriveBench b([](SimDriveConfig& c) {
    c.supported_modes = (1u << (cia402::kModeCyclicSyncPosition - 1)) | (1u << (cia402::kModeCyclicSyncVelocity - 1));
  });
  EXPECT_EQ(b.drive_->objects().get(0x6502, 0), 0x180);
  enable(b, cia402::kModeCyclicSyncVelocity);
  b.write(0x60FF, 0, static_cast<uint32_t>(std::lround(0.4 * 409600 / (2 * M_PI))), 4);
  for (int i = 0; i < 30; ++i) {
    b.sync();
    b.tick(0.009);
  }
  EXPECT_EQ(b.drive_->objects().get(0x6061, 0), cia402::kModeCyclicSyncVelocity);
  EXPECT_NEAR(b.drive_->trueVelocity(), 0.4, 0.01);
  // Profile velocity is not offered: 0x6060 = 3 is refused.
  std::vector<uint8_t> d{static_cast<uint8_t>(cia402::kModeProfileVelocity)};
  ASSERT_TRUE(b.sdo_->download(0x6060, 0, d, b.t_));
  while (b.sdo_->busy()) b.tick(0.001);
  EXPECT_EQ(b.sdo_->result().abort_code, sdo::kAbortValueRange);
}

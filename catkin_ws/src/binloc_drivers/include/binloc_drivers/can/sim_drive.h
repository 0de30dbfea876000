// SimDrive: a simulated CANopen CiA 301 + CiA 402 servo drive on a CanBus, for tests and the
// simulated world. Object dictionary (0x1000, 0x1001, 0x1006, 0x1008, 0x1017, 0x1018, RPDO/TPDO
// 1-2 communication and mapping 0x1400/0x1401/0x1600/0x1601/0x1800/0x1801/0x1A00/0x1A01, 0x603F,
// 0x6040, 0x6041, 0x605A, 0x605C, 0x6060, 0x6061, 0x6064, 0x6065, 0x6066, 0x606C, 0x607A, 0x607D,
// 0x6083, 0x6084, 0x6085, 0x60FF, 0x6502, and 0x2000 a writable label), SDO server, NMT slave
// with boot-up, heartbeat producer, RPDOs applied and TPDOs sent on SYNC, the 402 power state
// machine, profile velocity (3), cyclic synchronous position (8) and velocity (9) on a
// MotorModel (the modes offered in 0x6502 are configurable), end stops, following-error
// supervision, position units (0x608F, 0x6091, 0x6092), heartbeat consumer (0x1016, CiA 301)
// with the abort-connection reaction (0x6007, CiA 402): a consumed heartbeat silent for its
// consumer time raises EMCY 0x8130 and applies 0x6007 in operation enabled. As CiA 402 says
// nothing of SYNC loss, SYNC supervision is off unless sync_timeout_cycles is set. Injectable
// faults, each announced by its EMCY:
//   following error  EMCY 0x8611, fault reaction (quick-stop ramp) then Fault;
//   over-current     EMCY 0x2310, torque off at once then Fault;
//   heartbeat stop   the producer falls silent (no EMCY: a node whose heartbeat died cannot be
//                    trusted to say so; detecting it is the master's job) until an NMT reset.
// ROS-free. step(now) is non-blocking; the caller may poll fd() to react to SYNC at once.
#pragma once

#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/cia402.h>
#include <binloc_drivers/can/motor_model.h>
#include <binloc_drivers/can/object_dictionary.h>
#include <binloc_drivers/can/sdo_server.h>

#include <memory>
#include <string>

namespace binloc_drivers {
namespace canopen {

struct SimDriveConfig {
  std::string bus_url = "sim:/tmp/binloc_can.sock";
  uint8_t node_id = 1;
  double counts_per_revolution = 409600.0;  // encoder increments per joint revolution
  double initial_position = 0.0;            // rad, true joint angle at power-on
  double position_gain = 30.0;              // 1/s, CSP position loop
  MotorParams motor;
  double reconnect_period_s = 0.5;  // bus lost: try again this often
  // 0x6502: the operation modes offered (bit m-1 for mode m); 6060 refuses the others.
  uint32_t supported_modes = (1u << (cia402::kModeProfileVelocity - 1)) |
                             (1u << (cia402::kModeCyclicSyncPosition - 1)) |
                             (1u << (cia402::kModeCyclicSyncVelocity - 1));
  bool heartbeat_consumer = true;  // offers 0x1016 and 0x6007 (false: a drive without them)
  // Offers node guarding (0x100C guard time, 0x100D life time factor): answers the master's
  // guard requests (RTR) and, once guarded, applies 0x6007 when none comes for their product.
  bool node_guarding = false;
  // A private SYNC watchdog some drives have (EMCY 0x8100, fault after this many 0x1006
  // cycles without SYNC while enabled); 0 = none, as CiA 402 requires none.
  double sync_timeout_cycles = 0.0;
};

class SimDrive {
 public:
  enum class Fault { kFollowingError, kOverCurrent, kHeartbeatStop };

  explicit SimDrive(const SimDriveConfig& config);
  ~SimDrive();
  // Reads every pending frame, answers it, advances the motor to `now` (seconds, monotonic).
  void step(double now);
  int fd() const;  // -1 while not connected
  void inject(Fault fault, double now);

  double trueAngle() const { return motor_.position(); }     // rad, exact (for the world)
  double trueVelocity() const { return motor_.velocity(); }  // rad/s
  int nodeId() const { return config_.node_id; }
  cia402::State state() const { return state_; }
  NmtState nmtState() const { return nmt_; }
  bool connected() const { return bus_ && bus_->state() != can::BusState::kClosed; }
  const ObjectDictionary& objects() const { return od_; }
  ObjectDictionary& objects() { return od_; }  // a service tool's direct access (tests)
  uint64_t framesSent() const { return bus_ ? bus_->counters().tx : 0; }

 private:
  void buildObjectDictionary();
  uint32_t validateWrite(const ObjectEntry& e, const std::vector<uint8_t>& data) const;
  void onFrame(const can_frame& f, double now);
  void onNmt(NmtCommand command, double now);
  void onSync(double now);
  void applyRpdo(int n, const uint8_t* data, int len);
  void sendTpdo(int n);
  void send(const can_frame& f);
  void bootUp(double now);
  void raiseFault(uint16_t emcy_code, uint8_t error_register_bits, bool torque_off, double now);
  void advance(double now);
  void updateStatusword();
  long counts(double rad) const;
  double radians(double counts) const;
  bool pdoValid(uint16_t comm_index) const;
  void superviseConsumers(double now);
  void abortConnection(double now);

  SimDriveConfig config_;
  std::unique_ptr<can::CanBus> bus_;
  double next_connect_ = 0.0;
  ObjectDictionary od_;
  SdoServer sdo_;
  MotorModel motor_;
  NmtState nmt_ = NmtState::kPreOperational;
  cia402::State state_ = cia402::State::kSwitchOnDisabled;
  double last_time_ = -1.0, next_heartbeat_ = 0.0, last_sync_ = -1.0;
  bool heartbeat_dead_ = false, torque_cut_ = false, last_fault_reset_bit_ = false;
  bool pending_rpdo_[2] = {false, false};
  uint8_t rpdo_data_[2][8] = {};
  double ramp_velocity_ = 0.0;    // rad/s, profile ramp output (pv) / stop ramps
  double last_target_ = 0.0;      // rad, previous CSP target (for feed-forward)
  double csp_feedforward_ = 0.0;  // rad/s
  double following_error_since_ = -1.0;
  bool disabling_ = false;       // disable operation: ramping down before transition 5
  bool internal_limit_ = false;  // statusword bit 11: end stop or software limit
  bool ever_connected_ = false;
  unsigned sync_count_ = 0;
  static constexpr int kConsumers = 2;               // 0x1016:1-2
  double consumer_seen_[kConsumers] = {-1.0, -1.0};  // last heartbeat of each entry's node; -1: not armed
  double last_guard_ = -1.0;                         // last guard request; -1: life guarding not armed
  bool guard_toggle_ = false;
};

}  // namespace canopen
}  // namespace binloc_drivers

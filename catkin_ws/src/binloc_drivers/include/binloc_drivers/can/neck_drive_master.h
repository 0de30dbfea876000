// NeckDriveMaster: the CANopen master of one CiA 402 drive (one joint), in the ros_control
// style. It lives on a CanopenNetwork, which owns the bus: each period the network reads the
// received frames and hands this master those of its node id, then calls step(now) = update
// (state machines) / write (RPDOs, SDO requests), then sends the one SYNC of the period.
// step() never blocks and never waits for an answer: bring-up (NMT reset, boot-up, SDO
// configuration of heartbeat, SYNC cycle, PDO mapping, ramps, limits), the 402 power state
// machine and SDO transfers are all state machines advanced once per call, so the network can
// run on a periodic real-time thread with the SYNC period as its period. In steady state
// step() allocates nothing: texts are formatted once per event and copied into the status
// only when they change.
//
// Master loss: the network produces the master's own heartbeat; the bring-up makes the drive
// consume it (0x1016, master_heartbeat_timeout_ms) and sets its reaction (0x6007,
// connection_loss_reaction), so that a drive whose master died stops by itself. A drive
// without 0x1016 is offered node guarding (0x100C/0x100D, answered by guard requests every
// heartbeat period); a drive with neither is run, and status().master_loss says it cannot
// detect a dead master. shutdownFrames() (a clean unload) disables the drive and sets it
// pre-operational.
//
// Safety: starts disabled; enable() is needed to move. Any fault (drive EMCY / fault state,
// heartbeat lost, bus lost) stops motion and is reported in status(); enable() does not clear
// a fault, recover() does (fault reset edge, or a new bring-up when the drive was lost). After
// a communication outage (bus-off, bus reconnected) a drive that was enabled is re-enabled
// (resume_after_comm_outage); when a lost heartbeat comes back (a heartbeat that is not a
// boot-up), the bring-up runs again and a drive that was enabled is enabled once more, without
// a fault reset: a drive in fault stays there until recover() (resume_after_heartbeat_loss);
// after a reboot of the drive itself (power loss, emergency stop) it is reconfigured but left
// disabled. No command for command_timeout_s (0.3 s) ramps the joint to
// a stop (the command watchdog).
// A drive absent at start-up is retried every retry_period_s with a one-line reason.
// Thread-safety: the command and request methods and status() may be called from any thread.
#pragma once

#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/canopen_frames.h>
#include <binloc_drivers/can/cia402.h>
#include <binloc_drivers/can/joint_setpoint.h>
#include <binloc_drivers/can/sdo_client.h>

#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace binloc_drivers {
namespace canopen {

class CanopenNetwork;

// One drive's settings (the bus and the SYNC period are the network's: CanopenNetworkConfig).
struct NeckDriveConfig {
  int node_id = 1;                // 1..127
  int heartbeat_period_ms = 100;  // written to the drive's 0x1017
  // The master's consumer time-out for the drive's heartbeat = factor x period: 6.5 periods trip
  // only on 6 heartbeats lost in a row, about 5e-4 false trips per hour at 5 % frame loss
  // (src/can/README.md, Heartbeat time-out); the drive stops by its own consumer much sooner.
  double heartbeat_timeout_factor = 6.5;
  SdoClient::Options sdo;
  double boot_timeout_s = 1.0;  // wait for boot-up after NMT reset communication
  double retry_period_s = 1.0;  // drive absent / configuration failed: retry this often
  double counts_per_revolution = 409600.0;
  double position_offset = 0.0;  // rad: joint = encoder angle - offset (calibration)
  bool home_at_start = false;    // homing on the current position:
  double home_position = 0.0;    //   the joint angle at bring-up is declared this
  JointLimits limits;
  double drive_limit_margin = 0.05;     // rad: the drive's own 0x607D limits lie this far out
  double following_error_window = 0.1;  // rad (0x6065)
  double command_timeout_s = 0.3;
  bool start_in_position_mode = false;      // mode until the first command: CSP (true) or PV
  bool resume_after_comm_outage = true;     // bus-off / reconnection: re-enable (fault-reset once)
                                            // a drive that was enabled before
  bool resume_after_heartbeat_loss = true;  // heartbeat back after a loss: a new bring-up, then
                                            // re-enable once a drive that was enabled (no fault reset)
  int max_fault_reset_pulses = 5;
  int master_heartbeat_timeout_ms = 150;  // the drive's consumer time for the master (0x1016)
  int connection_loss_reaction = 3;       // 0x6007: 1 fault, 2 disable voltage, 3 quick stop

  // "" if usable, else one line naming the first bad parameter (as CanNeckNodelet's parameter
  // of that name) and the remedy.
  std::string validate() const;
};

enum class MasterPhase { kBusDown, kResetting, kConfiguring, kStarting, kRunning, kHeartbeatLost, kConfigFailed };
const char* phaseName(MasterPhase p);

struct NeckDriveStatus {
  MasterPhase phase = MasterPhase::kBusDown;
  cia402::State drive_state = cia402::State::kUnknown;
  uint16_t statusword = 0;
  int8_t mode_display = 0;
  NmtState nmt = NmtState::kBootUp;
  double position = 0.0, velocity = 0.0;                    // joint, rad and rad/s (TPDO)
  double sample_time = -1.0;                                // `now` of the latest TPDO
  double setpoint_position = 0.0, setpoint_velocity = 0.0;  // last sent
  bool enable_requested = false, watchdog_stopped = true, fault = false, bus_off = false;
  std::string fault_text;       // one line; empty when no fault
  std::string last_emcy;        // latest EMCY text, "" if none
  std::string note;             // latest non-fault event (bus restarted, drive rebooted, ...)
  double heartbeat_age = -1.0;  // s since the last heartbeat, -1 before the first
  can::BusState bus_state = can::BusState::kClosed;
  can::BusCounters bus;
  std::string bus_error;
  uint64_t sdo_retries = 0, sdo_timeouts = 0, sdo_aborts = 0, bringup_attempts = 0, emcy_count = 0,
           sync_count = 0;            // SYNCs this drive took part in
  uint64_t automatic_recoveries = 0;  // re-enabled by itself after its heartbeat came back
  uint64_t tpdos_missed = 0;          // SYNCs while running with no TPDO2 before the next SYNC (lost or late)
  std::string device_name;
  std::string modes;                // the operation modes chosen from 0x6502 for each kind of command
  std::string master_loss;          // how the drive detects a dead master (or that it cannot)
  std::string units;                // the position units read from the drive and checked
  bool detects_master_loss = true;  // false: neither 0x1016 nor node guarding (master_loss says so)
};

class NeckDriveMaster {
 public:
  ~NeckDriveMaster();
  NeckDriveMaster(const NeckDriveMaster&) = delete;
  NeckDriveMaster& operator=(const NeckDriveMaster&) = delete;

  // Clamped to the joint limits; a non-finite value is ignored (the watchdog stops the joint).
  void commandVelocity(double velocity, double now);  // rad/s, profile velocity mode
  void commandPosition(double position, double now);  // rad, cyclic synchronous position
  void enable();
  void disable();
  void recover();
  NeckDriveStatus status() const;
  const NeckDriveConfig& config() const { return config_; }

 private:
  friend class CanopenNetwork;  // the only owner: masters exist on a network's bus
  using Sender = std::function<bool(const can_frame&)>;
  struct ConfigStep {
    std::string what;
    bool read;
    uint16_t index;
    uint8_t sub;
    uint32_t value;
    uint8_t size;
    bool optional;
  };
  struct Inbox {
    bool has_command = false;
    bool position_mode = false;
    double value = 0.0, time = 0.0;
    bool enable = false, disable = false, recover = false;
  };

  NeckDriveMaster(const NeckDriveConfig& config, double sync_period_s, uint8_t master_node_id, Sender send);

  // The network's calls, in this order each period: the bus events and this node's frames,
  // step(), then endCycle() once the period's SYNC went out (or did not).
  void onBusOpened(const std::string& url, double now);
  void onBusDown(const std::string& why, double now);
  void onBusOff(bool bus_off, double now);
  void onFrame(const can_frame& f, double now);
  bool step(double now);  // true if it wrote its RPDOs: it takes part in this period's SYNC
  void endCycle(bool sync_sent, const can::CanBus* bus, double now);
  // Clean shutdown: an RPDO1 with disable voltage (applied on the SYNC the network sends
  // next), then NMT enter pre-operational for this node.
  void shutdownFrames();
  void sendNmtPreOperational();

  void takeRequests(double now);
  void enterResetting(double now);
  void enterConfiguring(double now);
  void buildConfiguration();
  void advanceConfiguration(double now);
  bool checkUpload(const ConfigStep& s, uint32_t value, std::string* why);
  void onOptionalRefused(const ConfigStep& s);
  bool checkUnits(std::string* why);
  double predictedPosition(double actual) const;
  void supervise(double now);
  void control(double now);
  void writeRpdos();
  void fail(MasterPhase phase, const std::string& why);
  void publish(double now, const can::CanBus* bus);
  bool send(const can_frame& f);
  long toCounts(double joint) const;
  double toJoint(double counts) const;

  NeckDriveConfig config_;
  double sync_period_s_;
  uint8_t master_node_id_;
  Sender send_;
  SdoClient sdo_;
  JointSetpoint setpoint_;

  // Lifecycle.
  bool bus_open_ = false, bus_off_ = false, in_cycle_ = false;
  MasterPhase phase_ = MasterPhase::kBusDown;
  double next_try_ = 0.0, deadline_ = 0.0;
  std::vector<ConfigStep> steps_;
  size_t step_index_ = 0;
  uint64_t attempts_ = 0;
  std::string bus_url_, fault_text_, note_, device_name_, last_emcy_;
  bool bringup_fault_ = false;  // fault_text_ is about the bus or the bring-up
  uint64_t emcy_count_ = 0, sync_count_ = 0, tpdos_missed_ = 0;
  // From the bring-up: modes chosen from 0x6502, master-loss detection, position units.
  int8_t velocity_op_mode_ = cia402::kModeProfileVelocity, position_op_mode_ = cia402::kModeCyclicSyncPosition;
  bool consumer_ok_ = true, reaction_ok_ = true, guarding_ = false;
  double next_guard_ = 0.0;
  int guard_ms_ = 0, guard_factor_ = 0;
  uint32_t units_[6] = {};  // 0x608F:1-2, 0x6091:1-2, 0x6092:1-2 as read
  bool units_read_[6] = {};
  std::string modes_text_, master_loss_text_, units_text_;
  bool awaiting_tpdo_ = false;  // a SYNC went out while running and its TPDO2 has not come yet

  // Drive image (from TPDOs and heartbeats).
  uint16_t statusword_ = 0;
  int8_t mode_display_ = 0;
  long position_counts_ = 0, velocity_counts_ = 0;
  bool have_tpdo1_ = false, have_tpdo2_ = false;
  double sample_time_ = -1.0, last_heartbeat_ = -1.0;
  NmtState nmt_ = NmtState::kBootUp;

  // Requests and commands.
  bool enable_requested_ = false, fault_reset_requested_ = false, fault_reset_high_ = false;
  bool enabled_before_outage_ = false;
  // Heartbeat loss: whether the drive was enabled when it was lost, and an automatic recovery
  // under way (bring-up, then one enable) until the drive is enabled or found faulted.
  bool enabled_at_heartbeat_loss_ = false, heartbeat_recovery_ = false;
  uint64_t automatic_recoveries_ = 0;
  int fault_reset_pulses_ = 0;
  bool has_command_ = false, position_mode_ = false, watchdog_stopped_ = true;
  double command_value_ = 0.0, command_time_ = -1.0;
  double target_position_ = 0.0;  // rad, sent in 0x607A (the setpoint in CSP, else the prediction)
  int8_t mode_ = cia402::kModeProfileVelocity;
  uint16_t controlword_ = cia402::kCmdDisableVoltage;
  cia402::State last_state_ = cia402::State::kUnknown;

  mutable std::mutex mutex_;  // guards inbox_ and status_
  Inbox inbox_;
  NeckDriveStatus status_;
};

}  // namespace canopen
}  // namespace binloc_drivers

// CanopenNetwork: the one CAN bus of a set of CiA 402 drives and their cyclic exchange. It owns
// the CanBus (opening it, reopening it after a loss), reads each received frame once and hands
// it to the NeckDriveMaster of the node id its COB-ID names (TPDOs, EMCY, heartbeat, SDO
// responses), lets every master write its RPDOs and SDO requests, and sends ONE SYNC per
// period whatever the number of drives: a second joint adds a node, not a second socket.
// step(now) is the whole period (read / update / write), never blocking, allocation-free in
// steady state; call it every sync_period_s from one thread. It also produces the master's
// heartbeat (master_node_id, every master_heartbeat_ms), which the drives consume (0x1016) to
// stop by themselves when the master dies. ROS-free.
#pragma once

#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/neck_drive_master.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace binloc_drivers {
namespace canopen {

struct CanopenNetworkConfig {
  std::string bus_url = "sim:/tmp/binloc_can.sock";
  can::BusOptions bus_options;      // no filters given: only the drives' COB-IDs are received
  double sync_period_s = 0.01;      // the SYNC period, written to every drive's 0x1006
  double reconnect_period_s = 1.0;  // bus absent or lost: open it again this often
  int master_node_id = 127;         // the master's own node id, for its heartbeat (no drive may use it)
  // The master's heartbeat period (CiA 301 producer): 20 ms, so that the drives' 150 ms consumer
  // time trips only on 7 heartbeats lost in a row (src/can/README.md, Heartbeat time-out).
  int master_heartbeat_ms = 20;

  // "" if usable, else one line naming the first bad parameter (as CanNeckNodelet's parameter
  // of that name) and the remedy.
  std::string validate() const;
  // "" if `drive` may join this network, else why not (its node id is the master's, or its
  // master_heartbeat_timeout_ms does not exceed master_heartbeat_ms).
  std::string validateDrive(const NeckDriveConfig& drive) const;
};

class CanopenNetwork {
 public:
  explicit CanopenNetwork(const CanopenNetworkConfig& config);
  ~CanopenNetwork();

  // Adds the master of one drive, before the first step() (the bus filters are set when it
  // opens). Throws std::invalid_argument if the node id is outside 1..127 or already taken,
  // std::logic_error once the bus is open.
  NeckDriveMaster& addDrive(const NeckDriveConfig& drive);
  void step(double now);
  // Clean shutdown (the nodelet unloading): every drive disabled (RPDO1 with disable voltage
  // and a SYNC to apply it) and sent to NMT pre-operational. Call after the last step().
  void shutdown();

  size_t size() const { return masters_.size(); }
  NeckDriveMaster& drive(size_t i) { return *masters_[i]; }
  const CanopenNetworkConfig& config() const { return config_; }
  uint64_t syncCount() const { return sync_count_; }  // SYNC frames sent (this thread only)

 private:
  void open(double now);
  void readFrames(double now);
  void lost(const std::string& why, double now);
  bool send(const can_frame& f) { return bus_ && bus_->write(f); }

  CanopenNetworkConfig config_;
  std::unique_ptr<can::CanBus> bus_;
  std::vector<std::unique_ptr<NeckDriveMaster>> masters_;
  std::array<NeckDriveMaster*, 128> by_node_{};  // node id -> its master, nullptr if none
  double next_open_ = 0.0, next_heartbeat_ = 0.0;
  bool bus_off_ = false;
  uint64_t sync_count_ = 0;
};

}  // namespace canopen
}  // namespace binloc_drivers

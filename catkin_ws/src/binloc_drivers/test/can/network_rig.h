// Test rig: a CanopenNetwork with one NeckDriveMaster per node id against as many SimDrives,
// in-process over the real simulated bus (a SimCanBus on a socket path of its own). Time is
// simulated: the network steps every SYNC period, the drives every millisecond, and the rig
// waits for the bus to deliver each step's frames before the next one, so runs are
// deterministic and faster than real time.
#pragma once

#include <binloc_drivers/can/canopen_network.h>
#include <binloc_drivers/can/sim_can_bus.h>
#include <binloc_drivers/can/sim_drive.h>

#include <functional>
#include <memory>
#include <vector>

#include "sim_bus_fixture.h"

namespace binloc_drivers {
namespace test {

class NetworkRig {
 public:
  // One drive per node id, each starting at `initial_position` rad.
  NetworkRig(const std::vector<int>& node_ids, double initial_position, bool with_drives = true, bool with_bus = true)
      : path_(uniqueSocketPath("network")) {
    network_config_.bus_url = "sim:" + path_;
    for (int id : node_ids) {
      canopen::NeckDriveConfig m;
      m.node_id = id;
      master_configs_.push_back(m);
      canopen::SimDriveConfig d;
      d.bus_url = network_config_.bus_url;
      d.node_id = static_cast<uint8_t>(id);
      d.initial_position = initial_position;
      drive_configs_.push_back(d);
    }
    drives_.resize(node_ids.size());
    bus_.reset(new can::SimCanBus(path_));
    if (with_bus) bus_->start();
    makeNetwork();
    if (with_drives) {
      for (size_t i = 0; i < node_ids.size(); ++i) addDrive(i);
    }
  }
  void startBus() { bus_->start(); }
  // (Re)creates the network from network_config_ and master_configs_.
  void makeNetwork() {
    masters_.clear();
    network_.reset(new canopen::CanopenNetwork(network_config_));
    for (const canopen::NeckDriveConfig& c : master_configs_) masters_.push_back(&network_->addDrive(c));
  }
  // Powers drive i on (again: a power cycle if it was there).
  void addDrive(size_t i = 0) {
    if (drives_[i]) retired_tx_ += drives_[i]->framesSent();  // keep settle()'s count of all frames
    drives_[i].reset(new canopen::SimDrive(drive_configs_[i]));
    drives_[i]->step(t_);
  }
  canopen::NeckDriveMaster* master(size_t i = 0) const { return masters_[i]; }
  canopen::SimDrive* drive(size_t i = 0) const { return drives_[i].get(); }

  virtual ~NetworkRig() = default;
  // The network's period; a test may wrap it (to count what it allocates).
  virtual void stepNetwork() { network_->step(t_); }
  // One SYNC period: the network's cycle, then the drives for 10 ms in 1 ms steps.
  void cycle() {
    stepNetwork();
    settle();
    for (int k = 0; k < 10; ++k) {
      t_ += 0.001;
      for (const auto& d : drives_) {
        if (d) d->step(t_);
      }
      settle();
    }
  }
  void run(double seconds, const std::function<void()>& each = nullptr) {
    const double end = t_ + seconds;
    while (t_ < end - 1e-9) {
      if (each) each();
      cycle();
    }
  }
  // Runs until `done` holds (true) or `seconds` pass (false).
  bool runUntil(double seconds, const std::function<bool()>& done, const std::function<void()>& each = nullptr) {
    const double end = t_ + seconds;
    while (t_ < end - 1e-9) {
      if (done()) return true;
      if (each) each();
      cycle();
    }
    return done();
  }
  void settle() {
    uint64_t written = masters_.front()->status().bus.tx + retired_tx_;
    for (const auto& d : drives_) written += d ? d->framesSent() : 0;
    bus_->waitIdle(written, std::chrono::seconds(1));
  }
  bool enabled(size_t i = 0) const {
    const canopen::NeckDriveStatus s = masters_[i]->status();
    return s.phase == canopen::MasterPhase::kRunning && s.drive_state == canopen::cia402::State::kOperationEnabled;
  }
  bool allRunning() const {
    for (canopen::NeckDriveMaster* m : masters_) {
      if (m->status().phase != canopen::MasterPhase::kRunning) return false;
    }
    return true;
  }
  bool allEnabled() const {
    for (size_t i = 0; i < masters_.size(); ++i) {
      if (!enabled(i)) return false;
    }
    return true;
  }
  bool bringUp() {
    return runUntil(2.0, [&] { return allRunning(); });
  }
  bool enable() {
    for (canopen::NeckDriveMaster* m : masters_) m->enable();
    return runUntil(0.5, [&] { return allEnabled(); });
  }

  std::string path_;
  canopen::CanopenNetworkConfig network_config_;
  std::vector<canopen::NeckDriveConfig> master_configs_;
  std::vector<canopen::SimDriveConfig> drive_configs_;
  std::unique_ptr<can::SimCanBus> bus_;
  std::unique_ptr<canopen::CanopenNetwork> network_;
  std::vector<canopen::NeckDriveMaster*> masters_;
  std::vector<std::unique_ptr<canopen::SimDrive>> drives_;
  double t_ = 0.0;
  uint64_t retired_tx_ = 0;
};

}  // namespace test
}  // namespace binloc_drivers

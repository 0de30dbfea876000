#include <binloc_drivers/can/canopen_network.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace binloc_drivers {
namespace canopen {

std::string CanopenNetworkConfig::validate() const {
  std::string why;
  if (!can::isValidBusUrl(bus_url, &why)) return "bus_url: " + why;
  if (!(sync_period_s >= 0.001 && sync_period_s <= 0.1)) {
    return "sync_period must be in [0.001, 0.1] s (the drives' 0x1006 cycle), got " + std::to_string(sync_period_s);
  }
  if (!(reconnect_period_s > 0.0 && std::isfinite(reconnect_period_s))) {
    return "retry_period must be a finite time > 0 s (how often a lost bus is opened again), got " +
           std::to_string(reconnect_period_s);
  }
  if (master_node_id < 1 || master_node_id > 127) {
    return "master_node_id must be 1..127 (the master's own node id, for its heartbeat), got " +
           std::to_string(master_node_id);
  }
  if (master_heartbeat_ms < 1 || master_heartbeat_ms > 65535) {
    return "master_heartbeat_ms must be 1..65535 (the master's heartbeat period, consumed by the drives), got " +
           std::to_string(master_heartbeat_ms);
  }
  if (bus_options.restart_timeout_ms < 0) {
    return "restart_timeout_ms must be >= 0 (0: never reopen on bus-off, wait for the controller's restart)";
  }
  return "";
}

std::string CanopenNetworkConfig::validateDrive(const NeckDriveConfig& drive) const {
  if (drive.node_id == master_node_id) {
    return "node_id " + std::to_string(drive.node_id) +
           " is the master's own (master_node_id): give the drive or the master another";
  }
  if (drive.master_heartbeat_timeout_ms <= master_heartbeat_ms) {
    return "master_heartbeat_timeout_ms (" + std::to_string(drive.master_heartbeat_timeout_ms) +
           ") must exceed master_heartbeat_ms (" + std::to_string(master_heartbeat_ms) +
           "): the drive would time out between two of the master's heartbeats";
  }
  return "";
}

CanopenNetwork::CanopenNetwork(const CanopenNetworkConfig& config) : config_(config) {}

CanopenNetwork::~CanopenNetwork() = default;

NeckDriveMaster& CanopenNetwork::addDrive(const NeckDriveConfig& drive) {
  if (bus_) throw std::logic_error("CanopenNetwork::addDrive after the bus opened: add every drive before step()");
  if (drive.node_id < 1 || drive.node_id > 127) {
    throw std::invalid_argument("node_id must be 1..127, got " + std::to_string(drive.node_id));
  }
  const std::string why = config_.validateDrive(drive);
  if (!why.empty()) throw std::invalid_argument(why);
  if (by_node_[drive.node_id]) {
    throw std::invalid_argument("node_id " + std::to_string(drive.node_id) +
                                " is already on this bus: give every drive its own node id");
  }
  masters_.emplace_back(new NeckDriveMaster(drive, config_.sync_period_s, static_cast<uint8_t>(config_.master_node_id),
                                            [this](const can_frame& f) { return send(f); }));
  by_node_[drive.node_id] = masters_.back().get();
  return *masters_.back();
}

void CanopenNetwork::open(double now) {
  can::BusOptions options = config_.bus_options;
  if (options.filters.empty()) {
    // Receive only what our drives transmit (kernel filters on SocketCAN): EMCY, TPDO1-2, SDO
    // responses, heartbeat; standard frames only.
    for (const auto& m : masters_) {
      for (canid_t cob : {kCobEmcy, kCobTpdo1, kCobTpdo2, kCobSdoTx, kCobHeartbeat}) {
        options.filters.push_back(can::CanFilter{cob + static_cast<canid_t>(m->config().node_id),
                                                 CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG});
      }
    }
  }
  try {
    bus_ = can::CanBus::open(config_.bus_url, options);
  } catch (const can::CanBusError& e) {
    char every[48];
    std::snprintf(every, sizeof(every), "; retrying every %.2f s", config_.reconnect_period_s);
    for (const auto& m : masters_) m->onBusDown(e.what() + std::string(every), now);
    next_open_ = now + config_.reconnect_period_s;
    return;
  }
  bus_off_ = false;
  next_heartbeat_ = now;
  for (const auto& m : masters_) m->onBusOpened(config_.bus_url, now);
}

void CanopenNetwork::lost(const std::string& why, double now) {
  bus_.reset();
  bus_off_ = false;
  next_open_ = now + config_.reconnect_period_s;
  const std::string text = "CAN bus " + config_.bus_url + " lost (" + why + "); reconnecting";
  for (const auto& m : masters_) m->onBusDown(text, now);
}

void CanopenNetwork::readFrames(double now) {
  can_frame f;
  for (;;) {
    const can::ReadStatus r = bus_->read(&f, 0);
    if (r == can::ReadStatus::kTimeout) break;
    if (r == can::ReadStatus::kClosed) return lost(bus_->lastError(), now);
    if (r != can::ReadStatus::kFrame || (f.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG))) continue;
    // Every frame a drive transmits names it in the COB-ID's node bits; NMT and SYNC (node 0,
    // from another master) and other nodes' frames reach no master.
    NeckDriveMaster* m = by_node_[f.can_id & kCobNodeMask];
    if (m) m->onFrame(f, now);
  }
  const bool bus_off = bus_->state() == can::BusState::kBusOff;
  if (bus_off != bus_off_) {
    for (const auto& m : masters_) m->onBusOff(bus_off, now);
  }
  bus_off_ = bus_off;
}

void CanopenNetwork::step(double now) {
  if (!bus_ && now >= next_open_) open(now);
  if (bus_) readFrames(now);
  bool cyclic = false;
  for (const auto& m : masters_) cyclic = m->step(now) || cyclic;
  // One SYNC for all the drives, after every RPDO: they apply them on it and answer with TPDOs.
  if (bus_ && !bus_off_ && now >= next_heartbeat_) {
    send(makeHeartbeat(static_cast<uint8_t>(config_.master_node_id), NmtState::kOperational));
    next_heartbeat_ = std::max(next_heartbeat_ + config_.master_heartbeat_ms * 1e-3, now);
  }
  const bool sent = cyclic && !bus_off_ && send(makeSync());
  if (sent) ++sync_count_;
  for (const auto& m : masters_) m->endCycle(sent, bus_.get(), now);
}

void CanopenNetwork::shutdown() {
  if (!bus_ || bus_off_) return;
  for (const auto& m : masters_) m->shutdownFrames();
  send(makeSync());  // the RPDOs are synchronous: this SYNC applies the disable voltage
  for (const auto& m : masters_) m->sendNmtPreOperational();
}

}  // namespace canopen
}  // namespace binloc_drivers

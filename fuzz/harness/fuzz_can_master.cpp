// CAN frame handling in the CiA 402 master: arbitrary frames from a rogue node on the simulated
// bus (SDO replies, EMCY, PDOs, heartbeats with wrong lengths and ids, error frames) while the
// master talks to a healthy simulated drive over its CanopenNetwork. The master must keep its invariants: finite joint
// state, a one-line fault text, and no crash or hang.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "binloc_drivers/can/can_bus.h"
#include "binloc_drivers/can/canopen_network.h"
#include "binloc_drivers/can/neck_drive_master.h"
#include "binloc_drivers/can/sim_can_bus.h"
#include "binloc_drivers/can/sim_drive.h"

namespace can = binloc_drivers::can;
namespace canopen = binloc_drivers::canopen;

namespace {

struct Rig {
  Rig() : path("/tmp/binloc_fuzz_can_" + std::to_string(getpid()) + ".sock"), bus(path, 7) {
    bus.start();
    canopen::SimDriveConfig dc;
    dc.bus_url = "sim:" + path;
    drive = std::make_unique<canopen::SimDrive>(dc);
    canopen::CanopenNetworkConfig nc;
    nc.bus_url = "sim:" + path;
    network = std::make_unique<canopen::CanopenNetwork>(nc);
    master = &network->addDrive(canopen::NeckDriveConfig());
    rogue = can::CanBus::open("sim:" + path);
    master->enable();
  }
  ~Rig() { bus.stop(); }
  void advance(int steps) {
    for (int i = 0; i < steps; ++i) {
      now += 0.01;
      drive->step(now);
      network->step(now);
    }
  }
  std::string path;
  can::SimCanBus bus;
  std::unique_ptr<canopen::SimDrive> drive;
  std::unique_ptr<canopen::CanopenNetwork> network;
  canopen::NeckDriveMaster* master = nullptr;
  std::unique_ptr<can::CanBus> rogue;
  double now = 0.0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Rig rig;
  for (size_t pos = 0; pos + 1 + sizeof(can_frame) <= size; pos += 1 + sizeof(can_frame)) {
    can_frame f;
    std::memcpy(&f, data + pos + 1, sizeof f);
    rig.rogue->write(f);
    rig.advance(1 + data[pos] % 4);
    if (data[pos] == 0xff) rig.master->recover();
    if (data[pos] == 0xfe) rig.master->commandVelocity((static_cast<int>(f.data[0]) - 128) / 64.0, rig.now);
  }
  rig.advance(2);
  const canopen::NeckDriveStatus s = rig.master->status();
  if (!std::isfinite(s.position) || !std::isfinite(s.velocity) || !std::isfinite(s.setpoint_velocity)) std::abort();
  if (s.fault_text.find('\n') != std::string::npos) std::abort();
  return 0;
}

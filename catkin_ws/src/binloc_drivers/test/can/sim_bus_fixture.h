// Test helpers: a simulated bus on a socket path unique to this process and test, and clients.
#pragma once

#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/sim_can_bus.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>

namespace binloc_drivers {
namespace test {

inline std::string uniqueSocketPath(const std::string& tag) {
  static std::atomic<int> counter{0};
  return "/tmp/binloc_can_test_" + std::to_string(::getpid()) + "_" + tag + "_" + std::to_string(counter++) + ".sock";
}

inline can_frame dataFrame(canid_t id, std::initializer_list<uint8_t> bytes) {
  can_frame f{};
  f.can_id = id;
  f.can_dlc = static_cast<uint8_t>(bytes.size());
  int i = 0;
  for (uint8_t b : bytes) f.data[i++] = b;
  return f;
}

}  // namespace test
}  // namespace binloc_drivers

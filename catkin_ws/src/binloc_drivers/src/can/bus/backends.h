// The two CanBus back ends (internal to binloc_can_bus).
#pragma once

#include <binloc_drivers/can/can_bus.h>

namespace binloc_drivers {
namespace can {

std::unique_ptr<CanBus> makeSocketCanBus(const std::string& url, const std::string& iface, const BusOptions& options);
std::unique_ptr<CanBus> makeSimBus(const std::string& url, const std::string& path, const BusOptions& options);

}  // namespace can
}  // namespace binloc_drivers

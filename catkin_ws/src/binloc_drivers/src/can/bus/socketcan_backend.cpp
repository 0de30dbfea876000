// socketcan:<iface> back end: AF_CAN / CAN_RAW with kernel filters and CAN_RAW_ERR_FILTER.
// Bus-off ends only when the kernel restarts the controller (restart-ms, or `ip link set <iface>
// type can restart`) and reports CAN_ERR_RESTARTED; a new socket would not restart it.
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "backends.h"

namespace binloc_drivers {
namespace can {
namespace {

class SocketCanBus : public CanBus {
 public:
  SocketCanBus(const std::string& url, const std::string& iface, const BusOptions& options)
      : CanBus(url, iface, options), iface_(iface) {}

 protected:
  int openSocket() override {
    const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    if (fd < 0) {
      if (errno == EAFNOSUPPORT) {
        throw CanBusError(url() +
                          ": AF_CAN not supported by this kernel: load the can/can-raw "
                          "modules or use sim:/path");
      }
      throw CanBusError(url() + ": socket(PF_CAN) failed: " + std::strerror(errno));
    }
    auto fail = [&](const std::string& what) {
      const int err = errno;
      ::close(fd);
      throw CanBusError(url() + ": " + what + ": " + std::strerror(err));
    };
    const unsigned index = ::if_nametoindex(iface_.c_str());
    if (index == 0) fail("no CAN interface " + iface_ + " (ip link set " + iface_ + " up type can bitrate ...)");
    if (!options().filters.empty()) {
      std::vector<can_filter> f;
      for (const CanFilter& c : options().filters) f.push_back(can_filter{c.id, c.mask});
      if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, f.data(),
                       static_cast<socklen_t>(f.size() * sizeof(can_filter))) != 0) {
        fail("CAN_RAW_FILTER");
      }
    }
    const can_err_mask_t mask = options().error_mask;
    if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, sizeof(mask)) != 0) {
      fail("CAN_RAW_ERR_FILTER");
    }
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(index);
    if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) fail("bind");
    return fd;
  }
  bool filtersInKernel() const override { return true; }
  std::string restartCommand() const override {
    return "restart it with `ip link set " + iface_ + " type can restart`, or let the kernel do it: `ip link set " +
           iface_ + " type can restart-ms 100`";
  }

 private:
  std::string iface_;
};

}  // namespace

std::unique_ptr<CanBus> makeSocketCanBus(const std::string& url, const std::string& iface, const BusOptions& options) {
  return std::unique_ptr<CanBus>(new SocketCanBus(url, iface, options));
}

}  // namespace can
}  // namespace binloc_drivers

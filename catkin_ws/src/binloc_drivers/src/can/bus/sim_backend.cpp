// sim:<path> back end: a client of the simulated bus (SimCanBus), a Unix SOCK_SEQPACKET socket.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "backends.h"

namespace binloc_drivers {
namespace can {
namespace {

class SimBus : public CanBus {
 public:
  SimBus(const std::string& url, std::string path, const BusOptions& options)
      : CanBus(url, "simcan", options), path_(std::move(path)) {}

 protected:
  int openSocket() override {
    const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    if (fd < 0) throw CanBusError(std::string("socket(AF_UNIX) failed: ") + std::strerror(errno));
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::strncpy(addr.sun_path, path_.c_str(), sizeof(addr.sun_path) - 1);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
      const int err = errno;
      ::close(fd);
      throw CanBusError("cannot connect to the simulated CAN bus at " + path_ + ": " + std::strerror(err) +
                        " (start it: binloc_can_bus --socket " + path_ + ")");
    }
    return fd;
  }
  bool filtersInKernel() const override { return false; }
  std::string restartCommand() const override {
    return "restart it on the simulated bus at " + path_ +
           ": `restart master` (binloc_can_bus's stdin, or "
           "SimCanBusNodelet's ~command and ~inject)";
  }

 private:
  std::string path_;
};

}  // namespace

std::unique_ptr<CanBus> makeSimBus(const std::string& url, const std::string& path, const BusOptions& options) {
  return std::unique_ptr<CanBus>(new SimBus(url, path, options));
}

}  // namespace can
}  // namespace binloc_drivers

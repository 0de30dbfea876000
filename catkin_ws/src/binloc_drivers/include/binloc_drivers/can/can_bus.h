// CanBus: one CAN interface, two back ends that share everything above the socket.
//   socketcan:<iface>  Linux AF_CAN/CAN_RAW (kernel filters, CAN_RAW_ERR_FILTER, bus-off events)
//   sim:<path>         the simulated bus: a Unix SOCK_SEQPACKET socket, one struct can_frame
//                      (16 bytes) per packet (design.md section 6)
// Above the socket both back ends use the same poll()/read()/write() code, the same error-frame
// interpretation (bus state machine: active/warning/passive/bus-off), the same restart policy
// and the same candump trace. ROS-free.
#pragma once

#include <linux/can.h>
#include <linux/can/error.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace binloc_drivers {
namespace can {

class CandumpTrace;

// Raised when a bus cannot be opened; what() is one line naming the problem and the remedy.
class CanBusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CanFilter {
  canid_t id;  // received when (frame.can_id & mask) == (id & mask), as CAN_RAW_FILTER
  canid_t mask;
};

// Error classes delivered by default. The kernel delivers an error frame when ANY of its class
// bits is in the mask, and drivers flag each bus error CAN_ERR_PROT | CAN_ERR_BUSERROR (some
// ACK errors CAN_ERR_ACK alone), one frame per faulty frame: a mask without BUSERROR alone
// still lets such floods through. So only the classes that say something the counters do not:
// controller state changes, bus-off and its restart, transceiver and tx time-out problems.
constexpr can_err_mask_t kDefaultErrorMask =
    CAN_ERR_TX_TIMEOUT | CAN_ERR_CRTL | CAN_ERR_TRX | CAN_ERR_BUSOFF | CAN_ERR_RESTARTED;

struct BusOptions {
  std::vector<CanFilter> filters;  // empty: receive every data frame
  can_err_mask_t error_mask = kDefaultErrorMask;
  // After bus-off only the controller's restart (CAN_ERR_RESTARTED: the kernel's restart-ms or
  // `ip link set <iface> type can restart`; the simulated bus after its bus-off time or its
  // `restart` command) ends it: reopening the socket restarts nothing on a kernel. If no
  // restart comes within this time, lastError() names the command that restarts the
  // controller (0: never say).
  int restart_timeout_ms = 2000;
  std::string trace_path;  // candump -L log of every frame; "" = off, "-" = stderr
};

enum class BusState { kActive, kWarning, kPassive, kBusOff, kClosed };
const char* busStateName(BusState s);

enum class ReadStatus { kFrame, kErrorFrame, kTimeout, kClosed };

struct BusCounters {
  uint64_t tx = 0, rx = 0, error_frames = 0, bus_off = 0, restarts = 0, reopens = 0, tx_failed = 0, rx_filtered = 0;
};

class CanBus {
 public:
  using Clock = std::chrono::steady_clock;

  // url: "socketcan:can0" or "sim:/tmp/binloc_can.sock". Throws CanBusError (one line).
  static std::unique_ptr<CanBus> open(const std::string& url, const BusOptions& options = {});
  virtual ~CanBus();
  CanBus(const CanBus&) = delete;
  CanBus& operator=(const CanBus&) = delete;

  // Non-blocking send of one frame. false when bus-off, closed or the socket refuses (full
  // queue, peer gone); the reason is in lastError(). A failed write never blocks the caller.
  bool write(const can_frame& frame);
  // Waits at most timeout_ms (0: do not wait) for one frame. Error frames (CAN_ERR_FLAG) update
  // state() and are returned as kErrorFrame when their class is in the error mask.
  ReadStatus read(can_frame* frame, int timeout_ms);
  // Closes and reopens the socket (after a disconnect, or when the restart policy gives up on
  // the controller). false (reason in lastError()) if it cannot be reopened yet.
  bool reopen();

  BusState state() const { return state_; }
  const BusCounters& counters() const { return counters_; }
  const std::string& lastError() const { return last_error_; }
  const std::string& url() const { return url_; }
  int fd() const { return fd_; }  // for the caller's own poll() across several sources

 protected:
  CanBus(std::string url, std::string iface, BusOptions options);
  // Back end: create and configure the socket; returns its fd or throws CanBusError.
  virtual int openSocket() = 0;
  // Whether the back end applies filters and the error mask in the kernel; if not (the
  // simulated bus) the shared code applies them in user space with identical semantics.
  virtual bool filtersInKernel() const = 0;
  // What the operator does to restart a bus-off controller that does not restart by itself.
  virtual std::string restartCommand() const = 0;
  void init();  // called by the factory once the derived object exists
  const BusOptions& options() const { return options_; }

 private:
  bool accept(const can_frame& frame) const;
  void onErrorFrame(const can_frame& frame);
  void remindRestart();
  void closeSocket(const std::string& why);

  std::string url_;
  BusOptions options_;
  std::unique_ptr<CandumpTrace> trace_;
  int fd_ = -1;
  BusState state_ = BusState::kClosed;
  Clock::time_point bus_off_since_{};
  bool restart_reminded_ = false;  // lastError() already names the restart command
  BusCounters counters_;
  std::string last_error_;
};

// True if the URL names a supported back end (for parameter validation before opening).
bool isValidBusUrl(const std::string& url, std::string* why = nullptr);

}  // namespace can
}  // namespace binloc_drivers

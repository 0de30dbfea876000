// The part of CanBus shared by both back ends: poll-based read, non-blocking write, error-frame
// state machine, user-space filters for back ends without kernel filters, restart policy, trace.
#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/candump_trace.h>
#include <binloc_drivers/can/error_frames.h>
#include <linux/can/error.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "backends.h"

namespace binloc_drivers {
namespace can {

const char* busStateName(BusState s) {
  switch (s) {
    case BusState::kActive:
      return "error-active";
    case BusState::kWarning:
      return "error-warning";
    case BusState::kPassive:
      return "error-passive";
    case BusState::kBusOff:
      return "bus-off";
    case BusState::kClosed:
      return "closed";
  }
  return "?";
}

bool isValidBusUrl(const std::string& url, std::string* why) {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (url.rfind("socketcan:", 0) == 0) {
    const std::string iface = url.substr(10);
    if (iface.empty() || iface.size() >= 16) return fail("bad interface name in '" + url + "'");
    return true;
  }
  if (url.rfind("sim:", 0) == 0) {
    const std::string path = url.substr(4);
    if (path.empty()) return fail("empty socket path in '" + url + "'");
    if (path.size() >= 108) return fail("socket path longer than 107 bytes in '" + url + "'");
    return true;
  }
  return fail("unknown CAN bus URL '" + url + "': use socketcan:<iface> or sim:<socket path>");
}

std::unique_ptr<CanBus> CanBus::open(const std::string& url, const BusOptions& options) {
  std::string why;
  if (!isValidBusUrl(url, &why)) throw CanBusError(why);
  std::unique_ptr<CanBus> bus = url.rfind("socketcan:", 0) == 0 ? makeSocketCanBus(url, url.substr(10), options)
                                                                : makeSimBus(url, url.substr(4), options);
  bus->init();
  return bus;
}

CanBus::CanBus(std::string url, std::string iface, BusOptions options)
    : url_(std::move(url)), options_(std::move(options)) {
  if (!options_.trace_path.empty()) trace_.reset(new CandumpTrace(options_.trace_path, iface));
}

CanBus::~CanBus() {
  if (fd_ >= 0) ::close(fd_);
}

void CanBus::init() {
  fd_ = openSocket();
  state_ = BusState::kActive;
}

bool CanBus::reopen() {
  closeSocket(last_error_);
  try {
    fd_ = openSocket();
  } catch (const CanBusError& e) {
    last_error_ = e.what();
    return false;
  }
  ++counters_.reopens;
  state_ = BusState::kActive;
  return true;
}

void CanBus::closeSocket(const std::string& why) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  state_ = BusState::kClosed;
  last_error_ = why;
}

void CanBus::remindRestart() {
  if (state_ != BusState::kBusOff || restart_reminded_ || options_.restart_timeout_ms <= 0) return;
  if (Clock::now() - bus_off_since_ < std::chrono::milliseconds(options_.restart_timeout_ms)) return;
  // Still off: say so, and how to restart it (the state stays bus-off until CAN_ERR_RESTARTED).
  last_error_ = "bus-off for more than " + std::to_string(options_.restart_timeout_ms) +
                " ms and the controller has not restarted: " + restartCommand();
  restart_reminded_ = true;
}

bool CanBus::accept(const can_frame& frame) const {
  if (options_.filters.empty()) return true;
  for (const CanFilter& f : options_.filters) {
    if ((frame.can_id & f.mask) == (f.id & f.mask)) return true;
  }
  return false;
}

void CanBus::onErrorFrame(const can_frame& frame) {
  ++counters_.error_frames;
  last_error_ = describeErrorFrame(frame);
  const canid_t cls = frame.can_id & CAN_ERR_MASK;
  if (cls & CAN_ERR_BUSOFF) {
    if (state_ != BusState::kBusOff) {
      ++counters_.bus_off;
      bus_off_since_ = Clock::now();
      restart_reminded_ = false;
    }
    state_ = BusState::kBusOff;
    return;
  }
  if (cls & CAN_ERR_RESTARTED) {
    ++counters_.restarts;
    state_ = BusState::kActive;
    return;
  }
  if ((cls & CAN_ERR_CRTL) && state_ != BusState::kBusOff) {
    const uint8_t c = frame.data[1];
    if (c & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) {
      state_ = BusState::kPassive;
    } else if (c & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) {
      state_ = BusState::kWarning;
    } else if (c & CAN_ERR_CRTL_ACTIVE) {
      state_ = BusState::kActive;
    }
  }
}

bool CanBus::write(const can_frame& frame) {
  remindRestart();
  if (fd_ < 0) {
    ++counters_.tx_failed;
    return false;  // last_error_ says why it closed
  }
  if (state_ == BusState::kBusOff) {
    ++counters_.tx_failed;
    if (!restart_reminded_) last_error_ = "bus-off: not sending until the controller restarts";
    return false;
  }
  const ssize_t n = ::send(fd_, &frame, sizeof(frame), MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n != static_cast<ssize_t>(sizeof(frame))) {
    ++counters_.tx_failed;
    const int err = n < 0 ? errno : EMSGSIZE;
    if (err == EAGAIN || err == EWOULDBLOCK || err == ENOBUFS) {
      last_error_ = "transmit queue full (frame dropped)";
    } else {
      closeSocket(std::string("write failed: ") + std::strerror(err));
    }
    return false;
  }
  ++counters_.tx;
  if (trace_) trace_->log(frame);
  return true;
}

ReadStatus CanBus::read(can_frame* frame_out, int timeout_ms) {
  can_frame& frame = *frame_out;
  remindRestart();
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    if (fd_ < 0) return ReadStatus::kClosed;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    pollfd p{fd_, POLLIN, 0};
    const int rc = ::poll(&p, 1, left.count() > 0 ? static_cast<int>(left.count()) : 0);
    if (rc < 0) {
      if (errno == EINTR) continue;
      closeSocket(std::string("poll failed: ") + std::strerror(errno));
      return ReadStatus::kClosed;
    }
    if (rc == 0) return ReadStatus::kTimeout;
    const ssize_t n = ::recv(fd_, &frame, sizeof(frame), MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      closeSocket(n == 0 ? "connection closed by the bus" : std::string("read failed: ") + std::strerror(errno));
      return ReadStatus::kClosed;
    }
    if (n < 0) continue;
    if (n != static_cast<ssize_t>(sizeof(frame))) {
      last_error_ = "ignored a packet of " + std::to_string(n) + " bytes (expected 16)";
      continue;
    }
    if (trace_) trace_->log(frame);
    if (frame.can_id & CAN_ERR_FLAG) {
      if (!filtersInKernel() && !(frame.can_id & options_.error_mask & CAN_ERR_MASK)) continue;
      onErrorFrame(frame);
      return ReadStatus::kErrorFrame;
    }
    if (!filtersInKernel() && !accept(frame)) {
      ++counters_.rx_filtered;
      continue;
    }
    ++counters_.rx;
    return ReadStatus::kFrame;
  }
}

}  // namespace can
}  // namespace binloc_drivers

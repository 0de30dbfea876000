#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/error_frames.h>
#include <binloc_drivers/can/sim_can_bus.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/stat.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <future>
#include <sstream>

namespace binloc_drivers {
namespace can {
namespace {

sockaddr_un unixAddress(const std::string& path) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, path.c_str(), sizeof(addr.sun_path) - 1);
  return addr;
}

// CANopen COB-IDs that only the node with that id transmits (EMCY, TPDO1-4, SDO response,
// heartbeat/boot-up); used to name connections by node id.
int transmitterNodeId(const can_frame& f) {
  if (f.can_id & (CAN_EFF_FLAG | CAN_ERR_FLAG | CAN_RTR_FLAG)) return -1;
  const canid_t fc = f.can_id & 0x780, node = f.can_id & 0x7F;
  if (node == 0) return -1;
  switch (fc) {
    case 0x080:
    case 0x180:
    case 0x280:
    case 0x380:
    case 0x480:
    case 0x580:
    case 0x700:
      return static_cast<int>(node);
    default:
      return -1;
  }
}

}  // namespace

SimCanBus::SimCanBus(std::string path, uint32_t seed) : path_(std::move(path)), rng_(seed) {}

SimCanBus::~SimCanBus() { stop(); }

void SimCanBus::start() {
  if (running_) return;
  if (path_.empty() || path_.size() >= sizeof(sockaddr_un::sun_path)) {
    throw CanBusError("simulated CAN bus: socket path '" + path_ + "' is empty or too long");
  }
  listen_fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (listen_fd_ < 0) throw CanBusError(std::string("socket(AF_UNIX): ") + std::strerror(errno));
  sockaddr_un addr = unixAddress(path_);
  int rc = ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
  if (rc != 0 && errno == EADDRINUSE) {
    // A socket file exists: refuse if a bus answers on it, otherwise it is stale.
    const int probe = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    const bool live = ::connect(probe, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
    ::close(probe);
    if (live) {
      ::close(listen_fd_);
      listen_fd_ = -1;
      throw CanBusError("another simulated CAN bus is already serving " + path_);
    }
    ::unlink(path_.c_str());
    rc = ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
  }
  // Whoever may connect may drive the neck: owner only (connecting needs write permission on
  // the socket file). Before listen(), so nobody connects while the mode is still the umask's.
  if (rc == 0) rc = ::chmod(path_.c_str(), 0600);
  if (rc != 0 || ::listen(listen_fd_, 16) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw CanBusError("simulated CAN bus: cannot listen on " + path_ + ": " + why);
  }
  wake_fd_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  running_ = true;
  thread_ = std::thread(&SimCanBus::loop, this);
}

void SimCanBus::stop() {
  if (!running_) return;
  runOnBusThread([this] { running_ = false; });
  thread_.join();
  for (Client& c : clients_) ::close(c.fd);
  clients_.clear();
  delayed_.clear();
  ::close(listen_fd_);
  ::close(wake_fd_);
  listen_fd_ = wake_fd_ = -1;
  ::unlink(path_.c_str());
}

void SimCanBus::runOnBusThread(const std::function<void()>& task) {
  if (!running_ || std::this_thread::get_id() == thread_.get_id()) {
    task();
    return;
  }
  auto done = std::make_shared<std::promise<void>>();
  std::future<void> finished = done->get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back([task, done] {
      task();
      done->set_value();
    });
  }
  const uint64_t one = 1;
  if (::write(wake_fd_, &one, sizeof(one)) < 0) { /* counter saturated: the loop is awake anyway */
  }
  finished.wait();
}

void SimCanBus::loop() {
  std::vector<pollfd> fds;
  while (running_) {
    fds.clear();
    fds.push_back({listen_fd_, POLLIN, 0});
    fds.push_back({wake_fd_, POLLIN, 0});
    for (const Client& c : clients_) fds.push_back({c.fd, POLLIN, 0});
    // Sleep until the next delayed frame or bus-off restart is due.
    int timeout_ms = -1;
    Clock::time_point next = Clock::time_point::max();
    if (!delayed_.empty()) next = delayed_.front().due;
    for (const Client& c : clients_)
      if (c.bus_off) next = std::min(next, c.bus_off_until);
    if (next != Clock::time_point::max()) {
      const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()).count();
      timeout_ms = static_cast<int>(std::max<int64_t>(0, ms + 1));
    }
    if (::poll(fds.data(), fds.size(), timeout_ms) < 0 && errno != EINTR) break;

    if (fds[1].revents & POLLIN) {
      uint64_t n;
      if (::read(wake_fd_, &n, sizeof(n)) < 0) { /* spurious wake-up */
      }
      std::vector<std::function<void()>> tasks;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        tasks.swap(tasks_);
      }
      for (auto& t : tasks) t();
    }
    // Client fds in fds[2..] are in the same order as clients_ before any change this round.
    const size_t polled = fds.size() - 2;
    std::vector<int> hung;
    for (size_t i = 0; i < polled && i < clients_.size(); ++i) {
      if (clients_[i].fd != fds[i + 2].fd) continue;  // removed by a task this round
      if (fds[i + 2].revents & POLLIN)
        receiveFrom(clients_[i]);
      else if (fds[i + 2].revents & (POLLHUP | POLLERR))
        hung.push_back(clients_[i].fd);
    }
    for (int fd : hung) {
      for (size_t i = 0; i < clients_.size(); ++i)
        if (clients_[i].fd == fd) closeClient(i);
    }
    if (fds[0].revents & POLLIN) acceptClients();
    serviceTimers(Clock::now());
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stats_.clients = static_cast<int>(clients_.size());
      delayed_count_ = delayed_.size();
    }
    idle_cv_.notify_all();
  }
}

void SimCanBus::acceptClients() {
  for (;;) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) return;
    clients_.push_back(Client{fd});
  }
}

void SimCanBus::receiveFrom(Client& c) {
  // Drain what this client has queued, a bounded batch per round so one chatty node cannot
  // starve the others (they are served in turn, like arbitration would).
  const int from = c.fd;
  for (int k = 0; k < 64; ++k) {
    can_frame f;
    const ssize_t n = ::recv(from, &f, sizeof(f), MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
      for (size_t i = 0; i < clients_.size(); ++i)
        if (clients_[i].fd == from) closeClient(i);
      return;
    }
    if (n < 0) return;
    if (n != static_cast<ssize_t>(sizeof(f))) continue;  // not a can_frame: ignored
    handleFrame(from, f);
    // Counted once handled, so that waitIdle() never sees a frame received but not delivered.
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.received;
    delayed_count_ = delayed_.size();
  }
}

void SimCanBus::handleFrame(int from, const can_frame& f) {
  Client* sender = nullptr;
  for (Client& x : clients_)
    if (x.fd == from) sender = &x;
  if (!sender) return;
  // The node that sends NMT commands or SYNC is the master, whatever its own heartbeat's id.
  const bool from_master =
      !(f.can_id & (CAN_EFF_FLAG | CAN_ERR_FLAG | CAN_RTR_FLAG)) && (f.can_id == 0x000 || f.can_id == 0x080);
  if (from_master) sender->master = true;
  const int id = transmitterNodeId(f);
  if (id > 0 && !sender->master) sender->node_id = id;
  if (sender->master) sender->node_id = -1;
  if (sender->bus_off) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.cut_by_bus_off;
    return;
  }
  if (drop_rate_ > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < drop_rate_) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.dropped;
    return;
  }
  if (delay_.count() > 0 || !delayed_.empty()) {
    // Keep bus order even if the delay was just shortened.
    Clock::time_point due = Clock::now() + delay_;
    if (!delayed_.empty()) due = std::max(due, delayed_.back().due);
    delayed_.push_back(Delayed{due, from, f});
  } else {
    deliver(from, f);
  }
}

void SimCanBus::deliver(int from_fd, const can_frame& frame) {
  for (Client& c : clients_) {
    if (c.fd == from_fd || c.bus_off) continue;
    sendTo(c, frame);
  }
}

void SimCanBus::sendTo(Client& c, const can_frame& frame) {
  const ssize_t n = ::send(c.fd, &frame, sizeof(frame), MSG_DONTWAIT | MSG_NOSIGNAL);
  std::lock_guard<std::mutex> lock(mutex_);
  if (n == static_cast<ssize_t>(sizeof(frame))) {
    ++stats_.delivered;
  } else {
    ++stats_.overruns;  // the receiver does not read fast enough: its controller overruns
  }
}

void SimCanBus::closeClient(size_t i) {
  ::close(clients_[i].fd);
  clients_.erase(clients_.begin() + static_cast<long>(i));
}

void SimCanBus::serviceTimers(Clock::time_point now) {
  while (!delayed_.empty() && delayed_.front().due <= now) {
    const Delayed d = delayed_.front();
    delayed_.pop_front();
    deliver(d.from_fd, d.frame);
  }
  for (Client& c : clients_) {
    if (c.bus_off && c.bus_off_until <= now) {
      c.bus_off = false;
      can_frame restarted;
      makeErrorFrame("restarted", &restarted);
      sendTo(c, restarted);
    }
  }
}

bool SimCanBus::validTarget(const std::string& t) {
  if (t == "all" || t == "master") return true;
  char* end = nullptr;
  const long id = std::strtol(t.c_str(), &end, 10);
  return !t.empty() && *end == '\0' && id >= 1 && id <= 127;
}

bool SimCanBus::matches(const Client& c, const std::string& t) const {
  if (t == "all") return true;
  if (t == "master") return c.node_id < 0;
  return c.node_id == std::atoi(t.c_str());
}

int SimCanBus::forTargets(const std::string& target, const std::function<void(Client&)>& action) {
  int n = 0;
  runOnBusThread([&] {
    for (Client& c : clients_) {
      if (matches(c, target)) {
        action(c);
        ++n;
      }
    }
  });
  return n;
}

void SimCanBus::setDropRate(double p) {
  runOnBusThread([this, p] { drop_rate_ = std::min(1.0, std::max(0.0, p)); });
}

void SimCanBus::setDelay(std::chrono::milliseconds d) {
  runOnBusThread([this, d] { delay_ = std::max(std::chrono::milliseconds(0), d); });
}

int SimCanBus::injectErrorFrame(const std::string& target, const can_frame& error) {
  return forTargets(target, [&](Client& c) {
    if (!c.bus_off) sendTo(c, error);
  });
}

int SimCanBus::busOff(const std::string& target, std::chrono::milliseconds duration) {
  return forTargets(target, [&](Client& c) {
    if (!c.bus_off) {
      can_frame f;
      makeErrorFrame("busoff", &f);
      sendTo(c, f);
    }
    c.bus_off = true;
    // 0: a controller without restart-ms, off until restart() (ip link set ... restart).
    c.bus_off_until = duration.count() > 0 ? Clock::now() + duration : Clock::time_point::max();
  });
}

int SimCanBus::restart(const std::string& target) {
  return forTargets(target, [&](Client& c) {
    if (!c.bus_off) return;
    c.bus_off = false;
    can_frame f;
    makeErrorFrame("restarted", &f);
    sendTo(c, f);
  });
}

int SimCanBus::disconnect(const std::string& target) {
  int n = 0;
  runOnBusThread([&] {
    for (size_t i = clients_.size(); i-- > 0;) {
      if (matches(clients_[i], target)) {
        closeClient(i);
        ++n;
      }
    }
  });
  return n;
}

SimCanBus::Stats SimCanBus::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

bool SimCanBus::waitIdle(uint64_t frames, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return idle_cv_.wait_for(lock, timeout, [&] { return stats_.received >= frames && delayed_count_ == 0; });
}

bool SimCanBus::execute(const std::string& command, std::string* reply) {
  std::istringstream in(command);
  std::string verb, a, b;
  in >> verb >> a >> b;
  auto fail = [&](const std::string& m) {
    *reply = m;
    return false;
  };
  auto number = [](const std::string& s, double* v) {
    char* end = nullptr;
    *v = std::strtod(s.c_str(), &end);
    return !s.empty() && *end == '\0';
  };
  const std::string target = (verb == "disconnect") ? a : (b.empty() ? "all" : b);
  if (!target.empty() && !validTarget(target)) {
    return fail("bad target '" + target + "': use all, master or a node id 1..127");
  }
  double v = 0.0;
  if (verb == "drop") {
    if (!number(a, &v) || v < 0.0 || v > 1.0) return fail("drop RATE: RATE in [0, 1]");
    setDropRate(v);
    *reply = "drop rate " + a;
  } else if (verb == "delay") {
    if (!number(a, &v) || v < 0.0) return fail("delay MS: MS >= 0");
    setDelay(std::chrono::milliseconds(static_cast<int>(v)));
    *reply = "delay " + a + " ms";
  } else if (verb == "clear") {
    setDropRate(0.0);
    setDelay(std::chrono::milliseconds(0));
    *reply = "drop and delay cleared";
  } else if (verb == "error") {
    can_frame f;
    if (!makeErrorFrame(a, &f)) {
      return fail("error CLASS: warning passive active busoff restarted ack protocol tx-timeout");
    }
    *reply = "error frame '" + a + "' to " + std::to_string(injectErrorFrame(target, f)) + " node(s)";
  } else if (verb == "busoff") {
    if (!number(a, &v) || v < 0.0) return fail("busoff MS [TARGET]: MS >= 0 (0: until `restart`)");
    const int n = busOff(target, std::chrono::milliseconds(static_cast<int>(v)));
    *reply = (v > 0.0 ? "bus-off for " + a + " ms" : std::string("bus-off until restart")) + " on " +
             std::to_string(n) + " node(s)";
  } else if (verb == "restart") {
    *reply = "restart to " + std::to_string(restart(a.empty() ? "all" : a)) + " node(s)";
  } else if (verb == "disconnect") {
    if (a.empty()) return fail("disconnect TARGET");
    *reply = "disconnected " + std::to_string(disconnect(a)) + " node(s)";
  } else if (verb == "status") {
    const Stats s = stats();
    std::ostringstream o;
    o << "clients " << s.clients << " received " << s.received << " delivered " << s.delivered << " dropped "
      << s.dropped << " cut_by_bus_off " << s.cut_by_bus_off << " overruns " << s.overruns;
    *reply = o.str();
  } else {
    return fail("unknown command '" + verb + "': drop delay clear error busoff restart disconnect status");
  }
  return true;
}

}  // namespace can
}  // namespace binloc_drivers

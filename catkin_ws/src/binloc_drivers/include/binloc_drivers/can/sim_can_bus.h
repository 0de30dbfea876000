// SimCanBus: the simulated CAN bus server (design.md section 6). A Unix-domain SOCK_SEQPACKET
// socket at a path; every packet is one struct can_frame (16 bytes). Each frame a node writes
// is delivered to every OTHER connected node, in the order the bus received them. Faults can be
// injected while it runs: random drop (seeded, reproducible), a fixed delay, error frames,
// bus-off of a node for a time (error frame CAN_ERR_BUSOFF, its traffic cut both ways, then
// CAN_ERR_RESTARTED, as a controller with restart-ms does) or until an explicit restart (as a
// kernel controller without restart-ms), and disconnecting a node. Error frames are those the
// kernel's drivers send (a bus error is CAN_ERR_PROT | CAN_ERR_BUSERROR).
// Nodes are addressed by the CANopen node id they transmit with (learned from their heartbeat,
// EMCY, TPDO and SDO-response COB-IDs), "master" (nodes that sent NMT or SYNC, or never sent a
// frame naming a node id) or "all".
// ROS-free; runs its own thread.
#pragma once

#include <linux/can.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace binloc_drivers {
namespace can {

class SimCanBus {
 public:
  using Clock = std::chrono::steady_clock;
  struct Stats {
    uint64_t received = 0, delivered = 0, dropped = 0, cut_by_bus_off = 0, overruns = 0;
    int clients = 0;
  };

  explicit SimCanBus(std::string path, uint32_t seed = 1);
  ~SimCanBus();
  SimCanBus(const SimCanBus&) = delete;
  SimCanBus& operator=(const SimCanBus&) = delete;

  // Binds the socket (replacing a stale one; refusing if another bus serves the path) and
  // starts the bus thread. Throws CanBusError with a one-line reason.
  void start();
  void stop();  // closes every connection and removes the socket file
  const std::string& path() const { return path_; }

  // Fault injection; thread-safe, takes effect in order with the traffic.
  void setDropRate(double probability);  // [0, 1]
  void setDelay(std::chrono::milliseconds delay);
  // Each returns how many connected nodes matched the target.
  int injectErrorFrame(const std::string& target, const can_frame& error);
  // Bus-off for `duration`, then CAN_ERR_RESTARTED (a controller with restart-ms); a duration
  // of 0 keeps it off until restart(), like a kernel controller without restart-ms.
  int busOff(const std::string& target, std::chrono::milliseconds duration);
  int restart(const std::string& target);  // `ip link set ... type can restart`
  int disconnect(const std::string& target);

  // Text commands, shared by the CLI (stdin) and the ROS nodelet's service:
  //   drop RATE | delay MS | clear | error CLASS [TARGET] | busoff MS [TARGET] (0: until restart) |
  //   restart [TARGET] | disconnect TARGET | status
  // CLASS: warning passive active busoff restarted ack protocol tx-timeout.
  // TARGET: all (default) | master | <CANopen node id>.
  // Returns true and a one-line result, or false and a one-line reason.
  bool execute(const std::string& command, std::string* reply);

  Stats stats() const;
  // Test helper: waits until the bus has received at least `frames` frames in total and its
  // delay queue is empty, i.e. everything written so far has been delivered or dropped.
  bool waitIdle(uint64_t frames, std::chrono::milliseconds timeout) const;

 private:
  struct Client {
    int fd;
    int node_id = -1;     // learned CANopen node id, -1 = none seen or the master
    bool master = false;  // sent NMT or SYNC
    bool bus_off = false;
    Clock::time_point bus_off_until{};
  };
  struct Delayed {
    Clock::time_point due;
    int from_fd;
    can_frame frame;
  };

  void loop();
  void runOnBusThread(const std::function<void()>& task);
  void acceptClients();
  void receiveFrom(Client& c);
  void handleFrame(int from_fd, const can_frame& frame);
  void deliver(int from_fd, const can_frame& frame);
  void sendTo(Client& c, const can_frame& frame);
  void closeClient(size_t i);
  void serviceTimers(Clock::time_point now);
  bool matches(const Client& c, const std::string& target) const;
  static bool validTarget(const std::string& target);
  int forTargets(const std::string& target, const std::function<void(Client&)>& action);

  std::string path_;
  int listen_fd_ = -1, wake_fd_ = -1;
  std::thread thread_;
  std::atomic<bool> running_{false};  // read by callers of runOnBusThread()

  // Bus-thread state.
  std::vector<Client> clients_;
  std::deque<Delayed> delayed_;
  std::mt19937 rng_;
  double drop_rate_ = 0.0;
  std::chrono::milliseconds delay_{0};

  mutable std::mutex mutex_;  // guards tasks_, stats_ and the idle condition
  mutable std::condition_variable idle_cv_;
  std::vector<std::function<void()>> tasks_;
  Stats stats_;
  size_t delayed_count_ = 0;  // mirror of delayed_.size() for waitIdle()
};

}  // namespace can
}  // namespace binloc_drivers

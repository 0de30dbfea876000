// CanNeckNodelet: the ROS shell of a CanopenNetwork, one CAN bus serving the CiA 402 drives of
// the head's joints (binloc_drivers/CanNeckNodelet), one NeckDriveMaster per joint.
// Subscribes  neck/command     binloc_msgs/NeckCommand: name[i] is commanded with mode[i]
//                              (VELOCITY: velocity[i] rad/s, POSITION: position[i] rad); a
//                              message naming an unknown joint or with arrays of unequal length
//                              is refused whole (a throttled error says why); a second
//                              publisher while one commands the neck is refused and reported
//                              (ERROR diagnostics naming both caller ids)
// Publishes   joint_states     sensor_msgs/JointState (every joint, stamped with its TPDO's arrival)
//             tf               per joint parent_frame -> child_frame, a rotation by the joint
//                              angle about its axis (default: neck_link -> head, yaw)
//             /diagnostics     per joint ("<joint>: CAN neck drive"): drive state, bus state and
//                              errors, heartbeat age, SDO retries, TPDOs missed, ...
// Services    ~enable ~disable ~recover (std_srvs/Trigger, for every joint; each answers once
//             every drive got there, or with the reason it did not within `service_timeout`)
// Parameters (private; can_neck_params.h): the bus: bus_url (sim:/tmp/binloc_can.sock |
//   socketcan:can0), sync_period (0.01 s), retry_period (1.0 s), trace ("" | candump log path
//   | "-"), error_mask (CAN_ERR_* classes delivered, default: controller, bus-off, restarted,
//   transceiver, tx time-out), restart_timeout_ms (2000: bus-off without restart -> the bus
//   error names the restart command), master_node_id (127) and master_heartbeat_ms (20): the
//   master's own heartbeat; the joints: ~joints, a list
//   of {name, node_id, drive parameters, parent_frame, child_frame, axis}; without it one joint
//   `joint_name` (neck_joint) at node_id (1). Drive parameters, at the top level for every
//   joint or per joint: heartbeat_period_ms (100), sdo_timeout (0.05 s), sdo_retries (3),
//   boot_timeout (1.0 s), retry_period, counts_per_revolution (409600), position_offset (0 rad),
//   home_at_start (false), home_position (0 rad), position_min/max (-2.6/2.6 rad), velocity_max
//   (2.0 rad/s), acceleration_max (8.0 rad/s^2), following_error_window (0.1 rad),
//   command_timeout (0.3 s), mode (velocity | position: the drive mode until the first command),
//   master_heartbeat_timeout_ms (150: the drive's consumer time, 0x1016), connection_loss_reaction
//   (3: quick stop; 1 fault, 2 disable voltage; 0x6007), resume_after_heartbeat_loss (true: a
//   lost heartbeat that comes back brings the drive up again and re-enables it once if it was
//   enabled and is not in fault; false: it waits for ~recover).
// Unloading the nodelet (or a clean shutdown of its manager) disables every drive and sends
// it NMT pre-operational; a killed manager is detected by the drives' heartbeat consumers.
//   realtime_priority (0 = normal scheduling; >0 = SCHED_FIFO, warns and continues if refused),
//   service_timeout (3 s), parent_frame, child_frame (the first joint's tf).
// The network runs on the real-time toolkit's periodic executive (binloc/rt), woken at absolute
// SYNC deadlines, with the component's deadline-miss and jitter accounts (on /diagnostics); ROS
// publishing runs on a ROS timer from status snapshots, never in the SYNC loop.
#include <binloc_drivers/can/canopen_network.h>
#include <binloc_msgs/NeckCommand.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/TransformStamped.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <unordered_map>
#include <vector>

#include "binloc/rt/clock.h"
#include "binloc/rt/latest_value.h"
#include "binloc/rt/periodic_executive.h"
#include "can_neck_params.h"

namespace binloc_drivers {

using canopen::MasterPhase;
using canopen::NeckDriveMaster;
using canopen::NeckDriveStatus;
namespace cia402 = canopen::cia402;
using binloc::rt::monotonicNowS;

class CanNeckNodelet : public nodelet::Nodelet {
 public:
  ~CanNeckNodelet() override {
    if (sync_) sync_->stop();
    if (network_) network_->shutdown();  // after the SYNC loop: disable and pre-operational
  }

 private:
  struct Joint {
    CanNeckJoint params;
    NeckDriveMaster* master = nullptr;
    double last_sample = -1.0;          // TPDO time of the last joint_states entry
    std::string last_fault, last_note;  // the texts last logged
  };

  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    XmlRpc::XmlRpcValue params;
    ros::param::get(pnh.getNamespace(), params);  // the whole private namespace; none: defaults
    CanNeckParams p;
    const std::string why = parseCanNeckParams(params, &p);
    if (!why.empty()) return refuse(why);
    rt_priority_ = p.realtime_priority;
    service_timeout_ = p.service_timeout;
    command_timeout_ = p.joints.front().drive.command_timeout_s;
    network_.reset(new canopen::CanopenNetwork(p.network));
    std::string ids;
    for (const CanNeckJoint& j : p.joints) {
      joints_.emplace_back();
      joints_.back().params = j;
      joints_.back().master = &network_->addDrive(j.drive);
      by_name_[j.name] = &joints_.back();
      ids += (ids.empty() ? "" : ", ") + std::to_string(j.drive.node_id);
      known_ += (known_.empty() ? "" : ", ") + j.name;
    }
    const double sync_period = p.network.sync_period_s;
    joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    command_sub_ = nh.subscribe("neck/command", 10, &CanNeckNodelet::onCommand, this);
    tf_.reset(new tf2_ros::TransformBroadcaster());
    updater_.reset(new diagnostic_updater::Updater(nh, pnh));
    updater_->setHardwareID("canopen node " + ids + " on " + p.network.bus_url);
    for (Joint& j : joints_) {
      updater_->add(j.params.name + ": CAN neck drive",
                    [this, &j](diagnostic_updater::DiagnosticStatusWrapper& d) { diagnose(j, d); });
    }
    enable_srv_ = pnh.advertiseService("enable", &CanNeckNodelet::onEnable, this);
    disable_srv_ = pnh.advertiseService("disable", &CanNeckNodelet::onDisable, this);
    recover_srv_ = pnh.advertiseService("recover", &CanNeckNodelet::onRecover, this);
    publish_timer_ = nh.createWallTimer(ros::WallDuration(sync_period), &CanNeckNodelet::onPublish, this);
    startSync(sync_period);
    NODELET_INFO("CanNeckNodelet: joints %s (drive nodes %s) on %s, SYNC every %.1f ms; starts disabled (call ~enable)",
                 known_.c_str(), ids.c_str(), p.network.bus_url.c_str(), sync_period * 1e3);
  }

  void refuse(const std::string& why) { NODELET_FATAL("CanNeckNodelet: %s; not starting", why.c_str()); }

  // The SYNC loop: one task per SYNC period; after each run its accounts are handed to the
  // diagnostics (a lock-free latest value: the loop never waits for ROS).
  void startSync(double period) {
    sync_.reset(new binloc::rt::PeriodicExecutive(std::llround(period * 1e9)));
    sync_->addTask("SYNC", 1, [this](std::int64_t) { network_->step(monotonicNowS()); });
    sync_->setCycleHook([this](std::int64_t) {
      sync_stats_.back() = sync_->stats()[0];
      sync_stats_.publish();
    });
    binloc::rt::RealtimeOptions rt;
    rt.fifo_priority = rt_priority_;
    rt.lock_memory = false;  // process-wide: the component's lock_memory decides it for the manager
    sync_->start(rt, [this](const binloc::rt::RealtimeStatus& status) {
      sync_fifo_ = status.fifo;
      if (!status.warnings.empty()) NODELET_WARN("CanNeckNodelet: SYNC thread: %s", status.warnings.c_str());
    });
  }

  // Two writers on neck/command are a configuration error on a robot (ROS 1 cannot stop a second
  // one): the node commanding the neck keeps it while its commands are fresh (command_timeout);
  // another node's commands meanwhile are refused and reported, naming both (connection header
  // `callerid`). Once the first is quiet for command_timeout, the other takes over.
  bool takeCommander(const std::string& caller, double now) {
    std::lock_guard<std::mutex> lock(commander_mutex_);
    if (commander_.empty() || caller == commander_ || now - commander_time_ > command_timeout_) {
      commander_ = caller;
      commander_time_ = now;
      return true;
    }
    intruder_ = caller;
    intruder_time_ = now;
    NODELET_ERROR_THROTTLE(1.0,
                           "CanNeckNodelet: refusing neck/command from %s: %s is commanding the neck (two "
                           "publishers on neck/command; stop one of them)",
                           caller.c_str(), commander_.c_str());
    return false;
  }

  // All or nothing: a message that cannot be obeyed entirely moves no joint.
  void onCommand(const ros::MessageEvent<binloc_msgs::NeckCommand const>& event) {
    const double now = monotonicNowS();
    if (!takeCommander(event.getPublisherName(), now)) return;
    const binloc_msgs::NeckCommand::ConstPtr msg = event.getConstMessage();
    const size_t n = msg->name.size();
    if (msg->mode.size() != n || msg->velocity.size() != n || msg->position.size() != n) {
      return refuseCommand("name, mode, velocity and position must have one entry per joint, got " + std::to_string(n) +
                           ", " + std::to_string(msg->mode.size()) + ", " + std::to_string(msg->velocity.size()) +
                           " and " + std::to_string(msg->position.size()));
    }
    for (size_t i = 0; i < n; ++i) {
      const std::string& name = msg->name[i];
      if (!by_name_.count(name)) return refuseCommand("unknown joint '" + name + "' (this driver has: " + known_ + ")");
      const uint8_t mode = msg->mode[i];
      if (mode != binloc_msgs::NeckCommand::POSITION && mode != binloc_msgs::NeckCommand::VELOCITY) {
        return refuseCommand("joint '" + name + "': unknown mode " + std::to_string(mode) +
                             " (VELOCITY=0, POSITION=1)");
      }
      const bool position = mode == binloc_msgs::NeckCommand::POSITION;
      if (!std::isfinite(position ? msg->position[i] : msg->velocity[i])) {
        return refuseCommand("joint '" + name + "': " + (position ? "position" : "velocity") + " is not finite");
      }
    }
    for (size_t i = 0; i < n; ++i) {
      NeckDriveMaster* m = by_name_.at(msg->name[i])->master;
      if (msg->mode[i] == binloc_msgs::NeckCommand::POSITION) {
        m->commandPosition(msg->position[i], now);
      } else {
        m->commandVelocity(msg->velocity[i], now);
      }
    }
  }

  void refuseCommand(const std::string& why) {
    NODELET_ERROR_THROTTLE(1.0, "CanNeckNodelet: refusing neck/command: %s", why.c_str());
  }

  void onPublish(const ros::WallTimerEvent&) {
    sensor_msgs::JointState js;
    double newest = -1.0;
    for (Joint& j : joints_) {
      const NeckDriveStatus s = j.master->status();
      const char* name = j.params.name.c_str();
      if (s.fault_text != j.last_fault) {
        if (!s.fault_text.empty()) NODELET_ERROR("CanNeckNodelet: %s: %s", name, s.fault_text.c_str());
        j.last_fault = s.fault_text;
      }
      if (s.note != j.last_note) {
        if (!s.note.empty()) NODELET_WARN("CanNeckNodelet: %s: %s", name, s.note.c_str());
        j.last_note = s.note;
      }
      if (s.sample_time < 0.0 || s.sample_time == j.last_sample) continue;
      j.last_sample = s.sample_time;
      newest = std::max(newest, s.sample_time);
      js.name.push_back(j.params.name);
      js.position.push_back(s.position);
      js.velocity.push_back(s.velocity);
      if (j.params.child_frame.empty()) continue;
      geometry_msgs::TransformStamped t;
      t.header.stamp = stampOf(s.sample_time);
      t.header.frame_id = j.params.parent_frame;
      t.child_frame_id = j.params.child_frame;
      const double half = 0.5 * s.position;
      t.transform.rotation.x = j.params.axis[0] * std::sin(half);
      t.transform.rotation.y = j.params.axis[1] * std::sin(half);
      t.transform.rotation.z = j.params.axis[2] * std::sin(half);
      t.transform.rotation.w = std::cos(half);
      tf_->sendTransform(t);
    }
    if (!js.name.empty()) {
      // The drives answer one SYNC: stamped with the latest TPDO's arrival, not this timer's.
      js.header.stamp = stampOf(newest);
      joint_pub_.publish(js);
    }
    updater_->update();
  }

  static ros::Time stampOf(double sample_time) {
    return ros::Time::now() - ros::Duration(std::max(0.0, monotonicNowS() - sample_time));
  }

  void diagnose(const Joint& j, diagnostic_updater::DiagnosticStatusWrapper& d) {
    const NeckDriveStatus s = j.master->status();
    using diagnostic_msgs::DiagnosticStatus;
    const bool enabled = s.drive_state == cia402::State::kOperationEnabled;
    std::string commander, intruder;
    {
      std::lock_guard<std::mutex> lock(commander_mutex_);
      commander = commander_;
      // Reported while the refused one keeps publishing, and for a while after.
      if (!intruder_.empty() && monotonicNowS() - intruder_time_ < kIntruderReportS) intruder = intruder_;
    }
    if (!intruder.empty()) {
      d.summary(DiagnosticStatus::ERROR, "two publishers on neck/command: " + commander + " commands the neck, " +
                                             intruder + "'s commands are refused (stop one of them)");
    } else if (s.fault) {
      d.summary(DiagnosticStatus::ERROR, s.fault_text.empty() ? cia402::stateName(s.drive_state) : s.fault_text);
    } else if (s.phase == MasterPhase::kRunning && !s.detects_master_loss) {
      d.summary(DiagnosticStatus::WARN, s.master_loss);
    } else if (s.phase != MasterPhase::kRunning) {
      d.summary(DiagnosticStatus::WARN, std::string("bring-up: ") + canopen::phaseName(s.phase));
    } else if (!enabled) {
      d.summary(DiagnosticStatus::WARN, std::string("drive ") + cia402::stateName(s.drive_state) + " (call ~enable)");
    } else {
      d.summary(DiagnosticStatus::OK,
                s.watchdog_stopped ? "enabled, holding (no recent command)" : "enabled, following commands");
    }
    char sw[8];
    std::snprintf(sw, sizeof(sw), "0x%04X", s.statusword);
    d.add("phase", canopen::phaseName(s.phase));
    d.add("drive state", cia402::stateName(s.drive_state));
    d.add("statusword", sw);
    d.add("mode of operation", static_cast<int>(s.mode_display));
    d.add("NMT state", canopen::nmtStateName(s.nmt));
    d.add("position (rad)", s.position);
    d.add("velocity (rad/s)", s.velocity);
    d.add("setpoint position (rad)", s.setpoint_position);
    d.add("command watchdog stopped", s.watchdog_stopped);
    d.add("heartbeat age (s)", s.heartbeat_age);
    d.add("bus state", can::busStateName(s.bus_state));
    d.add("bus last error", s.bus_error);
    d.add("bus error frames", s.bus.error_frames);
    d.add("bus-off count", s.bus.bus_off);
    d.add("bus restarts", s.bus.restarts);
    d.add("bus tx failed", s.bus.tx_failed);
    d.add("frames tx", s.bus.tx);
    d.add("frames rx", s.bus.rx);
    d.add("SYNC sent", s.sync_count);
    d.add("TPDOs missed", s.tpdos_missed);
    d.add("SDO retries", s.sdo_retries);
    d.add("SDO timeouts", s.sdo_timeouts);
    d.add("SDO aborts", s.sdo_aborts);
    d.add("bring-up attempts", s.bringup_attempts);
    d.add("EMCY count", s.emcy_count);
    d.add("automatic recoveries", s.automatic_recoveries);
    d.add("last EMCY", s.last_emcy);
    d.add("device name", s.device_name);
    d.add("operation modes", s.modes);
    d.add("master loss", s.master_loss);
    d.add("position units", s.units);
    d.add("last event", s.note);
    d.add("commanded by", commander);
    d.add("refused publisher", intruder);
    sync_stats_.fetch();  // the one SYNC loop of every joint
    const binloc::rt::TaskStats& sync = sync_stats_.front();
    d.add("SYNC loop runs", sync.cycles);
    d.add("SYNC loop deadline misses", sync.deadline_misses);
    d.add("SYNC loop jitter last (ms)", sync.jitter_last_ns * 1e-6);
    d.add("SYNC loop jitter max (ms)", sync.jitter_max_ns * 1e-6);
    d.add("SYNC loop compute max (ms)", sync.compute_max_ns * 1e-6);
    d.add("SYNC loop SCHED_FIFO", sync_fifo_.load());
  }

  // Asks every joint's master, then waits (in the service thread, never in the SYNC loop) until
  // every one is `reached` or the time-out.
  bool forAll(void (NeckDriveMaster::*request)(), const std::function<bool(const NeckDriveStatus&)>& reached,
              std::string* message) {
    for (Joint& j : joints_) (j.master->*request)();
    const double end = monotonicNowS() + service_timeout_;  // a wall-clock step neither cuts nor stretches it
    for (;;) {
      bool all = true;
      for (const Joint& j : joints_) all = all && reached(j.master->status());
      if (all || monotonicNowS() >= end) break;
      ros::WallDuration(0.01).sleep();
    }
    bool ok = true;
    message->clear();
    for (const Joint& j : joints_) {
      const NeckDriveStatus s = j.master->status();
      const bool there = reached(s);
      ok = ok && there;
      std::string line = std::string("drive ") + cia402::stateName(s.drive_state);
      if (!there) {
        char within[48];
        std::snprintf(within, sizeof(within), "not reached within %.1f s: phase ", service_timeout_);
        line = within + std::string(canopen::phaseName(s.phase)) + ", drive " + cia402::stateName(s.drive_state) +
               (s.fault_text.empty() ? "" : ", " + s.fault_text);
      }
      *message += (message->empty() ? "" : "; ") + (joints_.size() > 1 ? j.params.name + ": " : "") + line;
    }
    return ok;
  }

  static bool operationEnabled(const NeckDriveStatus& s) {
    return s.phase == MasterPhase::kRunning && s.drive_state == cia402::State::kOperationEnabled;
  }

  bool onEnable(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    res.success = forAll(&NeckDriveMaster::enable, operationEnabled, &res.message);
    return true;
  }

  bool onDisable(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    res.success = forAll(
        &NeckDriveMaster::disable,
        [](const NeckDriveStatus& s) {
          return s.drive_state != cia402::State::kOperationEnabled && s.drive_state != cia402::State::kQuickStopActive;
        },
        &res.message);
    return true;
  }

  bool onRecover(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    res.success = forAll(&NeckDriveMaster::recover, operationEnabled, &res.message);
    return true;
  }

  std::unique_ptr<canopen::CanopenNetwork> network_;
  std::deque<Joint> joints_;  // a deque: the name index and the diagnostics keep pointers to them
  std::unordered_map<std::string, const Joint*> by_name_;
  std::string known_;  // the joints' names, for the command's refusals
  std::unique_ptr<binloc::rt::PeriodicExecutive> sync_;
  binloc::rt::LatestValue<binloc::rt::TaskStats> sync_stats_;  // SYNC thread -> diagnostics
  std::atomic<bool> sync_fifo_{false};
  int rt_priority_ = 0;
  double service_timeout_ = 3.0;
  static constexpr double kIntruderReportS = 2.0;
  double command_timeout_ = 0.3;      // the first joint's: how long a commander keeps the neck
  std::mutex commander_mutex_;        // the command and diagnostics callbacks may run in parallel
  std::string commander_, intruder_;  // callerids
  double commander_time_ = 0.0, intruder_time_ = 0.0;
  ros::Publisher joint_pub_;
  ros::Subscriber command_sub_;
  ros::ServiceServer enable_srv_, disable_srv_, recover_srv_;
  ros::WallTimer publish_timer_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::CanNeckNodelet, nodelet::Nodelet)

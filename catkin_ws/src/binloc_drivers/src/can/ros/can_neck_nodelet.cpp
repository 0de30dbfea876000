// CanNeckNodelet: the ROS shell of NeckDriveMaster (binloc_drivers/CanNeckNodelet).
// Subscribes  neck/command     binloc_msgs/NeckCommand (VELOCITY: rad/s, POSITION: rad)
// Publishes   joint_states     sensor_msgs/JointState (joint `joint_name`, default neck_joint)
//             tf               `parent_frame` (neck_link) -> `child_frame` (head), yaw = joint angle
//             /diagnostics     drive state, bus state and errors, heartbeat age, SDO retries, TPDOs missed, ...
// Services    ~enable ~disable ~recover (std_srvs/Trigger; each answers once the drive got there,
//             or with the reason it did not within `service_timeout`)
// Parameters (private): bus_url (sim:/tmp/binloc_can.sock | socketcan:can0), node_id (1),
//   sync_period (0.01 s), heartbeat_period_ms (100), sdo_timeout (0.05 s), sdo_retries (3),
//   boot_timeout (1.0 s), retry_period (1.0 s), counts_per_revolution (409600), position_offset
//   (0 rad), home_at_start (false), home_position (0 rad), position_min/max (-2.6/2.6 rad),
//   velocity_max (2.0 rad/s), acceleration_max (8.0 rad/s^2), following_error_window (0.1 rad),
//   command_timeout (0.3 s), mode (velocity | position: the drive mode until the first command),
//   trace ("" | candump log path | "-"), error_mask (CAN_ERR_* classes delivered, default all
//   but CAN_ERR_BUSERROR), restart_timeout_ms (2000: bus-off without restart -> reopen),
//   realtime_priority (0 = normal
//   scheduling; >0 = SCHED_FIFO, warns and continues if refused), service_timeout (3 s),
//   joint_name, parent_frame, child_frame.
// The master runs on the real-time toolkit's periodic executive (binloc/rt), woken at absolute
// SYNC deadlines, with the component's deadline-miss and jitter accounts (on /diagnostics); ROS
// publishing runs on a ROS timer from status snapshots, never in the SYNC loop.
#include <binloc_drivers/can/neck_drive_master.h>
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
#include <functional>
#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "binloc/rt/clock.h"
#include "binloc/rt/latest_value.h"
#include "binloc/rt/periodic_executive.h"

namespace binloc_drivers {

using canopen::MasterPhase;
using canopen::NeckDriveMaster;
using canopen::NeckDriveStatus;
namespace cia402 = canopen::cia402;
using binloc::rt::monotonicNowS;

class CanNeckNodelet : public nodelet::Nodelet {
 public:
  ~CanNeckNodelet() override {
    if (sync_) sync_->stop();  // before the master it steps goes
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    canopen::NeckDriveConfig c;
    int node_id = 1, sdo_retries = 3, heartbeat_ms = 100;
    pnh.param<std::string>("bus_url", c.bus_url, c.bus_url);
    pnh.param("node_id", node_id, node_id);
    pnh.param("sync_period", c.sync_period_s, c.sync_period_s);
    pnh.param("heartbeat_period_ms", heartbeat_ms, heartbeat_ms);
    pnh.param("sdo_timeout", c.sdo.timeout_s, c.sdo.timeout_s);
    pnh.param("sdo_retries", sdo_retries, sdo_retries);
    pnh.param("boot_timeout", c.boot_timeout_s, c.boot_timeout_s);
    pnh.param("retry_period", c.retry_period_s, c.retry_period_s);
    pnh.param("counts_per_revolution", c.counts_per_revolution, c.counts_per_revolution);
    pnh.param("position_offset", c.position_offset, c.position_offset);
    pnh.param("home_at_start", c.home_at_start, c.home_at_start);
    pnh.param("home_position", c.home_position, c.home_position);
    pnh.param("position_min", c.limits.position_min, c.limits.position_min);
    pnh.param("position_max", c.limits.position_max, c.limits.position_max);
    pnh.param("velocity_max", c.limits.velocity_max, c.limits.velocity_max);
    pnh.param("acceleration_max", c.limits.acceleration_max, c.limits.acceleration_max);
    pnh.param("following_error_window", c.following_error_window, c.following_error_window);
    pnh.param("command_timeout", c.command_timeout_s, c.command_timeout_s);
    pnh.param<std::string>("trace", c.bus_options.trace_path, "");
    int error_mask = static_cast<int>(c.bus_options.error_mask);
    pnh.param("error_mask", error_mask, error_mask);
    c.bus_options.error_mask = static_cast<can_err_mask_t>(error_mask) & CAN_ERR_MASK;
    pnh.param("restart_timeout_ms", c.bus_options.restart_timeout_ms, c.bus_options.restart_timeout_ms);
    std::string mode;
    pnh.param<std::string>("mode", mode, "velocity");
    pnh.param("realtime_priority", rt_priority_, 0);
    pnh.param("service_timeout", service_timeout_, 3.0);
    pnh.param<std::string>("joint_name", joint_name_, "neck_joint");
    pnh.param<std::string>("parent_frame", parent_frame_, "neck_link");
    pnh.param<std::string>("child_frame", child_frame_, "head");

    std::string why;
    if (!can::isValidBusUrl(c.bus_url, &why)) return refuse(why);
    if (node_id < 1 || node_id > 127) return refuse("node_id must be 1..127, got " + std::to_string(node_id));
    if (!(c.sync_period_s >= 0.001 && c.sync_period_s <= 0.1)) return refuse("sync_period must be in [0.001, 0.1] s");
    if (heartbeat_ms < 0 || heartbeat_ms > 65535) return refuse("heartbeat_period_ms must be 0..65535");
    if (!(c.limits.position_min < c.limits.position_max) || c.limits.velocity_max <= 0 ||
        c.limits.acceleration_max <= 0) {
      return refuse("need position_min < position_max, velocity_max > 0, acceleration_max > 0");
    }
    if (c.counts_per_revolution <= 0 || c.command_timeout_s <= 0 || sdo_retries < 0 || c.sdo.timeout_s <= 0) {
      return refuse("counts_per_revolution, command_timeout and sdo_timeout must be > 0, sdo_retries >= 0");
    }
    if (mode != "velocity" && mode != "position") return refuse("mode must be velocity or position, got " + mode);
    c.start_in_position_mode = mode == "position";
    c.node_id = static_cast<uint8_t>(node_id);
    c.sdo.max_retries = sdo_retries;
    c.heartbeat_period_ms = heartbeat_ms;
    master_.reset(new NeckDriveMaster(c));

    joint_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    command_sub_ = nh.subscribe("neck/command", 10, &CanNeckNodelet::onCommand, this);
    tf_.reset(new tf2_ros::TransformBroadcaster());
    updater_.reset(new diagnostic_updater::Updater(nh, pnh));
    updater_->setHardwareID("canopen node " + std::to_string(node_id) + " on " + c.bus_url);
    updater_->add("CAN neck drive", this, &CanNeckNodelet::diagnose);
    enable_srv_ = pnh.advertiseService("enable", &CanNeckNodelet::onEnable, this);
    disable_srv_ = pnh.advertiseService("disable", &CanNeckNodelet::onDisable, this);
    recover_srv_ = pnh.advertiseService("recover", &CanNeckNodelet::onRecover, this);
    publish_timer_ = nh.createWallTimer(ros::WallDuration(c.sync_period_s), &CanNeckNodelet::onPublish, this);
    startSync(c.sync_period_s);
    NODELET_INFO("CanNeckNodelet: drive node %d on %s, SYNC every %.1f ms; starts disabled (call ~enable)",
                 node_id, c.bus_url.c_str(), c.sync_period_s * 1e3);
  }

  void refuse(const std::string& why) { NODELET_FATAL("CanNeckNodelet: %s; not starting", why.c_str()); }

  // The SYNC loop: one task per SYNC period; after each run its accounts are handed to the
  // diagnostics (a lock-free latest value: the loop never waits for ROS).
  void startSync(double period) {
    sync_.reset(new binloc::rt::PeriodicExecutive(std::llround(period * 1e9)));
    sync_->addTask("SYNC", 1, [this](std::int64_t) { master_->step(monotonicNowS()); });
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

  void onCommand(const binloc_msgs::NeckCommand::ConstPtr& msg) {
    const double now = monotonicNowS();
    if (msg->mode == binloc_msgs::NeckCommand::POSITION) {
      if (!std::isfinite(msg->position)) return warnBadCommand("position is not finite");
      master_->commandPosition(msg->position, now);
    } else if (msg->mode == binloc_msgs::NeckCommand::VELOCITY) {
      if (!std::isfinite(msg->velocity)) return warnBadCommand("velocity is not finite");
      master_->commandVelocity(msg->velocity, now);
    } else {
      warnBadCommand("unknown mode " + std::to_string(msg->mode) + " (VELOCITY=0, POSITION=1)");
    }
  }

  void warnBadCommand(const std::string& why) {
    NODELET_WARN_THROTTLE(1.0, "CanNeckNodelet: ignoring neck command: %s", why.c_str());
  }

  void onPublish(const ros::WallTimerEvent&) {
    const NeckDriveStatus s = master_->status();
    if (s.fault_text != last_fault_) {
      if (!s.fault_text.empty()) NODELET_ERROR("CanNeckNodelet: %s", s.fault_text.c_str());
      last_fault_ = s.fault_text;
    }
    if (s.note != last_note_) {
      if (!s.note.empty()) NODELET_WARN("CanNeckNodelet: %s", s.note.c_str());
      last_note_ = s.note;
    }
    if (s.sample_time >= 0.0 && s.sample_time != last_sample_) {
      last_sample_ = s.sample_time;
      // Stamp with the time the TPDO arrived, not the time of this timer.
      const ros::Time stamp = ros::Time::now() - ros::Duration(std::max(0.0, monotonicNowS() - s.sample_time));
      sensor_msgs::JointState js;
      js.header.stamp = stamp;
      js.name.push_back(joint_name_);
      js.position.push_back(s.position);
      js.velocity.push_back(s.velocity);
      joint_pub_.publish(js);
      geometry_msgs::TransformStamped t;
      t.header.stamp = stamp;
      t.header.frame_id = parent_frame_;
      t.child_frame_id = child_frame_;
      t.transform.rotation.z = std::sin(0.5 * s.position);
      t.transform.rotation.w = std::cos(0.5 * s.position);
      tf_->sendTransform(t);
    }
    updater_->update();
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& d) {
    const NeckDriveStatus s = master_->status();
    using diagnostic_msgs::DiagnosticStatus;
    const bool enabled = s.drive_state == cia402::State::kOperationEnabled;
    if (s.fault) {
      d.summary(DiagnosticStatus::ERROR, s.fault_text.empty() ? cia402::stateName(s.drive_state) : s.fault_text);
    } else if (s.phase != MasterPhase::kRunning) {
      d.summary(DiagnosticStatus::WARN, std::string("bring-up: ") + canopen::phaseName(s.phase));
    } else if (!enabled) {
      d.summary(DiagnosticStatus::WARN, std::string("drive ") + cia402::stateName(s.drive_state) + " (call ~enable)");
    } else {
      d.summary(DiagnosticStatus::OK, s.watchdog_stopped ? "enabled, holding (no recent command)" : "enabled, following commands");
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
    d.add("last EMCY", s.last_emcy);
    d.add("device name", s.device_name);
    d.add("last event", s.note);
    sync_stats_.fetch();
    const binloc::rt::TaskStats& sync = sync_stats_.front();
    d.add("SYNC loop runs", sync.cycles);
    d.add("SYNC loop deadline misses", sync.deadline_misses);
    d.add("SYNC loop jitter last (ms)", sync.jitter_last_ns * 1e-6);
    d.add("SYNC loop jitter max (ms)", sync.jitter_max_ns * 1e-6);
    d.add("SYNC loop compute max (ms)", sync.compute_max_ns * 1e-6);
    d.add("SYNC loop SCHED_FIFO", sync_fifo_.load());
  }

  // Waits (in the service thread, never in the SYNC loop) until `reached` or the time-out.
  bool awaitState(const std::function<bool(const NeckDriveStatus&)>& reached, std::string* message) {
    const double end = monotonicNowS() + service_timeout_;  // a wall-clock step neither cuts nor stretches it
    NeckDriveStatus s;
    while (monotonicNowS() < end) {
      s = master_->status();
      if (reached(s)) {
        *message = std::string("drive ") + cia402::stateName(s.drive_state);
        return true;
      }
      ros::WallDuration(0.01).sleep();
    }
    char within[48];
    std::snprintf(within, sizeof(within), "not reached within %.1f s: phase ", service_timeout_);
    *message = within + std::string(canopen::phaseName(s.phase)) + ", drive " + cia402::stateName(s.drive_state) +
               (s.fault_text.empty() ? "" : ", " + s.fault_text);
    return false;
  }

  static bool operationEnabled(const NeckDriveStatus& s) {
    return s.phase == MasterPhase::kRunning && s.drive_state == cia402::State::kOperationEnabled;
  }

  bool onEnable(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    master_->enable();
    res.success = awaitState(operationEnabled, &res.message);
    return true;
  }

  bool onDisable(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    master_->disable();
    res.success = awaitState([](const NeckDriveStatus& s) {
      return s.drive_state != cia402::State::kOperationEnabled && s.drive_state != cia402::State::kQuickStopActive;
    }, &res.message);
    return true;
  }

  bool onRecover(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    master_->recover();
    res.success = awaitState(operationEnabled, &res.message);
    return true;
  }

  std::unique_ptr<NeckDriveMaster> master_;
  std::unique_ptr<binloc::rt::PeriodicExecutive> sync_;
  binloc::rt::LatestValue<binloc::rt::TaskStats> sync_stats_;  // SYNC thread -> diagnostics
  std::atomic<bool> sync_fifo_{false};
  int rt_priority_ = 0;
  double service_timeout_ = 3.0, last_sample_ = -1.0;
  std::string joint_name_, parent_frame_, child_frame_, last_fault_, last_note_;
  ros::Publisher joint_pub_;
  ros::Subscriber command_sub_;
  ros::ServiceServer enable_srv_, disable_srv_, recover_srv_;
  ros::WallTimer publish_timer_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::CanNeckNodelet, nodelet::Nodelet)

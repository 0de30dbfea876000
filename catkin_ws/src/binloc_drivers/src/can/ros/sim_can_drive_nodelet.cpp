// SimCanDriveNodelet: simulated CiA 402 drives (SimDrive), one per node id, on one simulated
// bus inside a nodelet manager (binloc_drivers/SimCanDriveNodelet). They stand in for the
// head's motors in the simulated world and publish the true joint angles there.
// Publishes   truth_topic (/sim/neck_truth) sensor_msgs/JointState: the exact angle and rate of
//             every simulated joint (in the order of node_ids), at truth_rate Hz.
// Services    ~inject_following_error ~inject_over_current ~stop_heartbeat (std_srvs/Trigger):
//             into the drive whose node id the parameter ~fault_node names when called (0, the
//             default: every drive).
// Parameters (private): bus_url (sim:/tmp/binloc_can.sock), node_ids (list; default [node_id],
//   node_id 1), joint_names (list, one per node id; default [joint_name] for one drive, joint
//   neck_joint, else joint_<node id>), initial_position (0 rad, every drive),
//   counts_per_revolution (409600), stop_min / stop_max (-3 / 3 rad, mechanical end stops),
//   truth_topic, truth_rate (100 Hz), realtime_priority (0; > 0: SCHED_FIFO for the drives'
//   thread, so that a loaded machine does not delay their heartbeats and PDOs),
//   sync_timeout_cycles (0: none, as CiA 402; > 0: a private SYNC watchdog, fault after this
//   many 0x1006 cycles without SYNC).
// The drives run every millisecond on the real-time toolkit's periodic executive (binloc/rt):
// they answer a SYNC within 1 ms, well inside the master's cycle, and integrate at 1 kHz.
#include <binloc_drivers/can/sim_drive.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <vector>

#include "binloc/rt/clock.h"
#include "binloc/rt/periodic_executive.h"

namespace binloc_drivers {

using canopen::SimDrive;

class SimCanDriveNodelet : public nodelet::Nodelet {
 public:
  ~SimCanDriveNodelet() override {
    if (loop_) loop_->stop();  // before the drives it steps go
  }

 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    canopen::SimDriveConfig c;
    int node_id = 1;
    double rate = 100.0;
    std::string topic, joint_name;
    std::vector<int> node_ids;
    pnh.param<std::string>("bus_url", c.bus_url, c.bus_url);
    pnh.param("node_id", node_id, node_id);
    pnh.param("node_ids", node_ids, std::vector<int>{node_id});
    pnh.param("initial_position", c.initial_position, c.initial_position);
    pnh.param("counts_per_revolution", c.counts_per_revolution, c.counts_per_revolution);
    pnh.param("stop_min", c.motor.stop_min, c.motor.stop_min);
    pnh.param("stop_max", c.motor.stop_max, c.motor.stop_max);
    pnh.param("sync_timeout_cycles", c.sync_timeout_cycles, c.sync_timeout_cycles);
    pnh.param<std::string>("truth_topic", topic, "/sim/neck_truth");
    pnh.param("truth_rate", rate, rate);
    pnh.param<std::string>("joint_name", joint_name, "neck_joint");
    pnh.param("realtime_priority", rt_priority_, 0);
    std::string why;
    std::vector<int> unique = node_ids;
    std::sort(unique.begin(), unique.end());
    const bool ids_ok = !node_ids.empty() && unique.front() >= 1 && unique.back() <= 127 &&
                        std::adjacent_find(unique.begin(), unique.end()) == unique.end();
    for (int id : node_ids) {
      joint_names_.push_back(node_ids.size() == 1 ? joint_name : "joint_" + std::to_string(id));
    }
    pnh.param("joint_names", joint_names_, joint_names_);
    if (!can::isValidBusUrl(c.bus_url, &why) || !ids_ok || joint_names_.size() != node_ids.size() || rate <= 0.0 ||
        c.counts_per_revolution <= 0.0 || !(c.motor.stop_min < c.motor.stop_max)) {
      NODELET_FATAL(
          "SimCanDriveNodelet: bad parameters (%s; node_ids distinct in 1..127, one joint_names entry "
          "per node id, truth_rate > 0, counts_per_revolution > 0, stop_min < stop_max); not starting",
          why.empty() ? "bus_url ok" : why.c_str());
      return;
    }
    std::string ids;
    for (int id : node_ids) {
      c.node_id = static_cast<uint8_t>(id);
      drives_.emplace_back(new SimDrive(c));
      ids += (ids.empty() ? "" : ", ") + std::to_string(id);
    }
    truth_.resize(drives_.size());
    truth_pub_ = getNodeHandle().advertise<sensor_msgs::JointState>(topic, 10);
    auto fault_service = [&](const std::string& name, SimDrive::Fault f) {
      services_.push_back(pnh.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
          name, [this, f, name](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
            int node = 0;
            getPrivateNodeHandle().param("fault_node", node, 0);
            std::lock_guard<std::mutex> lock(mutex_);
            res.success = false;
            for (const auto& d : drives_) {
              if (node != 0 && d->nodeId() != node) continue;
              pending_.push_back({d.get(), f});
              res.success = true;
            }
            res.message =
                res.success ? name + " injected" : "no drive with node id " + std::to_string(node) + " (fault_node)";
            return true;
          }));
    };
    fault_service("inject_following_error", SimDrive::Fault::kFollowingError);
    fault_service("inject_over_current", SimDrive::Fault::kOverCurrent);
    fault_service("stop_heartbeat", SimDrive::Fault::kHeartbeatStop);
    truth_timer_ =
        getNodeHandle().createWallTimer(ros::WallDuration(1.0 / rate), &SimCanDriveNodelet::publishTruth, this);
    startLoop();
    NODELET_INFO("SimCanDriveNodelet: nodes %s on %s, truth on %s", ids.c_str(), c.bus_url.c_str(), topic.c_str());
  }

  void startLoop() {
    loop_.reset(new binloc::rt::PeriodicExecutive(1000000));
    loop_->addTask("drives", 1, [this](std::int64_t) { stepDrives(); });
    binloc::rt::RealtimeOptions rt;
    rt.fifo_priority = rt_priority_;
    rt.lock_memory = false;  // process-wide: not the simulated drives' choice
    loop_->start(rt, [this](const binloc::rt::RealtimeStatus& status) {
      if (!status.warnings.empty()) NODELET_WARN("SimCanDriveNodelet: drives' thread: %s", status.warnings.c_str());
    });
  }

  void stepDrives() {
    std::vector<PendingFault> faults;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      faults.swap(pending_);
    }
    const double t = binloc::rt::monotonicNowS();
    for (const PendingFault& f : faults) f.drive->inject(f.fault, t);
    std::lock_guard<std::mutex> lock(truth_mutex_);
    for (size_t i = 0; i < drives_.size(); ++i) {
      drives_[i]->step(t);
      truth_[i] = {drives_[i]->trueAngle(), drives_[i]->trueVelocity()};
    }
  }

  void publishTruth(const ros::WallTimerEvent&) {
    sensor_msgs::JointState js;
    js.header.stamp = ros::Time::now();
    js.name = joint_names_;
    {
      std::lock_guard<std::mutex> lock(truth_mutex_);
      for (const Truth& t : truth_) {
        js.position.push_back(t.angle);
        js.velocity.push_back(t.rate);
      }
    }
    truth_pub_.publish(js);
  }

  struct PendingFault {
    SimDrive* drive;
    SimDrive::Fault fault;
  };
  struct Truth {
    double angle = 0.0, rate = 0.0;
  };

  std::vector<std::unique_ptr<SimDrive>> drives_;
  std::unique_ptr<binloc::rt::PeriodicExecutive> loop_;
  std::mutex mutex_;  // guards pending_
  std::vector<PendingFault> pending_;
  std::mutex truth_mutex_;  // guards truth_
  std::vector<Truth> truth_;
  std::vector<std::string> joint_names_;
  int rt_priority_ = 0;
  ros::Publisher truth_pub_;
  std::vector<ros::ServiceServer> services_;
  ros::WallTimer truth_timer_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::SimCanDriveNodelet, nodelet::Nodelet)

// SimCanDriveNodelet: a simulated CiA 402 neck drive (SimDrive) inside a nodelet manager
// (binloc_drivers/SimCanDriveNodelet). It stands in for the motor in the simulated world and
// publishes the true joint angle there.
// Publishes   truth_topic (/sim/neck_truth) sensor_msgs/JointState: the exact angle and rate of
//             the simulated joint (joint `joint_name`, default neck_joint), at truth_rate Hz.
// Services    ~inject_following_error ~inject_over_current ~stop_heartbeat (std_srvs/Trigger)
// Parameters (private): bus_url (sim:/tmp/binloc_can.sock), node_id (1), initial_position (0 rad),
//   counts_per_revolution (409600), stop_min / stop_max (-3 / 3 rad, mechanical end stops),
//   truth_topic, truth_rate (100 Hz), joint_name, realtime_priority (0; > 0: SCHED_FIFO for the
//   drive's thread, so that a loaded machine does not delay its heartbeat and PDOs).
// The drive runs every millisecond on the real-time toolkit's periodic executive (binloc/rt): it
// answers a SYNC within 1 ms, well inside the master's cycle, and integrates the motor at 1 kHz.
#include <binloc_drivers/can/sim_drive.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>

#include <atomic>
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
    if (loop_) loop_->stop();  // before the drive it steps goes
  }

 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    canopen::SimDriveConfig c;
    int node_id = 1;
    double rate = 100.0;
    std::string topic;
    pnh.param<std::string>("bus_url", c.bus_url, c.bus_url);
    pnh.param("node_id", node_id, node_id);
    pnh.param("initial_position", c.initial_position, c.initial_position);
    pnh.param("counts_per_revolution", c.counts_per_revolution, c.counts_per_revolution);
    pnh.param("stop_min", c.motor.stop_min, c.motor.stop_min);
    pnh.param("stop_max", c.motor.stop_max, c.motor.stop_max);
    pnh.param<std::string>("truth_topic", topic, "/sim/neck_truth");
    pnh.param("truth_rate", rate, rate);
    pnh.param<std::string>("joint_name", joint_name_, "neck_joint");
    pnh.param("realtime_priority", rt_priority_, 0);
    std::string why;
    if (!can::isValidBusUrl(c.bus_url, &why) || node_id < 1 || node_id > 127 || rate <= 0.0 ||
        c.counts_per_revolution <= 0.0 || !(c.motor.stop_min < c.motor.stop_max)) {
      NODELET_FATAL("SimCanDriveNodelet: bad parameters (%s; node_id 1..127, truth_rate > 0, "
                    "counts_per_revolution > 0, stop_min < stop_max); not starting",
                    why.empty() ? "bus_url ok" : why.c_str());
      return;
    }
    c.node_id = static_cast<uint8_t>(node_id);
    drive_.reset(new SimDrive(c));
    truth_pub_ = getNodeHandle().advertise<sensor_msgs::JointState>(topic, 10);
    auto fault_service = [&](const std::string& name, SimDrive::Fault f) {
      services_.push_back(pnh.advertiseService<std_srvs::Trigger::Request, std_srvs::Trigger::Response>(
          name, [this, f, name](std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
            std::lock_guard<std::mutex> lock(mutex_);
            pending_.push_back(f);
            res.success = true;
            res.message = name + " injected";
            return true;
          }));
    };
    fault_service("inject_following_error", SimDrive::Fault::kFollowingError);
    fault_service("inject_over_current", SimDrive::Fault::kOverCurrent);
    fault_service("stop_heartbeat", SimDrive::Fault::kHeartbeatStop);
    truth_timer_ = getNodeHandle().createWallTimer(ros::WallDuration(1.0 / rate), &SimCanDriveNodelet::publishTruth, this);
    startLoop();
    NODELET_INFO("SimCanDriveNodelet: node %d on %s, truth on %s", node_id, c.bus_url.c_str(), topic.c_str());
  }

  void startLoop() {
    loop_.reset(new binloc::rt::PeriodicExecutive(1000000));
    loop_->addTask("drive", 1, [this](std::int64_t) { stepDrive(); });
    binloc::rt::RealtimeOptions rt;
    rt.fifo_priority = rt_priority_;
    rt.lock_memory = false;  // process-wide: not the simulated drive's choice
    loop_->start(rt, [this](const binloc::rt::RealtimeStatus& status) {
      if (!status.warnings.empty()) NODELET_WARN("SimCanDriveNodelet: drive thread: %s", status.warnings.c_str());
    });
  }

  void stepDrive() {
    std::vector<SimDrive::Fault> faults;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      faults.swap(pending_);
    }
    const double t = binloc::rt::monotonicNowS();
    for (SimDrive::Fault f : faults) drive_->inject(f, t);
    drive_->step(t);
    angle_ = drive_->trueAngle();
    rate_ = drive_->trueVelocity();
  }

  void publishTruth(const ros::WallTimerEvent&) {
    sensor_msgs::JointState js;
    js.header.stamp = ros::Time::now();
    js.name.push_back(joint_name_);
    js.position.push_back(angle_);
    js.velocity.push_back(rate_);
    truth_pub_.publish(js);
  }

  std::unique_ptr<SimDrive> drive_;
  std::unique_ptr<binloc::rt::PeriodicExecutive> loop_;
  std::atomic<double> angle_{0.0}, rate_{0.0};
  std::mutex mutex_;
  std::vector<SimDrive::Fault> pending_;
  std::string joint_name_;
  int rt_priority_ = 0;
  ros::Publisher truth_pub_;
  std::vector<ros::ServiceServer> services_;
  ros::WallTimer truth_timer_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::SimCanDriveNodelet, nodelet::Nodelet)

// SimCanBusNodelet: the simulated CAN bus (SimCanBus) inside a nodelet manager
// (binloc_drivers/SimCanBusNodelet).
// Parameters (private): socket (/tmp/binloc_can.sock), drop_rate (0), delay_ms (0), seed (1),
//   command ("": the fault-injection command ~inject executes).
// Service ~inject (std_srvs/Trigger): executes the text in ~command, the same grammar as the
//   binloc_can_bus CLI's stdin: drop RATE | delay MS | clear | error CLASS [TARGET] |
//   busoff MS [TARGET] (0: until restart) | restart [TARGET] | disconnect TARGET | status
//   (TARGET: all | master | node id).
//   e.g. rosparam set /can_bus/command "busoff 300 master"; rosservice call /can_bus/inject
#include <binloc_drivers/can/can_bus.h>
#include <binloc_drivers/can/sim_can_bus.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>

namespace binloc_drivers {

class SimCanBusNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string path;
    double drop = 0.0;
    int delay_ms = 0, seed = 1;
    pnh.param<std::string>("socket", path, "/tmp/binloc_can.sock");
    pnh.param("drop_rate", drop, 0.0);
    pnh.param("delay_ms", delay_ms, 0);
    pnh.param("seed", seed, 1);
    bus_.reset(new can::SimCanBus(path, static_cast<uint32_t>(seed)));
    std::string reply;
    if (!bus_->execute("drop " + std::to_string(drop), &reply) ||
        !bus_->execute("delay " + std::to_string(delay_ms), &reply)) {
      NODELET_FATAL("SimCanBusNodelet: %s; not starting", reply.c_str());
      return;
    }
    try {
      bus_->start();
    } catch (const can::CanBusError& e) {
      NODELET_FATAL("SimCanBusNodelet: %s; not starting", e.what());
      return;
    }
    inject_srv_ = pnh.advertiseService("inject", &SimCanBusNodelet::onInject, this);
    NODELET_INFO("SimCanBusNodelet: serving %s (drop %.3f, delay %d ms)", path.c_str(), drop, delay_ms);
  }

  bool onInject(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    std::string command;
    getPrivateNodeHandle().param<std::string>("command", command, "");
    res.success = bus_->execute(command, &res.message);
    NODELET_INFO("SimCanBusNodelet: '%s': %s", command.c_str(), res.message.c_str());
    return true;
  }

  std::unique_ptr<can::SimCanBus> bus_;
  ros::ServiceServer inject_srv_;
};

}  // namespace binloc_drivers

PLUGINLIB_EXPORT_CLASS(binloc_drivers::SimCanBusNodelet, nodelet::Nodelet)

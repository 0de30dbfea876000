// readBagRecording in the build without ROS (plain CMake, BINLOC_ROS=OFF): reading a bag needs
// rosbag and tf2, so --bag says which build has it and what works here instead.
#include <stdexcept>

#include "bag_recording.h"

namespace binloc {

BagRecording readBagRecording(const std::string& path, const BagSelection& /*selection*/) {
  throw std::runtime_error(path +
                           ": --bag needs the ROS build of binloc_replay (rosbag, tf2) and this one was built "
                           "without ROS; build the catkin workspace (make build), or give the recording as "
                           "--wav IN.wav --trajectory TRAJ.csv");
}

}  // namespace binloc

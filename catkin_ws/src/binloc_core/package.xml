<?xml version="1.0"?>
<package format="2">
  <name>binloc_core</name>
  <version>0.1.0</version>
  <description>binloc's maths as a ROS-free C++/Eigen library (HRTF, stage-1 likelihood, GMsrUKF,
    information-based control, renderer, offline simulator), the real-time GenoM3-style component
    hosted as a nodelet, and the command-line tools.</description>
  <maintainer email="binloc@example.org">binloc developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>binloc_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>actionlib</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>rosbag</depend>
  <depend>boost</depend>
  <depend>cli11</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>

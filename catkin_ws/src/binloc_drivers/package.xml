<?xml version="1.0"?>
<package format="2">
  <name>binloc_drivers</name>
  <version>0.1.0</version>
  <description>Device drivers of binloc as nodelets: ALSA audio capture and the CANopen (CiA 402)
    neck motor, with the fakes that replace the hardware in tests and simulation (fake ALSA
    sound card, simulated CAN bus, simulated drive) and a direct test-signal source.</description>
  <maintainer email="maintainers@users.noreply.binloc.example">binloc maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- class_list_macros.hpp (pluginlib: a CMake package here, not a catkin component) -->
  <build_depend>pluginlib</build_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>binloc_msgs</depend>
  <depend>binloc_core</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2_ros</depend>
  <depend>xmlrpcpp</depend>
  <depend>libasound2-dev</depend>
  <depend>libboost-dev</depend>
  <depend>eigen</depend>
  <!-- the command-line tools' parser -->
  <build_depend>cli11</build_depend>
  <!-- catkin_add_nosetests -->
  <test_depend>python3-nose</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>roslib</test_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <!-- test_can_neck_command_edges.py publishes with rostopic pub -->
  <test_depend>rostopic</test_depend>
  <test_depend>gtest</test_depend>
  <!-- test_arecord.py captures from the fake card with arecord -->
  <test_depend>alsa-utils</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins/test_signal.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins/can.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins/sim_world.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins/audio.xml"/>
  </export>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>binloc_drivers</name>
  <version>0.1.0</version>
  <description>Device drivers of binloc as nodelets: ALSA audio capture and the CANopen (CiA 402)
    neck motor, with the fakes that replace the hardware in tests and simulation (fake ALSA
    sound card, simulated CAN bus, simulated drive) and a direct test-signal source.</description>
  <maintainer email="binloc@example.org">binloc developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>binloc_msgs</depend>
  <depend>binloc_core</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_updater</depend>
  <depend>tf2_ros</depend>
  <build_depend>cli11</build_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins/test_signal.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins/can.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins/sim_world.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins/audio.xml"/>
  </export>
</package>

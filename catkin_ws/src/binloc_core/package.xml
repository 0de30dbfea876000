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
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <!-- bench/scenes/test_scenes.py: the scene renderer (numpy, scipy, h5py reads the SOFA file) -->
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-scipy</test_depend>
  <test_depend>python3-h5py</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>

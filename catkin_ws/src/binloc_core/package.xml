<?xml version="1.0"?>
<package format="2">
  <name>binloc_core</name>
  <version>0.1.0</version>
  <description>binloc's maths as a ROS-free C++/Eigen library (HRTF, stage-1 likelihood, GMsrUKF,
    information-based control, renderer, offline simulator), the real-time GenoM3-style component
    hosted as a nodelet, and the command-line tools.</description>
  <maintainer email="maintainers@users.noreply.binloc.example">binloc maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>pkg-config</build_depend>
  <!-- class_list_macros.hpp (pluginlib: a CMake package here, not a catkin component) -->
  <build_depend>pluginlib</build_depend>
  <!-- the module benchmarks (make bench), built when Google Benchmark is there -->
  <build_depend>benchmark</build_depend>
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
  <depend>tf2_msgs</depend>
  <depend>rosbag</depend>
  <depend>eigen</depend>
  <depend>libboost-dev</depend>
  <depend>libfftw3</depend>
  <depend>libsndfile1-dev</depend>
  <!-- libmysofa and libsamplerate: rosdep/binloc.yaml -->
  <depend>libmysofa</depend>
  <depend>libsamplerate</depend>
  <depend>yaml-cpp</depend>
  <depend>liblcm-dev</depend>
  <!-- the command-line tools' parser (binloc/io/cli.h), binloc_sim's JSON summary -->
  <depend>cli11</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <!-- binloc_eval.py -->
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <!-- catkin_add_nosetests -->
  <test_depend>python3-nose</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>actionlib_msgs</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>gtest</test_depend>
  <!-- test_hrtf_set edits copies of the KEMAR SOFA file with h5py -->
  <test_depend>python3-h5py</test_depend>
  <!-- bench/component_latency.sh (make bench) loads the other core and waits for the master -->
  <test_depend>stress-ng</test_depend>
  <test_depend>rostopic</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>

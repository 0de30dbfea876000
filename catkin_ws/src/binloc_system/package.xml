<?xml version="1.0"?>
<package format="2">
  <name>binloc_system</name>
  <version>0.1.0</version>
  <description>The binloc system as users run it: the small nodes the top-level launch files need
    (robot tf, the Localize bring-up client), the plotting tool, and the system rostests kept in
    the repository's top-level test/ folder (closed loop on sim.launch, bag regressions, rviz).</description>
  <maintainer email="maintainers@users.noreply.binloc.example">binloc maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <!-- setup.py (catkin_python_setup) -->
  <buildtool_depend>python3-catkin-pkg</buildtool_depend>
  <build_depend>eigen</build_depend>
  <depend>roscpp</depend>
  <depend>visualization_msgs</depend>
  <depend>binloc_core</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>binloc_msgs</exec_depend>
  <exec_depend>binloc_drivers</exec_depend>
  <exec_depend>nodelet</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <!-- catkin_add_nosetests -->
  <test_depend>python3-nose</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>genpy</test_depend>
  <test_depend>python3-scipy</test_depend>
  <!-- test_rviz_screenshot: rviz on a private Xvfb, screenshots with ImageMagick's import -->
  <test_depend>xvfb</test_depend>
  <test_depend>imagemagick</test_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>binloc_msgs</name>
  <version>0.1.0</version>
  <description>Messages, services, actions and LCM types of binloc (binaural active localisation).</description>
  <maintainer email="binloc@example.org">binloc developers</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <build_depend>actionlib_msgs</build_depend>
  <build_depend>std_msgs</build_depend>
  <build_depend>geometry_msgs</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <!-- rosbag finds the migration rules of the packages that depend on it (rosbag check / fix) -->
  <exec_depend>rosbag</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>roscpp</test_depend>

  <export>
    <rosbag migration_rule_file="migration_rules/Posterior_tracks.bmr"/>
  </export>
</package>

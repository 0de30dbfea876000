<?xml version="1.0"?>
<package format="2">
  <name>binloc_msgs</name>
  <version>0.1.0</version>
  <description>Messages, services, actions and LCM types of binloc (binaural active localisation).</description>
  <maintainer email="maintainers@users.noreply.binloc.example">binloc maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <!-- lcm-gen generates the LCM headers (rosdep/binloc.yaml) -->
  <build_depend>liblcm-bin</build_depend>
  <depend>actionlib_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <!-- the generated LCM headers include lcm's; their users link -llcm -->
  <depend>liblcm-dev</depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>
  <!-- rosbag finds the migration rules of the packages that depend on it (rosbag check / fix) -->
  <exec_depend>rosbag</exec_depend>
  <!-- catkin_add_nosetests -->
  <test_depend>python3-nose</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>roscpp</test_depend>
  <test_depend>gtest</test_depend>

  <export>
    <rosbag migration_rule_file="migration_rules/Posterior_tracks.bmr"/>
  </export>
</package>

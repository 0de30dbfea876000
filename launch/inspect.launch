<launch>
  <!-- A bag played into rviz (launch/binloc.rviz): the component runs on the bag (replay.launch)
       and its markers port draws the head with its ears, the hypotheses' 99% ellipses shaded by
       weight, the moment-matched estimate, the head's path and the entropy as text;
       optionally (iso_itd:=true) the iso-ITD curves of the controller's ITD model; the bag's
       ground truth (/sim/source via truth_markers.py, /sim/head_truth) is drawn when the bag has it.

         roslaunch binloc_system inspect.launch bag:=rosbag_fixtures/info_gradient.bag
  -->
  <arg name="bag"/>
  <arg name="rate" default="1.0"/>
  <arg name="delay" default="2.0"/>
  <arg name="iso_itd" default="false" doc="true: draw the iso-ITD curves around the head (paper, Figure 1)"/>
  <arg name="rviz_prefix" default="" doc="launch-prefix of rviz (the rviz test runs it under Xvfb)"/>
  <include file="$(find binloc_system)/launch/replay.launch">
    <arg name="bag" value="$(arg bag)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="delay" value="$(arg delay)"/>
  </include>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(find binloc_system)/launch/binloc.rviz" launch-prefix="$(arg rviz_prefix)"/>
  <node pkg="binloc_system" type="truth_markers.py" name="truth_markers"/>
  <node if="$(arg iso_itd)" pkg="binloc_system" type="iso_itd_markers" name="iso_itd"/>
</launch>

<launch>
  <!-- A recorded bag fed to the component on simulated time (use_sim_time, rosbag play clock):
       the component hears the bag's audio, reads the head pose from the bag's tf and publishes
       its ports as it would live. The bag's own outputs of the live run (posterior) are moved
       to /recorded/..., and the replayed component names its source frame binloc_source_replay,
       so that the live run's binloc_source in the bag's tf does not collide with it.

         roslaunch binloc_system replay.launch bag:=rosbag_fixtures/rotation.bag
  -->
  <arg name="bag" doc="the bag to replay (recorded by sim.launch record:=..., or on the robot)"/>
  <arg name="rate" default="1.0" doc="playback rate; the component runs in real time, keep 1"/>
  <arg name="delay" default="2.0" doc="s of wall time before playing, for the subscribers to connect"/>
  <arg name="strategy" default="static" doc="the component's strategy (its commands go nowhere in a replay)"/>
  <arg name="required" default="false" doc="true: the launch ends when the bag has played"/>

  <param name="/use_sim_time" value="true"/>
  <group ns="binloc">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>
    <node pkg="nodelet" type="nodelet" name="binloc" args="load binloc_core/BinlocNodelet manager" output="screen">
      <param name="strategy" value="$(arg strategy)"/>
      <param name="source_frame" value="binloc_source_replay"/>
      <param name="lcm" value="false"/>
    </node>
  </group>
  <node pkg="rosbag" type="play" name="play" required="$(arg required)" output="screen"
        args="--clock --quiet -d $(arg delay) -r $(arg rate) $(arg bag)">
    <remap from="/binloc/posterior" to="/recorded/binloc/posterior"/>
  </node>
</launch>

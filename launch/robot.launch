<launch>
  <!-- binloc on the robot: one nodelet manager with the component, the audio capture on the
       KEMAR's sound card (ALSA) and the CAN neck driver (CiA 402 drive on SocketCAN), so that
       audio reaches the component without a copy; the robot's fixed frames; and, optionally,
       the bring-up client that enables the neck and starts Localize.
       The base's driver (not part of binloc) provides odom -> base_link and takes /cmd_vel.

         roslaunch binloc_system robot.launch audio_device:=hw:KEMAR can:=can0
  -->
  <arg name="audio_device" default="default" doc="ALSA capture device of the binaural head (hw:CARD, plughw:...)"/>
  <arg name="sample_rate" default="44100"/>
  <arg name="audio_format" default="S16_LE" doc="S16_LE | S32_LE | FLOAT_LE, as the card offers"/>
  <arg name="can" default="can0" doc="SocketCAN interface of the neck drive"/>
  <arg name="neck_node_id" default="1"/>
  <arg name="neck_x" default="0.0" doc="m, the neck axis in base_link"/>
  <arg name="neck_y" default="0.0"/>
  <arg name="neck_z" default="1.2"/>
  <arg name="strategy" default="info_gradient"/>
  <arg name="params" default="" doc="absolute path of a binloc parameter file (likelihood, filter, controller sections: binloc_replay --params); empty: defaults"/>
  <arg name="localize" default="false" doc="true: enable the neck and send a Localize goal at start"/>
  <arg name="entropy_threshold" default="-4.0"/>
  <arg name="timeout" default="60.0"/>
  <arg name="realtime_priority" default="0" doc="SCHED_FIFO priority of the capture and CAN threads (0: normal)"/>

  <group ns="binloc">
    <!-- respawn: a killed manager (or a loader that lost its bond with it) comes back with the
         parameters of this file; the drive has stopped meanwhile on the missing heartbeat and
         command watchdog (rostest system_respawn) -->
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" respawn="true" respawn_delay="1"/>
    <node pkg="nodelet" type="nodelet" name="audio" args="load binloc_drivers/AudioCaptureNodelet manager" output="screen" respawn="true" respawn_delay="1">
      <param name="device" value="$(arg audio_device)"/>
      <param name="sample_rate" value="$(arg sample_rate)"/>
      <param name="format" value="$(arg audio_format)"/>
      <param name="realtime_priority" value="$(arg realtime_priority)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="neck" args="load binloc_drivers/CanNeckNodelet manager" output="screen" respawn="true" respawn_delay="1">
      <param name="bus_url" value="socketcan:$(arg can)"/>
      <param name="node_id" value="$(arg neck_node_id)"/>
      <param name="realtime_priority" value="$(arg realtime_priority)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="binloc" args="load binloc_core/BinlocNodelet manager" output="screen" respawn="true" respawn_delay="1">
      <param name="strategy" value="$(arg strategy)"/>
      <param name="params" value="$(arg params)"/>
      <param name="sample_rate" value="$(arg sample_rate)"/>
    </node>
  </group>

  <node pkg="binloc_system" type="robot_tf.py" name="robot_tf">
    <param name="neck_x" value="$(arg neck_x)"/>
    <param name="neck_y" value="$(arg neck_y)"/>
    <param name="neck_z" value="$(arg neck_z)"/>
  </node>

  <node if="$(arg localize)" pkg="binloc_system" type="localize.py" name="localize" output="screen">
    <param name="strategy" value="$(arg strategy)"/>
    <param name="entropy_threshold" value="$(arg entropy_threshold)"/>
    <param name="timeout" value="$(arg timeout)"/>
  </node>
</launch>

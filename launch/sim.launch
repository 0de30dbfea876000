<launch>
  <!-- binloc in the simulated world: the robot's graph of robot.launch with the hardware replaced.
       The robot's nodelet manager (/binloc) holds the component, the audio capture (ALSA, on the
       fake sound card binloc_fake instead of the KEMAR's card) and the CAN neck driver (CiA 402,
       on the simulated bus instead of can0). A second manager (/sim) holds the simulated
       hardware and world: the KEMAR renderer that feeds the fake card (FakeAudioNodelet), the
       simulated CAN bus and drive, and SimWorldNodelet (integrates /cmd_vel, ground-truth
       map -> odom -> base_link with drifting odometry, the source). A bring-up client enables
       the neck and sends one Localize goal.

         roslaunch binloc_system sim.launch                       # rviz, info_gradient, source behind-left
         roslaunch binloc_system sim.launch headless:=true record:=/tmp/run.bag strategy:=rotation
  -->
  <!-- Who may drive the robot: ROS 1 has no authentication, so every node of the simulation
       listens on loopback only (the master too when roslaunch starts it: scripts/sim_record.sh
       and make demo run it with ROS_IP=127.0.0.1 in a network namespace of their own).
       robot.launch leaves these to the robot's network setup. -->
  <env name="ROS_IP" value="127.0.0.1"/>
  <env name="ROS_HOSTNAME" value="127.0.0.1"/>
  <!-- the run -->
  <arg name="strategy" default="info_gradient" doc="static | rotation | circular | info_gradient | info_horizon"/>
  <arg name="params" default="" doc="absolute path of a binloc parameter file (likelihood, filter, controller sections: binloc_replay --params); empty: defaults"/>
  <arg name="localize" default="true" doc="send a Localize goal at start (false: the component only listens)"/>
  <arg name="entropy_threshold" default="-100.0" doc="nats; the goal succeeds below it (-100: never)"/>
  <arg name="timeout" default="0.0" doc="s; the goal's time-out, 0: none"/>
  <arg name="headless" default="false" doc="true: no rviz"/>
  <arg name="iso_itd" default="false" doc="with rviz: draw the iso-ITD curves around the head (paper, Figure 1)"/>
  <arg name="record" default="" doc="path of a bag to record (audio, tf, joint states, ground truth, posterior)"/>
  <arg name="record_compression" default="--lz4" doc="rosbag record option: --lz4 | --bz2 | (empty)"/>
  <!-- the world -->
  <arg name="base" default="holonomic" doc="holonomic | differential"/>
  <arg name="robot_x" default="0.0"/>
  <arg name="robot_y" default="0.0"/>
  <arg name="robot_yaw" default="0.0"/>
  <arg name="source_x" default="-1.5" doc="m, map"/>
  <arg name="source_y" default="0.6" doc="m, map"/>
  <arg name="signal" default="band" doc="band | white"/>
  <arg name="centre_hz" default="1000"/>
  <arg name="bandwidth_hz" default="1000"/>
  <arg name="snr_db" default="20"/>
  <arg name="duty" default="1.0" doc="1: continuous; below 1 the source is on for that fraction of period_s"/>
  <arg name="period_s" default="2.0"/>
  <arg name="seed" default="1" doc="seeds the source signal, the ear noise and the odometry drift"/>
  <arg name="odom_noise" default="0.0158" doc="odometry drift: std per sqrt(m) travelled (m) and per sqrt(rad) turned (rad)"/>
  <arg name="neck_z" default="1.2" doc="m, height of the head above the base (for rviz only)"/>
  <arg name="realtime_priority" default="20" doc="SCHED_FIFO priority of the audio capture and CAN master
       threads and of the simulated hardware (0: normal scheduling; refused without the privilege: warns, goes on)"/>
  <arg name="neck_sync_period" default="0.02" doc="s; CANopen SYNC period of the neck. The simulated bus forwards
       frames in user space on a shared machine: 50 Hz is plenty for a neck commanded at 10 Hz; the
       driver's default is 10 ms. (The drive stops by itself when the master's heartbeat is missing
       for its consumer time, as CiA 301 says, not on missed SYNCs.)"/>
  <!-- this run's own fake card and CAN socket, so that parallel runs do not share them -->
  <arg name="shm" default="/$(anon binloc_sim_card)"/>
  <arg name="can_socket" default="/tmp/$(anon binloc_sim_can).sock"/>

  <!-- the robot: the graph of robot.launch, in one manager (zero-copy audio) -->
  <group ns="binloc">
    <!-- respawn: a killed manager (or a loader that lost its bond with it) comes back with the
         parameters of this file; the drive has stopped meanwhile on the missing heartbeat and
         command watchdog (rostest system_respawn) -->
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" respawn="true" respawn_delay="1">
      <env name="ALSA_CONFIG_PATH" value="$(env BINLOC_ALSA_CONFIG_PATH)"/>
    </node>
    <!-- the robot's audio capture, on the fake card instead of the KEMAR's sound card -->
    <node pkg="nodelet" type="nodelet" name="audio" args="load binloc_drivers/AudioCaptureNodelet manager" output="screen" respawn="true" respawn_delay="1">
      <param name="device" value="binloc_fake:SHM=$(arg shm)"/>
      <param name="reopen_backoff_max" value="0.5"/>
      <param name="realtime_priority" value="$(arg realtime_priority)"/>
    </node>
    <!-- the robot's CAN neck driver, on the simulated bus instead of can0 -->
    <node pkg="nodelet" type="nodelet" name="neck" args="load binloc_drivers/CanNeckNodelet manager" output="screen" respawn="true" respawn_delay="1">
      <param name="bus_url" value="sim:$(arg can_socket)"/>
      <param name="node_id" value="1"/>
      <param name="sync_period" value="$(arg neck_sync_period)"/>
      <param name="realtime_priority" value="$(arg realtime_priority)"/>
    </node>
    <!-- the component -->
    <node pkg="nodelet" type="nodelet" name="binloc" args="load binloc_core/BinlocNodelet manager" output="screen" respawn="true" respawn_delay="1">
      <param name="strategy" value="$(arg strategy)"/>
      <param name="params" value="$(arg params)"/>
    </node>
  </group>

  <!-- the simulated hardware and world, in a manager of their own at real-time priority: a real
       drive, bus or loudspeaker does not stall when the robot's process or the machine is busy -->
  <group ns="sim">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen" required="true"
          launch-prefix="$(find binloc_system)/scripts/fifo_or_normal.sh $(arg realtime_priority)"/>
    <!-- the loudspeaker and the ears: renders the source for the TRUE head pose into the card -->
    <node pkg="nodelet" type="nodelet" name="fake_audio" args="load binloc_drivers/FakeAudioNodelet manager" output="screen">
      <param name="shm" value="$(arg shm)"/>
      <param name="signal" value="$(arg signal)"/>
      <param name="centre_hz" value="$(arg centre_hz)"/>
      <param name="bandwidth_hz" value="$(arg bandwidth_hz)"/>
      <param name="snr_db" value="$(arg snr_db)"/>
      <param name="duty" value="$(arg duty)"/>
      <param name="period_s" value="$(arg period_s)"/>
      <param name="seed" value="$(arg seed)"/>
      <remap from="source_in_head" to="/sim/source_in_head"/>
    </node>
    <!-- the neck's CAN bus and CiA 402 drive (simulated; the drive publishes its true angle) -->
    <node pkg="nodelet" type="nodelet" name="can_bus" args="load binloc_drivers/SimCanBusNodelet manager" output="screen">
      <param name="socket" value="$(arg can_socket)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="drive" args="load binloc_drivers/SimCanDriveNodelet manager" output="screen">
      <param name="bus_url" value="sim:$(arg can_socket)"/>
      <param name="node_id" value="1"/>
      <param name="truth_topic" value="/sim/neck_truth"/>
      <!-- a drive is hardware: on a loaded machine a late heartbeat would fault it falsely -->
      <param name="realtime_priority" value="$(arg realtime_priority)"/>
    </node>
    <!-- the world: base kinematics, ground truth, odometry drift, the source -->
    <node pkg="nodelet" type="nodelet" name="world" args="load binloc_drivers/SimWorldNodelet manager" output="screen">
      <param name="base" value="$(arg base)"/>
      <param name="x" value="$(arg robot_x)"/>
      <param name="y" value="$(arg robot_y)"/>
      <param name="yaw" value="$(arg robot_yaw)"/>
      <param name="source_x" value="$(arg source_x)"/>
      <param name="source_y" value="$(arg source_y)"/>
      <param name="odometry_translation_std" value="$(arg odom_noise)"/>
      <param name="odometry_rotation_std" value="$(arg odom_noise)"/>
      <param name="seed" value="$(arg seed)"/>
    </node>
  </group>

  <!-- the robot's fixed frames (the neck axis on the base's centre, as SimWorld assumes) -->
  <node pkg="binloc_system" type="robot_tf.py" name="robot_tf">
    <param name="neck_z" value="$(arg neck_z)"/>
  </node>

  <node if="$(arg localize)" pkg="binloc_system" type="localize.py" name="localize" output="screen">
    <param name="strategy" value="$(arg strategy)"/>
    <param name="entropy_threshold" value="$(arg entropy_threshold)"/>
    <param name="timeout" value="$(arg timeout)"/>
  </node>

  <node unless="$(eval record == '')" pkg="rosbag" type="record" name="record"
        args="$(arg record_compression) -O $(arg record) /binloc/audio /tf /tf_static /binloc/joint_states
              /sim/source /sim/source_in_head /sim/head_truth /sim/neck_truth /binloc/posterior"/>

  <group unless="$(arg headless)">
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find binloc_system)/launch/binloc.rviz"/>
    <node pkg="binloc_system" type="truth_markers.py" name="truth_markers"/>
    <node if="$(arg iso_itd)" pkg="binloc_system" type="iso_itd_markers" name="iso_itd"/>
  </group>
</launch>

<library path="lib/libbinloc_can_nodelets">
  <class name="binloc_drivers/CanNeckNodelet" type="binloc_drivers::CanNeckNodelet"
         base_class_type="nodelet::Nodelet">
    <description>CANopen CiA 402 master of the head's joint drives, one per node id on one bus
      (SocketCAN or the simulated bus): obeys binloc_msgs/NeckCommand by joint name, publishes
      joint_states, tf neck_link -> head and /diagnostics, services ~enable ~disable ~recover.</description>
  </class>
  <class name="binloc_drivers/SimCanBusNodelet" type="binloc_drivers::SimCanBusNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Simulated CAN bus (Unix SOCK_SEQPACKET, one struct can_frame per packet) with
      fault injection through the ~inject service.</description>
  </class>
  <class name="binloc_drivers/SimCanDriveNodelet" type="binloc_drivers::SimCanDriveNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Simulated CiA 402 drives (one per node id, on one bus) with motor dynamics and
      injectable faults; publishes the true joint angles on /sim/neck_truth.</description>
  </class>
</library>

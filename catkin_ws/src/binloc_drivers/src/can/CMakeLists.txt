# CAN neck driver: bus layer, CANopen master and simulated drive (ROS-free libraries), their
# CLIs, the nodelets (thin ROS shells), tests and the latency/jitter benchmark.
find_package(Threads REQUIRED)
set(CAN_DIR ${PROJECT_SOURCE_DIR}/src/can)

add_library(binloc_can_bus
  ${CAN_DIR}/bus/can_bus.cpp ${CAN_DIR}/bus/sim_backend.cpp ${CAN_DIR}/bus/socketcan_backend.cpp
  ${CAN_DIR}/bus/candump_trace.cpp ${CAN_DIR}/bus/error_frames.cpp ${CAN_DIR}/bus/sim_can_bus.cpp)
target_link_libraries(binloc_can_bus Threads::Threads)

add_library(binloc_canopen
  ${CAN_DIR}/canopen/canopen_frames.cpp ${CAN_DIR}/canopen/sdo_client.cpp
  ${CAN_DIR}/canopen/object_dictionary.cpp ${CAN_DIR}/canopen/sdo_server.cpp
  ${CAN_DIR}/canopen/cia402.cpp ${CAN_DIR}/canopen/joint_setpoint.cpp
  ${CAN_DIR}/canopen/neck_drive_master.cpp ${CAN_DIR}/canopen/neck_drive_config.cpp
  ${CAN_DIR}/canopen/canopen_network.cpp ${CAN_DIR}/canopen/motor_model.cpp
  ${CAN_DIR}/canopen/sim_drive.cpp)
target_link_libraries(binloc_canopen binloc_can_bus)

# Standalone executables named as in the design; on PATH after sourcing the workspace.
add_executable(binloc_can_bus_cli ${CAN_DIR}/tools/binloc_can_bus_main.cpp)
target_link_libraries(binloc_can_bus_cli binloc_can_bus)
add_executable(binloc_can_sim_cli ${CAN_DIR}/tools/binloc_can_sim_main.cpp)
target_link_libraries(binloc_can_sim_cli binloc_canopen)
set_target_properties(binloc_can_bus_cli PROPERTIES OUTPUT_NAME binloc_can_bus
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/bin)
set_target_properties(binloc_can_sim_cli PROPERTIES OUTPUT_NAME binloc_can_sim
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/bin)

# CanNeckNodelet's parameters (joints and bus) from the private namespace's XmlRpc struct.
add_library(binloc_can_neck_params ${CAN_DIR}/ros/can_neck_params.cpp)
target_link_libraries(binloc_can_neck_params binloc_canopen ${catkin_LIBRARIES})

# Nodelets: CanNeckNodelet, SimCanBusNodelet, SimCanDriveNodelet.
add_library(binloc_can_nodelets
  ${CAN_DIR}/ros/can_neck_nodelet.cpp ${CAN_DIR}/ros/sim_can_bus_nodelet.cpp
  ${CAN_DIR}/ros/sim_can_drive_nodelet.cpp)
target_link_libraries(binloc_can_nodelets binloc_can_neck_params ${catkin_LIBRARIES})
add_dependencies(binloc_can_nodelets ${catkin_EXPORTED_TARGETS})

# Whole-run benchmark: command-to-frame latency and SYNC period jitter.
add_executable(binloc_can_bench ${PROJECT_SOURCE_DIR}/bench/can_latency_jitter.cpp)
target_link_libraries(binloc_can_bench binloc_canopen ${catkin_LIBRARIES})  # binloc_core's binloc_rt among them
set_target_properties(binloc_can_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/bin)

if(CATKIN_ENABLE_TESTING)
  set(CAN_TEST ${PROJECT_SOURCE_DIR}/test/can)
  catkin_add_gtest(test_can_bus ${CAN_TEST}/test_can_bus.cpp)
  target_link_libraries(test_can_bus binloc_can_bus gtest_main)
  catkin_add_gtest(test_canopen_codecs ${CAN_TEST}/test_canopen_codecs.cpp)
  target_link_libraries(test_canopen_codecs binloc_canopen gtest_main)
  catkin_add_gtest(test_sdo ${CAN_TEST}/test_sdo.cpp)
  target_link_libraries(test_sdo binloc_canopen gtest_main)
  catkin_add_gtest(test_cia402 ${CAN_TEST}/test_cia402.cpp)
  target_link_libraries(test_cia402 binloc_canopen gtest_main)
  catkin_add_gtest(test_neck_master ${CAN_TEST}/test_neck_master.cpp)
  target_link_libraries(test_neck_master binloc_canopen gtest_main)
  catkin_add_gtest(test_master_loss ${CAN_TEST}/test_master_loss.cpp)
  target_link_libraries(test_master_loss binloc_canopen gtest_main)
  catkin_add_gtest(test_heartbeat_recovery ${CAN_TEST}/test_heartbeat_recovery.cpp TIMEOUT 300)
  target_link_libraries(test_heartbeat_recovery binloc_canopen gtest_main)
  catkin_add_gtest(test_neck_command_edges ${CAN_TEST}/test_neck_command_edges.cpp)
  target_link_libraries(test_neck_command_edges binloc_canopen gtest_main)
  catkin_add_gtest(test_master_modes ${CAN_TEST}/test_master_modes.cpp)
  target_link_libraries(test_master_modes binloc_canopen gtest_main)
  catkin_add_gtest(test_canopen_network ${CAN_TEST}/test_canopen_network.cpp)
  target_link_libraries(test_canopen_network binloc_canopen gtest_main)
  catkin_add_gtest(test_network_no_alloc ${CAN_TEST}/test_network_no_alloc.cpp)
  target_link_libraries(test_network_no_alloc binloc_canopen gtest_main)
  catkin_add_gtest(test_can_neck_params ${CAN_TEST}/test_can_neck_params.cpp)
  target_include_directories(test_can_neck_params PRIVATE ${CAN_DIR}/ros)
  target_link_libraries(test_can_neck_params binloc_can_neck_params gtest_main)
  catkin_add_gtest(test_joint_setpoint ${CAN_TEST}/test_joint_setpoint.cpp)
  target_link_libraries(test_joint_setpoint binloc_canopen gtest_main)
  catkin_add_gtest(test_sim_drive ${CAN_TEST}/test_sim_drive.cpp)
  target_link_libraries(test_sim_drive binloc_canopen gtest_main)
  catkin_add_gtest(test_can_cli ${CAN_TEST}/test_can_cli.cpp)
  target_link_libraries(test_can_cli binloc_canopen gtest_main)
  target_compile_definitions(test_can_cli PRIVATE
    BINLOC_CAN_BUS_EXE="$<TARGET_FILE:binloc_can_bus_cli>" BINLOC_CAN_SIM_EXE="$<TARGET_FILE:binloc_can_sim_cli>")
  add_dependencies(test_can_cli binloc_can_bus_cli binloc_can_sim_cli)

  find_package(rostest REQUIRED)
  add_rostest(${CAN_TEST}/can_neck_motion.test)
  add_rostest(${CAN_TEST}/can_neck_faults.test)
  add_rostest(${CAN_TEST}/can_neck_absent.test)
  add_rostest(${CAN_TEST}/can_neck_two_joints.test)
  add_rostest(${CAN_TEST}/can_neck_master_kill.test)
  add_rostest(${CAN_TEST}/can_neck_master_unload.test)
  add_rostest(${CAN_TEST}/can_neck_command_edges.test)
endif()

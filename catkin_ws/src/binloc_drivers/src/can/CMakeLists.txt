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
target_link_libraries(binloc_can_bus_cli binloc_can_bus binloc_drivers_cli)
add_executable(binloc_can_sim_cli ${CAN_DIR}/tools/binloc_can_sim_main.cpp)
target_link_libraries(binloc_can_sim_cli binloc_canopen binloc_drivers_cli)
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
target_link_libraries(binloc_can_bench binloc_canopen binloc_drivers_cli ${catkin_LIBRARIES})  # binloc_core's binloc_rt among them
set_target_properties(binloc_can_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/bin)

if(CATKIN_ENABLE_TESTING)
  set(CAN_TEST ${PROJECT_SOURCE_DIR}/test/can)
  # One gtest per test/can/<name>.cpp, linked with `library` and googletest's main; further
  # arguments go to catkin_add_gtest (e.g. TIMEOUT).
  function(can_gtest name library)
    catkin_add_gtest(${name} ${CAN_TEST}/${name}.cpp ${ARGN})
    target_link_libraries(${name} ${library} gtest_main)
  endfunction()
  can_gtest(test_can_bus binloc_can_bus)
  foreach(name test_canopen_codecs test_sdo test_cia402 test_neck_master test_master_loss test_neck_command_edges
      test_master_modes test_canopen_network test_network_no_alloc test_joint_setpoint test_sim_drive test_can_cli)
    can_gtest(${name} binloc_canopen)
  endforeach()
  can_gtest(test_heartbeat_recovery binloc_canopen TIMEOUT 300)
  can_gtest(test_can_neck_params binloc_can_neck_params)
  target_include_directories(test_can_neck_params PRIVATE ${CAN_DIR}/ros)
  target_compile_definitions(test_can_cli PRIVATE
    BINLOC_CAN_BUS_EXE="$<TARGET_FILE:binloc_can_bus_cli>" BINLOC_CAN_SIM_EXE="$<TARGET_FILE:binloc_can_sim_cli>")
  add_dependencies(test_can_cli binloc_can_bus_cli binloc_can_sim_cli)
  # Every executable's command line (the audio feeder's too).
  catkin_add_gtest(test_driver_tools_cli ${PROJECT_SOURCE_DIR}/test/tools/test_driver_tools_cli.cpp)
  target_link_libraries(test_driver_tools_cli gtest_main)
  target_compile_definitions(test_driver_tools_cli PRIVATE
    BINLOC_CAN_BUS_EXE="$<TARGET_FILE:binloc_can_bus_cli>" BINLOC_CAN_SIM_EXE="$<TARGET_FILE:binloc_can_sim_cli>"
    BINLOC_CAN_BENCH_EXE="$<TARGET_FILE:binloc_can_bench>"
    BINLOC_FAKE_AUDIO_FEEDER_EXE="$<TARGET_FILE:binloc_fake_audio_feeder>"
    BINLOC_DRIVERS_PACKAGE_XML="${PROJECT_SOURCE_DIR}/package.xml")
  add_dependencies(test_driver_tools_cli binloc_can_bus_cli binloc_can_sim_cli binloc_can_bench binloc_fake_audio_feeder)

  find_package(rostest REQUIRED)
  add_rostest(${CAN_TEST}/can_neck_motion.test)
  add_rostest(${CAN_TEST}/can_neck_faults.test)
  add_rostest(${CAN_TEST}/can_neck_absent.test)
  add_rostest(${CAN_TEST}/can_neck_two_joints.test)
  add_rostest(${CAN_TEST}/can_neck_master_kill.test)
  add_rostest(${CAN_TEST}/can_neck_master_unload.test)
  add_rostest(${CAN_TEST}/can_neck_command_edges.test)
endif()

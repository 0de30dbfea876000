cmake_minimum_required(VERSION 3.10)
project(binloc_drivers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp nodelet binloc_msgs binloc_core sensor_msgs std_srvs
  diagnostic_updater tf2_ros geometry_msgs diagnostic_msgs xmlrpcpp)

catkin_package(CATKIN_DEPENDS roscpp nodelet binloc_msgs binloc_core sensor_msgs std_srvs diagnostic_updater tf2_ros
  geometry_msgs diagnostic_msgs xmlrpcpp)

# Debian's nodelet uses the ROS 2 pluginlib headers (class_list_macros.hpp), found through
# pluginlib's own CMake package (not a catkin component there).
find_package(pluginlib REQUIRED)
include_directories(include ${catkin_INCLUDE_DIRS} ${pluginlib_INCLUDE_DIRS})

# The CLIs' one argument parser (binloc/io/cli.h: CLI11) and their --version, this package.xml's.
find_package(CLI11 REQUIRED CONFIG)
add_library(binloc_drivers_cli INTERFACE)
target_link_libraries(binloc_drivers_cli INTERFACE CLI11::CLI11)
target_compile_definitions(binloc_drivers_cli INTERFACE BINLOC_VERSION="${binloc_drivers_VERSION}")

# One folder per device; each declares its own libraries, nodelets and tests.
set(BINLOC_DRIVERS test_signal audio can sim_world)
foreach(driver ${BINLOC_DRIVERS})
  add_subdirectory(src/${driver})
endforeach()

# Install space: the libraries and nodelets with their plugin descriptions, the fake card's ALSA
# plugin and its configuration (configured a second time, with the installed plugin's path), the
# CLIs on PATH as in the devel space, the package's tools, the headers.
install(TARGETS binloc_audio binloc_can_bus binloc_canopen binloc_can_neck_params binloc_test_signal_nodelet
  binloc_audio_nodelets binloc_can_nodelets binloc_sim_world_nodelet binloc_audio_bench_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS asound_module_pcm_binloc_fake LIBRARY DESTINATION ${CATKIN_GLOBAL_LIB_DESTINATION})
set(BINLOC_FAKE_PLUGIN_PATH
  ${CMAKE_INSTALL_PREFIX}/${CATKIN_GLOBAL_LIB_DESTINATION}/libasound_module_pcm_binloc_fake.so)
configure_file(alsa/binloc_fake.conf.in ${PROJECT_BINARY_DIR}/installspace/binloc_fake.conf @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/installspace/binloc_fake.conf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/alsa)
install(TARGETS binloc_can_bus_cli binloc_can_sim_cli binloc_can_bench RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS binloc_fake_audio_feeder audio_latency_probe RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS ${PROJECT_BINARY_DIR}/src/audio/audio_capture_bench DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY nodelet_plugins DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES bench/audio_capture_bench.launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/bench)

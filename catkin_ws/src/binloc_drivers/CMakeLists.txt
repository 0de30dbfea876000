cmake_minimum_required(VERSION 3.10)
project(binloc_drivers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp nodelet binloc_msgs binloc_core sensor_msgs std_srvs
  diagnostic_updater tf2_ros)

catkin_package(CATKIN_DEPENDS roscpp nodelet binloc_msgs binloc_core sensor_msgs std_srvs diagnostic_updater tf2_ros)

# Debian's nodelet uses the ROS 2 pluginlib headers (class_list_macros.hpp).
include_directories(include ${catkin_INCLUDE_DIRS} /usr/include/pluginlib /usr/include/class_loader)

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

cmake_minimum_required(VERSION 3.10)
project(binloc_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# One description, two builds. Under catkin (BINLOC_ROS, the default when catkin is found): all
# of it. With plain CMake (-DBINLOC_ROS=OFF, or no catkin installed): the ROS-free modules, the
# CLIs (binloc_replay without --bag) and their gtests, run by ctest (README "Without ROS").
option(BINLOC_ROS "the ROS shell (ros/), its rostests and binloc_replay --bag; needs catkin" ON)
if(BINLOC_ROS)
  #catkin_lint: ignore_once missing_required (optional on purpose: without catkin, the ROS-free build)
  find_package(catkin QUIET)
  if(NOT catkin_FOUND)
    message(STATUS "catkin not found: building the ROS-free core only (BINLOC_ROS=OFF)")
    set(BINLOC_ROS OFF)
  endif()
endif()

# ROS packages are used only by the ROS shell in ros/ (nodelet) and by the bag-reading tools;
# the library modules in src/ include none of them.
set(BINLOC_ROS_DEPS roscpp nodelet binloc_msgs std_msgs geometry_msgs sensor_msgs visualization_msgs tf2_msgs
  diagnostic_msgs diagnostic_updater actionlib tf2 tf2_ros rosbag)
if(BINLOC_ROS)
  find_package(catkin REQUIRED COMPONENTS ${BINLOC_ROS_DEPS})
  find_package(pluginlib REQUIRED)  # the nodelet's class_list_macros.hpp (not a catkin component here)
endif()
find_package(Eigen3 REQUIRED NO_MODULE)

# The ROS-free library is one small library per module (src/<module>/ builds binloc_<module>),
# in dependency order; the ROS shell (ros/) and the CLIs (tools/) only translate.
set(BINLOC_MODULES rt common io hrtf likelihood render filter control pipeline replay sim component)
# Exported to other packages: every module's library.
set(BINLOC_CORE_LIBRARIES)
foreach(module ${BINLOC_MODULES})
  list(APPEND BINLOC_CORE_LIBRARIES binloc_${module})
endforeach()

if(BINLOC_ROS)
  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES ${BINLOC_CORE_LIBRARIES}
    CATKIN_DEPENDS ${BINLOC_ROS_DEPS})
else()
  include(cmake/without_catkin.cmake)
endif()

include_directories(include)

foreach(module ${BINLOC_MODULES})
  add_subdirectory(src/${module})
endforeach()
if(BINLOC_ROS)
  add_subdirectory(ros)
elseif(CATKIN_ENABLE_TESTING)
  add_subdirectory(test/no_ros)
endif()

# Install space (catkin_make install, catkin build with an install space): the module libraries,
# their headers, the nodelet and its plugin description, the CLIs on PATH as in the devel space,
# the benchmarks and scripts as the package's programs, the scenarios.
if(catkin_FOUND)  # BINLOC_ROS, in words catkin_lint follows
  install(TARGETS ${BINLOC_CORE_LIBRARIES} binloc_io_params binloc_component_nodelet
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
  install(DIRECTORY include/binloc DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
  install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  install(TARGETS binloc_sim_cli RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
  foreach(bench hrtf_bench likelihood_bench render_bench filter_bench control_bench replay_bench sim_bench)
    if(TARGET ${bench})
      install(TARGETS ${bench} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
    endif()
  endforeach()
  catkin_install_python(PROGRAMS scripts/binloc_eval.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(DIRECTORY scenarios DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
endif()
#catkin_lint: ignore uninstalled_script (bench/: make bench's scripts, run from the clone with scripts/env.sh)

# The ROS shell of the binloc component: the BinlocNodelet (nodelet_plugins.xml at the package
# root) translating between ROS/LCM and binloc_component; no maths here.
# Debian's nodelet uses the ROS 2 pluginlib headers (class_list_macros.hpp), found through
# pluginlib's own CMake package (../CMakeLists.txt; not a catkin component there).
add_library(binloc_component_nodelet binloc_nodelet.cpp namespace_claim.cpp port_messages.cpp)
target_include_directories(binloc_component_nodelet PRIVATE ${catkin_INCLUDE_DIRS} ${pluginlib_INCLUDE_DIRS})
target_link_libraries(binloc_component_nodelet binloc_component binloc_io_params ${catkin_LIBRARIES} lcm)
add_dependencies(binloc_component_nodelet ${catkin_EXPORTED_TARGETS})
if(TARGET binloc_msgs_lcm_gen)
  add_dependencies(binloc_component_nodelet binloc_msgs_lcm_gen)
endif()

if(CATKIN_ENABLE_TESTING)
  # The rostests of the component (test/ros): a closed-loop world rendering a source for the
  # moving head, and the LCM-mirror check.
  find_package(rostest REQUIRED)
  set(ros_test_dir ${PROJECT_SOURCE_DIR}/test/ros)
  #catkin_lint: ignore uninstalled_target (binloc_closed_loop_world: a rostest's world, not a program of the package)
  add_executable(binloc_closed_loop_world ${ros_test_dir}/closed_loop_world.cpp)
  target_include_directories(binloc_closed_loop_world PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(binloc_closed_loop_world binloc_render ${catkin_LIBRARIES})
  add_dependencies(binloc_closed_loop_world ${catkin_EXPORTED_TARGETS})
  set_target_properties(binloc_closed_loop_world PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/lib/binloc_core)
  foreach(t localize goals no_audio audio_gap no_tf neck_fault bad_numbers params_file outage_pause edges)
    add_rostest(${ros_test_dir}/${t}.test DEPENDENCIES binloc_closed_loop_world binloc_component_nodelet)
  endforeach()
  add_rostest_gtest(test_lcm_mirror ${ros_test_dir}/lcm_mirror.test ${ros_test_dir}/test_lcm_mirror.cpp)
  target_include_directories(test_lcm_mirror PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_lcm_mirror ${catkin_LIBRARIES} lcm)
  add_dependencies(test_lcm_mirror binloc_closed_loop_world binloc_component_nodelet ${catkin_EXPORTED_TARGETS})
  catkin_add_gtest(test_port_messages ${ros_test_dir}/test_port_messages.cpp)
  target_include_directories(test_port_messages PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_port_messages binloc_component_nodelet gtest_main)
endif()
